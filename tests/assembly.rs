//! The assembly instructions as a builder gets them: `build` of the planar plain, planar twill
//! and cylinder samples (and the default one-tile job) writes `assembly.pdf`; it parses, has
//! its sections (text search), true page sizes (A4 or Letter from the job) and the same bytes
//! on every run.

use lopdf::Document;
use std::path::{Path, PathBuf};
use std::process::Command;

fn build(job: Option<&str>, out: &Path) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_wovenfold"));
    cmd.arg("build");
    if let Some(j) = job {
        cmd.arg(j);
    }
    let o = cmd.arg("-o").arg(out).output().expect("the binary runs");
    assert!(
        o.status.success(),
        "{job:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn sample(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("samples")
        .join(name)
        .display()
        .to_string()
}

/// Page sizes (pt) and the text of every page (the strings shown by its content stream).
fn read(pdf: &[u8]) -> (Vec<(f32, f32)>, Vec<String>) {
    let doc = Document::load_mem(pdf).expect("assembly.pdf parses");
    let mut sizes = Vec::new();
    let mut texts = Vec::new();
    for (_, id) in doc.get_pages() {
        let page = doc.get_dictionary(id).unwrap();
        let mb = page.get(b"MediaBox").unwrap().as_array().unwrap();
        let num = |o: &lopdf::Object| o.as_float().unwrap_or_else(|_| o.as_i64().unwrap() as f32);
        sizes.push((num(&mb[2]) - num(&mb[0]), num(&mb[3]) - num(&mb[1])));
        let content = doc.get_page_content(id);
        let ops = lopdf::content::Content::decode(&content).unwrap();
        let mut t = String::new();
        for op in ops.operations {
            if op.operator == "Tj" || op.operator == "TJ" {
                for o in &op.operands {
                    collect(o, &mut t);
                }
                t.push('\n');
            }
        }
        texts.push(t);
    }
    (sizes, texts)
}

fn collect(o: &lopdf::Object, out: &mut String) {
    match o {
        lopdf::Object::String(b, _) => out.push_str(&String::from_utf8_lossy(b)),
        lopdf::Object::Array(a) => a.iter().for_each(|x| collect(x, out)),
        _ => {}
    }
}

fn check_kit(job: Option<&str>, paper: (f32, f32), sections: &[&str]) -> Vec<String> {
    let t = tempfile::tempdir().unwrap();
    let (a, b) = (t.path().join("a"), t.path().join("b"));
    build(job, &a);
    build(job, &b);
    let pdf = std::fs::read(a.join("assembly.pdf")).expect("assembly.pdf written");
    assert_eq!(
        pdf,
        std::fs::read(b.join("assembly.pdf")).unwrap(),
        "{job:?}: byte-identical across runs"
    );
    let (sizes, texts) = read(&pdf);
    assert!(sizes.len() >= 2, "{job:?}: {} pages", sizes.len());
    for (i, s) in sizes.iter().enumerate() {
        assert!(
            (s.0 - paper.0).abs() < 0.01 && (s.1 - paper.1).abs() < 0.01,
            "{job:?} page {}: {s:?} pt, expected {paper:?}",
            i + 1
        );
    }
    let n = texts.len();
    for (i, t) in texts.iter().enumerate() {
        assert!(
            t.contains(&format!("page {} / {n}", i + 1)),
            "{job:?} page {} footer: {t}",
            i + 1
        );
        assert!(
            t.contains("tile a="),
            "{job:?} page {}: the parameters in the footer",
            i + 1
        );
    }
    let all = texts.join("\n");
    for s in sections {
        assert!(all.contains(s), "{job:?}: no {s:?} in the PDF");
    }
    texts
}

const A4: (f32, f32) = (595.2756, 841.8898);
const LETTER: (f32, f32) = (612.0, 792.0);

#[test]
fn plain_slab_instructions() {
    let texts = check_kit(
        Some(&sample("plain-slab.toml")),
        A4,
        &[
            "Assembly instructions: planar plain weave, 4 x 4 cells",
            "Bill of materials",
            "Print-scale check",
            "Contents",
            "Folding tile A (32 copies)",
            "Fold order",
            "closes the tile",
            "Pattern map",
            "Step 1 of 4: row 0",
            "Step 4 of 4: row 3",
            "slide it straight down",
            "Magnets",
            "Safety",
            "job plain-slab.toml",
        ],
    );
    // Every step lists its parts: a 4-column row adds 8 tiles.
    let steps = texts.join("\n");
    assert_eq!(steps.matches("Parts: 8 x tile A").count(), 4, "{steps}");
}

#[test]
fn twill_slab_instructions() {
    check_kit(
        Some(&sample("twill-slab.toml")),
        A4,
        &[
            "twill",
            "Pattern map",
            "Step 1 of",
            "Folding tile A",
            "Bill of materials",
        ],
    );
}

#[test]
fn cylinder_instructions() {
    check_kit(
        Some(&sample("cylinder-plain.toml")),
        A4,
        &[
            "cylinder",
            "Folding tile A",
            "Folding tile D",
            "Pattern map (the cylinder unrolled)",
            "ring 0",
            "towards the axis",
        ],
    );
}

#[test]
fn default_job_gets_a_folding_guide() {
    let texts = check_kit(
        None,
        A4,
        &[
            "Folding guide",
            "Fold order",
            "closes the tile",
            "Print-scale check",
        ],
    );
    let all = texts.join("\n");
    assert!(!all.contains("Pattern map"), "no weave, no map");
}

#[test]
fn letter_jobs_print_on_letter() {
    check_kit(
        Some(&sample("print-letter.toml")),
        LETTER,
        &["Folding guide"],
    );
}
