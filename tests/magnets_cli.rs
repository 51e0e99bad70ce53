//! `weave` and `build` write `magnets.json` (byte-identical across runs), leave it out on
//! request, and refuse bad magnet input with one line, exit 2 and nothing written.

use std::path::Path;
use std::process::{Command, Output};
use wovenfold::magnets::{json, verify};

fn wf(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wovenfold"))
        .args(args)
        .output()
        .unwrap()
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("wovenfold-magnets-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn weave_writes_magnets_json_deterministically_and_it_rechecks() {
    let (a, b) = (tmp("a"), tmp("b"));
    for d in [&a, &b] {
        let o = wf(&[
            "weave",
            "--pattern",
            "twill-2/1",
            "--cells",
            "6x3",
            "-o",
            d.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["magnets"]["touching_pairs"], 54);
    }
    let ta = std::fs::read(a.join("magnets.json")).unwrap();
    assert_eq!(ta, std::fs::read(b.join("magnets.json")).unwrap());
    let f = json::parse(std::str::from_utf8(&ta).unwrap()).unwrap();
    assert_eq!((f.diameter_mm, f.height_mm), (6.0, 2.0));
    let c = verify::check(&f.magnets, f.height_mm);
    assert_eq!(c.pairs.len(), f.contacts);
    assert!(c.all_attract());
    // Every tile named is an object of assembly.obj.
    let obj = std::fs::read_to_string(a.join("assembly.obj")).unwrap();
    for m in &f.magnets {
        assert!(obj.contains(&format!("o {}\n", m.tile)), "{}", m.tile);
    }
    for d in [a, b] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn no_magnets_leaves_the_file_out() {
    let d = tmp("none");
    let o = wf(&[
        "weave",
        "--pattern",
        "plain",
        "--cells",
        "3x3",
        "--no-magnets",
        "-o",
        d.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert!(!d.join("magnets.json").exists());
    assert!(d.join("placements.json").exists());
    std::fs::remove_dir_all(d).unwrap();
    // A job with magnets = false.
    let job = tmp("job.toml");
    std::fs::write(
        &job,
        "[weave]\npattern = \"plain\"\ncells = \"2x2\"\nmagnets = false\n[net]\nenabled = false\n[sheets]\nenabled = false\n",
    )
    .unwrap();
    let d = tmp("jobout");
    let o = wf(&["build", job.to_str().unwrap(), "-o", d.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!d.join("magnets.json").exists());
    std::fs::remove_dir_all(d).unwrap();
    std::fs::remove_file(job).unwrap();
}

#[test]
fn bad_magnet_input_is_one_line_exit_2_and_writes_nothing() {
    let cases: [(&[&str], &str); 4] = [
        (
            &["--cells", "4x4", "--magnet-margin", "-1"],
            "--magnet-margin = -1",
        ),
        (
            &["--cells", "4x4", "--magnet-diameter", "40"],
            "largest diameter that fits",
        ),
        (&["--cells", "1x1"], "no contact"),
        (
            &["--cells", "4x4", "--magnet-recess", "0.5"],
            "--magnet-recess = 0.5",
        ),
    ];
    for (extra, want) in cases {
        let d = tmp("bad");
        let mut args = vec!["weave", "--pattern", "plain", "-o", d.to_str().unwrap()];
        args.extend_from_slice(extra);
        let o = wf(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(want), "{extra:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(!Path::new(&d).exists(), "{extra:?} wrote files");
    }
    // The job keys name themselves.
    let job = tmp("badjob.toml");
    std::fs::write(
        &job,
        "[weave]\npattern = \"plain\"\ncells = \"2x2\"\n[magnets]\nmargin_mm = -0.5\n",
    )
    .unwrap();
    let d = tmp("badjobout");
    let o = wf(&["build", job.to_str().unwrap(), "-o", d.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("magnets.margin_mm = -0.5"), "{err}");
    assert!(!d.exists());
    std::fs::remove_file(job).unwrap();
}

#[test]
fn build_with_weave_writes_magnets_json() {
    // The sample layouts without their (slow) nets and sheets.
    for s in ["plain-slab", "cylinder-plain"] {
        let text = std::fs::read_to_string(format!("samples/{s}.toml")).unwrap();
        let text = text.replace(
            "[sheets]",
            "[net]\nenabled = false\n\n[sheets]\nenabled = false",
        );
        let job = tmp(&format!("{s}.toml"));
        std::fs::write(&job, text).unwrap();
        let d = tmp(s);
        let o = wf(&["build", job.to_str().unwrap(), "-o", d.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let f = json::parse(&std::fs::read_to_string(d.join("magnets.json")).unwrap()).unwrap();
        let c = verify::check(&f.magnets, f.height_mm);
        assert!(
            c.all_attract() && c.pairs.len() == f.contacts && f.contacts == 48,
            "{s}"
        );
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(summary["weave"]["magnets"]["touching_pairs"], 48);
        std::fs::remove_dir_all(d).unwrap();
        std::fs::remove_file(job).unwrap();
    }
}

/// One line on stderr, exit 2, and the output folder never created.
fn refused(o: &Output, out: &Path, want: &[&str]) -> String {
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    for w in want {
        assert!(err.contains(w), "{w:?} not in {err}");
    }
    assert!(!out.exists(), "{} was written: {err}", out.display());
    assert!(o.stdout.is_empty());
    err
}

#[test]
fn bad_input_of_full_kit_jobs_is_refused_before_anything_is_written() {
    // Full kit jobs (nets, sheets, PDFs on): the magnets are checked before anything else is
    // made, so the folder is never created.
    let base = "[tile]\na = 0.8\nb = 0.5\nsize_mm = 40.0\n[weave]\npattern = \"plain\"\n";
    let cases: [(&str, &[&str]); 4] = [
        (
            "cells = \"4x4\"\n[magnets]\ndiameter_mm = 40\n",
            &["magnets 40 x 2 mm", "largest diameter that fits"],
        ),
        (
            "cells = \"4x4\"\n[magnets]\nmargin_mm = -1\n",
            &["magnets.margin_mm = -1", "allowed 0 <= margin <= 50 mm"],
        ),
        (
            "cells = \"1x1\"\n",
            &[
                "1x1 cells has no contact",
                "allowed: at least 2 cells along a thread",
            ],
        ),
        (
            "cells = \"4x4\"\n[magnets]\nheight_mm = 0\n",
            &["magnets.height_mm = 0", "allowed 0 < height <= 50 mm"],
        ),
    ];
    for (k, (extra, want)) in cases.iter().enumerate() {
        let job = tmp(&format!("kit-{k}.toml"));
        std::fs::write(&job, format!("{base}{extra}")).unwrap();
        let d = tmp(&format!("kit-{k}"));
        let o = wf(&["build", job.to_str().unwrap(), "-o", d.to_str().unwrap()]);
        refused(&o, &d, want);
        std::fs::remove_file(job).unwrap();
    }
}

#[test]
fn the_largest_diameter_named_fits_and_a_larger_one_does_not() {
    let d = tmp("largest");
    let o = wf(&[
        "weave",
        "--pattern",
        "twill-2/1",
        "--cells",
        "3x3",
        "--magnet-diameter",
        "30",
        "-o",
        d.to_str().unwrap(),
    ]);
    let err = refused(&o, &d, &["magnets 30 x 2 mm", "largest diameter that fits"]);
    let largest: f64 = err
        .trim_end()
        .trim_end_matches(" mm")
        .rsplit(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(largest > 6.0 && largest < 30.0, "{largest}");
    for (dia, ok) in [(largest, true), (largest + 0.2, false)] {
        let d = tmp("largest-try");
        let s = format!("{dia}");
        let o = wf(&[
            "weave",
            "--pattern",
            "twill-2/1",
            "--cells",
            "3x3",
            "--magnet-diameter",
            &s,
            "-o",
            d.to_str().unwrap(),
        ]);
        assert_eq!(
            o.status.success(),
            ok,
            "{dia}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn an_unknown_render_view_is_refused_and_writes_nothing() {
    let w = tmp("render-src");
    let o = wf(&[
        "weave",
        "--pattern",
        "plain",
        "--cells",
        "2x2",
        "-o",
        w.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let placements = w.join("placements.json");
    for (view, want) in [
        ("diagonal", "view = diagonal"),
        ("0,0,0", "view = 0,0,0"),
        ("1,nan,0", "view = 1,nan,0"),
    ] {
        let d = tmp("render-out");
        let out = d.join("x.png");
        let o = wf(&[
            "render",
            placements.to_str().unwrap(),
            "--view",
            view,
            "-o",
            out.to_str().unwrap(),
        ]);
        refused(
            &o,
            &d,
            &[want, "allowed iso, top, front, side or a direction x,y,z"],
        );
    }
    std::fs::remove_dir_all(w).unwrap();
}
