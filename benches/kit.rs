//! Whole kits, as a user builds them (`wovenfold build JOB -o DIR`: layout, magnets, nets,
//! laser sheets with pocket marks and their backs, sheets.pdf, assembly.pdf, previews): the
//! plain and twill sample kits (target < 2 s each) and a 20 x 20 twill kit (800 tiles, target
//! < 10 s). Run with short settings when the machine is shared:
//! `cargo bench --bench kit -- --warm-up-time 1 --measurement-time 3`; figures in
//! docs/performance.md.

use criterion::{Criterion, criterion_group, criterion_main};
use std::path::{Path, PathBuf};
use std::process::Command;

fn build(job: &Path, out: &Path) {
    let o = Command::new(env!("CARGO_BIN_EXE_wovenfold"))
        .arg("build")
        .arg(job)
        .arg("-o")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn scratch(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("wovenfold-bench-kit-{}-{name}", std::process::id()))
}

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // The 20 x 20 twill: the twill sample with its grid widened.
    let twill = std::fs::read_to_string(root.join("samples/twill-slab.toml")).unwrap();
    let big = scratch("twill-20x20.toml");
    let text = twill.replace("cells = \"6x3\"", "cells = \"20x20\"");
    assert_ne!(text, twill, "the twill sample's grid line changed");
    std::fs::write(&big, text).unwrap();
    let mut g = c.benchmark_group("kit");
    g.sample_size(10);
    for (name, job) in [
        ("plain-slab sample", root.join("samples/plain-slab.toml")),
        ("twill-slab sample", root.join("samples/twill-slab.toml")),
        ("twill 20x20", big.clone()),
    ] {
        let out = scratch(name.split(' ').next().unwrap_or("kit"));
        g.bench_function(name, |b| {
            b.iter(|| {
                let _ = std::fs::remove_dir_all(&out);
                build(&job, &out)
            })
        });
        let _ = std::fs::remove_dir_all(&out);
    }
    g.finish();
    let _ = std::fs::remove_file(big);
}

criterion_group!(benches, bench);
criterion_main!(benches);
