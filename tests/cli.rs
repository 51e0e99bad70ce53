//! The command line as users meet it: outputs, exit codes, one-line errors, atomic and
//! deterministic files.

use std::path::Path;
use std::process::{Command, Output};

fn wf(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wovenfold"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn tile_stats_are_reported() {
    let o = wf(&["tile", "--a", "0.5", "--b", "0.5", "--stats"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // 50 mm cell: half of 50^3, the closed-form area scaled by 25^2, the reference angle sum.
    assert!((v["volume"].as_f64().unwrap() - 62_500.0).abs() < 1e-6);
    assert!((v["area"].as_f64().unwrap() - 17.700170 * 625.0).abs() < 1e-3);
    assert!((v["centre_angle_deg"].as_f64().unwrap() - 432.759).abs() < 1e-3);
    assert_eq!(v["curve_corners"], 12);
    assert_eq!(v["faces"], 13);
}

#[test]
fn bad_input_is_one_line_exit_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t.obj");
    let out_s = out.to_str().unwrap();
    for args in [
        vec!["tile", "--a", "1.5", "-o", out_s],
        vec!["tile", "--a", "0", "-o", out_s],
        vec!["tile", "--b", "-0.1", "-o", out_s],
        vec!["tile", "--a", "nan", "-o", out_s],
        vec!["tile", "--b", "inf", "-o", out_s],
        vec!["tile", "--size", "0", "-o", out_s],
        vec!["tile", "--size", "-5", "-o", out_s],
        vec!["tile", "--scheme", "spline", "-o", out_s],
        vec!["tile", "--part", "both", "-o", out_s],
        vec!["tile", "--smooth", "7", "-o", out_s],
        vec!["tile", "-o", "x.ply"],
    ] {
        let o = wf(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let e = stderr(&o);
        assert_eq!(e.trim_end().lines().count(), 1, "{args:?}: {e}");
        assert!(e.contains("allowed"), "{args:?}: {e}");
        assert!(!out.exists(), "{args:?} left a file");
    }
    assert!(!Path::new("x.ply").exists());
}

#[test]
fn meshes_round_trip_through_check() {
    let dir = tempfile::tempdir().unwrap();
    for part in ["warp", "weft", "cell"] {
        let p = dir.path().join(format!("{part}.obj"));
        let o = wf(&[
            "tile",
            "--smooth",
            "2",
            "--part",
            part,
            "-o",
            p.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let c = wf(&["check", p.to_str().unwrap()]);
        assert_eq!(
            c.status.code(),
            Some(0),
            "{part}: {}",
            String::from_utf8_lossy(&c.stdout)
        );
    }
    let stl = dir.path().join("w.stl");
    assert_eq!(
        wf(&["tile", "-o", stl.to_str().unwrap()]).status.code(),
        Some(0)
    );
    assert!(std::fs::metadata(&stl).unwrap().len() > 84);
    // A mesh with twisted quads is reported (exit 1); an unreadable one is bad input (exit 2).
    let c = wf(&["check", "../shared/meshes/spot_control_mesh.obj"]);
    assert_eq!(c.status.code(), Some(1));
    let c = wf(&["check", "no/such/file.obj"]);
    assert_eq!(c.status.code(), Some(2));
    let bad = dir.path().join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nf 1 2 3\n").unwrap();
    let c = wf(&["check", bad.to_str().unwrap()]);
    assert_eq!(c.status.code(), Some(2), "{}", stderr(&c));
}

#[test]
fn build_is_deterministic() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    for d in [&a, &b] {
        let o = wf(&["build", "-o", d.path().to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
    let mut names: Vec<_> = std::fs::read_dir(a.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    names.sort();
    for must in [
        "summary.json",
        "warp.obj",
        "weft.stl",
        "cell.obj",
        "net.json",
        "net-preview.svg",
    ] {
        assert!(
            names.iter().any(|n| n == must),
            "missing {must} in {names:?}"
        );
    }
    for n in &names {
        let x = std::fs::read(a.path().join(n)).unwrap();
        let y = std::fs::read(b.path().join(n)).unwrap();
        assert!(x == y, "{n:?} differs between two runs");
    }
    // No temporaries are left behind.
    assert!(names.iter().all(|n| !n.to_string_lossy().ends_with(".tmp")));
}

#[test]
fn jobs_validate_and_print_default() {
    let o = wf(&["build", "--print-default"]);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(
        String::from_utf8_lossy(&o.stdout),
        wovenfold::job::DEFAULT_JOB
    );
    let dir = tempfile::tempdir().unwrap();
    let job = dir.path().join("j.toml");
    let out = dir.path().join("out");
    std::fs::write(&job, "[tile]\na = 0.7\nwidth = 0.2\n").unwrap();
    let o = wf(&["build", job.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("width"), "{}", stderr(&o));
    assert!(!out.exists(), "a failed build wrote output");
    std::fs::write(&job, "[tile]\nb = 2\n").unwrap();
    let o = wf(&["build", job.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("tile.b"), "{}", stderr(&o));
}

#[test]
fn unfold_reports_and_writes() {
    let dir = tempfile::tempdir().unwrap();
    let (net, obj, svg) = (
        dir.path().join("n.json"),
        dir.path().join("n.obj"),
        dir.path().join("n.svg"),
    );
    let o = wf(&[
        "unfold",
        "--a",
        "0.9",
        "--b",
        "0.3",
        "--smooth",
        "1",
        "-o",
        net.to_str().unwrap(),
        "--obj",
        obj.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for k in [
        "pieces",
        "overlaps",
        "cut_length_mm",
        "min_hinge_mm",
        "width_mm",
        "height_mm",
        "seconds",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["pieces"], 1);
    assert_eq!(v["overlaps"], 0);
    let text = std::fs::read_to_string(&net).unwrap();
    let n = wovenfold::net::Net::from_json(&text).unwrap();
    let m = wovenfold::mesh::obj::read_obj(&obj).unwrap();
    assert_eq!(n.mesh_faces, m.faces.len());
    // An OBJ mesh, scaled.
    let o = wf(&[
        "unfold",
        "--mesh",
        "../shared/meshes/cube.obj",
        "--size",
        "100",
        // The one-piece cross (300 x 400 mm) does not fit the default --max-piece (A4).
        "--max-piece",
        "none",
        "-o",
        net.to_str().unwrap(),
        "--obj",
        obj.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["pieces"], 1);
    assert!((v["min_hinge_mm"].as_f64().unwrap() - 100.0).abs() < 1e-9);
    let o = wf(&["unfold", "--tabs", "-1", "-o", "x.json", "--obj", "x.obj"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn sample_jobs_build() {
    for entry in std::fs::read_dir("samples").unwrap() {
        let path = entry.unwrap().path();
        // Weave samples are built and checked by tests/weave_cli.rs, loft samples (no tile,
        // net or sheets of a tile) by tests/loft_cli.rs.
        let weave = std::fs::read_to_string(&path)
            .is_ok_and(|t| t.contains("[weave]") || t.contains("[loft]"));
        if path.extension().is_some_and(|e| e == "toml") && !weave {
            let dir = tempfile::tempdir().unwrap();
            let o = wf(&[
                "build",
                path.to_str().unwrap(),
                "-o",
                dir.path().to_str().unwrap(),
            ]);
            assert_eq!(
                o.status.code(),
                Some(0),
                "{}: {}",
                path.display(),
                stderr(&o)
            );
            let summary = std::fs::read_to_string(dir.path().join("summary.json")).unwrap();
            let v: serde_json::Value = serde_json::from_str(&summary).unwrap();
            assert_eq!(v["net"]["pieces"], 1, "{}", path.display());
            assert!(
                v["sheets"]["sheets"].as_u64().unwrap() >= 1,
                "{}",
                path.display()
            );
        }
    }
}

#[test]
fn sheets_command_writes_svg_and_pdf() {
    let dir = tempfile::tempdir().unwrap();
    let (net, obj) = (dir.path().join("n.json"), dir.path().join("n.obj"));
    let o = wf(&[
        "unfold",
        "-o",
        net.to_str().unwrap(),
        "--obj",
        obj.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = dir.path().join("sheets");
    let o = wf(&[
        "sheets",
        net.to_str().unwrap(),
        "--sheet",
        "bed-600x400",
        "--copies",
        "4",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(out.join("sheet-01.svg").exists());
    assert!(out.join("sheets.pdf").exists());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["parts"], 4);
    // Unknown names list what is available; nothing is written.
    let bad = dir.path().join("bad");
    let o = wf(&[
        "sheets",
        net.to_str().unwrap(),
        "--material",
        "balsa",
        "-o",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cardstock-300gsm"), "{}", stderr(&o));
    assert!(!bad.exists());
    let o = wf(&[
        "sheets",
        net.to_str().unwrap(),
        "--sheet",
        "20x20",
        "-o",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(!bad.exists());
    let o = wf(&["sheets", "--list"]);
    assert_eq!(o.status.code(), Some(0));
}

#[test]
fn figures_are_drawn() {
    let dir = tempfile::tempdir().unwrap();
    for kind in ["strip", "tile"] {
        let out = dir.path().join(format!("{kind}.svg"));
        let o = wf(&[
            "figure",
            "--kind",
            kind,
            "--smooth",
            "1",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let svg = std::fs::read_to_string(&out).unwrap();
        assert!(svg.contains("mm\""), "{kind}: no mm size");
    }
    let o = wf(&["figure", "--kind", "plan", "-o", "x.svg"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn valleys_can_be_scored_from_the_back() {
    let dir = tempfile::tempdir().unwrap();
    let (net, obj) = (dir.path().join("n.json"), dir.path().join("n.obj"));
    assert_eq!(
        wf(&[
            "unfold",
            "-o",
            net.to_str().unwrap(),
            "--obj",
            obj.to_str().unwrap()
        ])
        .status
        .code(),
        Some(0)
    );
    let out = dir.path().join("s");
    let o = wf(&[
        "sheets",
        net.to_str().unwrap(),
        "--valleys-back",
        "--no-pdf",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let front = std::fs::read_to_string(out.join("sheet-01.svg")).unwrap();
    let back = std::fs::read_to_string(out.join("sheet-01-back.svg")).unwrap();
    // The valley layer's paths moved to the back.
    let count = |svg: &str| svg.matches("<path").count();
    assert!(count(&back) > 0);
    assert!(back.contains("BACK of sheet 1"));
    let plain = dir.path().join("p");
    wf(&[
        "sheets",
        net.to_str().unwrap(),
        "--no-pdf",
        "-o",
        plain.to_str().unwrap(),
    ]);
    let whole = std::fs::read_to_string(plain.join("sheet-01.svg")).unwrap();
    // Plus the registration marks: 3 holes on the back, 3 rings with 2 cross hairs each on
    // the front.
    assert_eq!(count(&front) + count(&back), count(&whole) + 3 + 3 * 3);
    assert!(back.contains("run this file FIRST") && front.contains("STEP 2 of 2"));
}
