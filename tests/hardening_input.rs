//! Issue 10, input side: degenerate and non-finite values refused up front with their range,
//! negative numbers reaching the range check, sensible flag suggestions, OBJ files with a byte
//! order mark, CR line endings or overflowing numbers, job errors naming the file and key, job
//! paths relative to the job, nets validated before drawing, features smaller than the kerf.
//! Meshes are built in the tests; every run is bounded (`harness::TIMEOUT`).

mod harness;

use harness::{Sink, assert_input_error, cube_obj, list, run_in, wf};
use std::path::Path;

#[test]
fn degenerate_and_non_finite_values_are_refused_with_their_range() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t.obj");
    let o = out.to_str().unwrap();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec!["tile", "--size", "1e-9", "-o", o],
            vec!["size = 1e-9", "allowed 1 <= size"],
        ),
        (
            vec!["tile", "--size", "5e-324", "-o", o],
            vec!["size = 5e-324"],
        ),
        (
            vec!["tile", "--size", "1e308", "-o", o],
            vec!["size = 1e308", "10000"],
        ),
        (vec!["tile", "--size", "-inf", "-o", o], vec!["size = -inf"]),
        (
            vec!["tile", "--a", "1e308", "-o", o],
            vec!["a = 1e308 is out of range", "0 < a <= 1"],
        ),
        (
            vec!["tile", "--a", "-inf", "-o", o],
            vec!["a = -inf", "0 < a <= 1"],
        ),
        (
            vec!["tile", "--b", "-1e-3", "-o", o],
            vec!["b = -0.001", "0 <= b <= 1"],
        ),
        (
            vec!["tile", "--b", "-1", "-o", o],
            vec!["b = -1", "0 <= b <= 1"],
        ),
        (
            vec!["tile", "--smooth", "-1", "-o", o],
            vec!["--smooth = -1", "allowed 0..=6"],
        ),
        (
            vec!["tile", "--smooth", "1e3", "-o", o],
            vec!["--smooth = 1e3", "0..=6"],
        ),
        (
            vec!["unfold", "--restarts", "-5", "-o", o, "--obj", o],
            vec!["--restarts = -5", "1..=10000"],
        ),
        (
            vec!["unfold", "--seed", "-1", "-o", o, "--obj", o],
            vec!["--seed = -1", "out of range"],
        ),
        (
            vec!["unfold", "--tabs", "-1", "-o", o, "--obj", o],
            vec!["tabs = -1", "0..=100"],
        ),
        (
            vec!["sheets", "x.json", "--copies", "-1"],
            vec!["--copies = -1", "allowed 1..=1000"],
        ),
        (
            vec!["sheets", "x.json", "--copies", "0"],
            vec!["--copies = 0", "allowed 1..=1000"],
        ),
        (
            vec!["sweep", "--max-smooth", "-2"],
            vec!["--max-smooth = -2", "0..=6"],
        ),
        (vec!["sweep", "--size", "1e-9"], vec!["size = 1e-9"]),
        (
            vec!["check", "--planarity", "-1", "x.obj"],
            vec!["planarity = -1"],
        ),
    ];
    for (args, needles) in cases {
        let r = wf(&args);
        assert_input_error(&r, &args, &needles);
        assert!(r.stderr.len() < 200, "{args:?}: long message {}", r.stderr);
        assert!(
            !r.stderr.contains("unexpected argument"),
            "{args:?}: {}",
            r.stderr
        );
    }
    assert!(list(dir.path()).is_empty());
}

#[test]
fn flag_suggestions_are_plausible_typos_only() {
    let r = wf(&["tile", "--bogus"]);
    assert_input_error(
        &r,
        &["tile", "--bogus"],
        &["'--bogus'", "wovenfold tile --help"],
    );
    assert!(!r.stderr.contains("did you mean"), "{}", r.stderr);
    let r = wf(&["tile", "--smoth", "1"]);
    assert_input_error(&r, &["--smoth"], &["did you mean '--smooth'"]);
    let r = wf(&["sheets", "--materal", "x"]);
    assert_input_error(&r, &["--materal"], &["did you mean '--material'"]);
    let r = wf(&["tyle"]);
    assert_input_error(&r, &["tyle"], &["did you mean 'tile'"]);
    let r = wf(&["unfold"]);
    assert_input_error(&r, &["unfold"], &["--output", "--obj"]);
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn obj_files_with_bom_cr_or_overflow_read_right() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let lf = cube_obj(30.0, [0.0; 3]);
    let variants = [
        ("lf.obj", lf.clone()),
        ("bom.obj", format!("\u{feff}{lf}")),
        ("cr.obj", lf.replace('\n', "\r")),
        ("crlf.obj", lf.replace('\n', "\r\n")),
    ];
    let mut reports = Vec::new();
    for (name, text) in &variants {
        let p = write(d, name, text);
        let r = wf(&["check", "--json", &p]);
        assert_eq!(r.code, Some(0), "{name}: {}{}", r.stdout, r.stderr);
        reports.push(r.stdout);
    }
    assert!(
        reports.iter().all(|r| *r == reports[0]),
        "all variants read the same"
    );
    // Overflow and huge coordinates are "out of range", not degenerate faces.
    for (name, coord) in [
        ("inf.obj", "1e400"),
        ("huge.obj", "1e308"),
        ("big.obj", "1e200"),
    ] {
        let text = lf.replacen("v 30 30 30", &format!("v 30 30 {coord}"), 1);
        assert_ne!(text, lf);
        let p = write(d, name, &text);
        for args in [
            vec!["check", p.as_str()],
            vec!["unfold", "--mesh", &p, "-o", "n.json", "--obj", "n.obj"],
            vec![
                "unfold", "--mesh", &p, "--size", "100", "-o", "n.json", "--obj", "n.obj",
            ],
        ] {
            let r = run_in(&args, Some(d), Sink::Capture, Sink::Capture);
            assert_input_error(&r, &args, &["out of range", "line 7"]);
            assert!(!r.stderr.contains("degenerate"), "{}", r.stderr);
        }
    }
    assert!(!d.join("n.json").exists() && !d.join("n.obj").exists());
}

#[test]
fn unfold_refuses_meshes_whose_units_cannot_be_mm() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // A 0.1-unit cube (metres) and a 1e9-unit cube taken as mm: refused, --size suggested.
    for (name, side) in [("m.obj", 0.1), ("km.obj", 1e9)] {
        let p = write(d, name, &cube_obj(side, [0.0; 3]));
        let args = ["unfold", "--mesh", &p, "-o", "n.json", "--obj", "n.obj"];
        let r = run_in(&args, Some(d), Sink::Capture, Sink::Capture);
        assert_input_error(&r, &args, &["mesh size", "--size"]);
        let args = [
            "unfold", "--mesh", &p, "--size", "80", "-o", "n.json", "--obj", "n.obj",
        ];
        let r = run_in(&args, Some(d), Sink::Capture, Sink::Capture);
        assert_eq!(r.code, Some(0), "{name}: {}", r.stderr);
        let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
        assert!(
            (v["min_hinge_mm"].as_f64().unwrap() - 80.0).abs() < 1e-6,
            "{v}"
        );
        let text = std::fs::read_to_string(d.join("n.json")).unwrap();
        assert!(
            !text.contains("null"),
            "{name}: non-finite numbers in the net"
        );
    }
}

#[test]
fn job_errors_name_the_file_and_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let out = d.join("out");
    let o = out.to_str().unwrap();
    let cases = [
        (
            "[sheets]\nsheet = \"nonsense\"\n",
            vec!["sheets.sheet", "unknown sheet"],
        ),
        (
            "[sheets]\nsheet = \"0x5\"\n",
            vec!["sheets.sheet", "width_mm"],
        ),
        (
            "[sheets]\nmaterial = \"balsa\"\n",
            vec!["sheets.material", "cardstock-300gsm"],
        ),
        ("[sheets]\nprofile = \"neon\"\n", vec!["sheets.profile"]),
        ("[tile]\na = 1e308\n", vec!["tile.a = 1e308", "0 < a <= 1"]),
        ("[tile]\nsize_mm = 1e-9\n", vec!["tile.size_mm = 1e-9"]),
        (
            "[net]\nenabled = false\n",
            vec!["net.enabled = false", "sheets.enabled"],
        ),
        (
            "[tile]\na = 0.7\nwidth = 0.2\n",
            vec!["line 3 in [tile]", "width"],
        ),
    ];
    for (text, needles) in cases {
        let job = write(d, "job.toml", text);
        let args = ["build", job.as_str(), "-o", o];
        let r = wf(&args);
        let mut all = needles.clone();
        all.push("job.toml: ");
        assert_input_error(&r, &args, &all);
        assert!(
            !r.stderr.contains("--"),
            "{text:?} names a flag: {}",
            r.stderr
        );
        assert!(!out.exists(), "{text:?} wrote output");
    }
    // Disabling both is fine.
    let job = write(
        d,
        "job.toml",
        "[net]\nenabled = false\n[sheets]\nenabled = false\n",
    );
    let r = wf(&["build", &job, "-o", o]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(!list(&out).contains(&"net.json".to_string()));
}

#[test]
fn job_paths_resolve_against_the_job_file_and_bom_cr_jobs_read() {
    let dir = tempfile::tempdir().unwrap();
    let jobs = dir.path().join("jobs");
    std::fs::create_dir(&jobs).unwrap();
    write(
        &jobs,
        "thin-card.toml",
        "[material.thin-card]\nthickness_mm = 0.2\nkerf_mm = 0.05\nfold = \"perforate\"\n\
         dash_mm = 2.0\ngap_mm = 1.0\nbridge_mm = 1.0\ntab_mm = 5.0\n",
    );
    write(
        &jobs,
        "beds.toml",
        "[sheet.my-bed]\nwidth_mm = 500.0\nheight_mm = 400.0\nmargin_mm = 5.0\n",
    );
    let text = "[output]\nformats = [\"obj\"]\n[sheets]\nmaterial = \"thin-card.toml\"\n\
                catalogues = [\"beds.toml\"]\nsheet = \"my-bed\"\npdf = false\n";
    // Run from another folder: the paths are relative to the job, not to the current folder.
    let elsewhere = tempfile::tempdir().unwrap();
    for (name, t) in [
        ("lf.toml", text.to_string()),
        (
            "bom-cr.toml",
            format!("\u{feff}{}", text.replace('\n', "\r")),
        ),
    ] {
        write(&jobs, name, &t);
        let out = dir.path().join(format!("out-{name}"));
        let job = jobs.join(name);
        let args = ["build", job.to_str().unwrap(), "-o", out.to_str().unwrap()];
        let r = run_in(&args, Some(elsewhere.path()), Sink::Capture, Sink::Capture);
        assert_eq!(r.code, Some(0), "{name}: {}", r.stderr);
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(summary["sheets"]["material"], "thin-card", "{name}");
        assert_eq!(summary["sheets"]["sheet"], "my-bed", "{name}");
    }
    assert!(list(elsewhere.path()).is_empty());
}

/// A net from `unfold`, as JSON, edited by `edit` and handed to `sheets`.
fn sheets_on_edited_net(edit: impl Fn(&mut serde_json::Value)) -> harness::Run {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let args = ["unfold", "-o", "n.json", "--obj", "n.obj"];
    assert_eq!(
        run_in(&args, Some(d), Sink::Capture, Sink::Capture).code,
        Some(0)
    );
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("n.json")).unwrap()).unwrap();
    edit(&mut v);
    std::fs::write(d.join("e.json"), v.to_string()).unwrap();
    let r = run_in(
        &["sheets", "e.json", "-o", "s"],
        Some(d),
        Sink::Capture,
        Sink::Capture,
    );
    if r.code != Some(0) {
        assert!(!d.join("s").exists(), "a refused net wrote sheets");
    }
    r
}

#[test]
fn nets_are_validated_before_drawing() {
    let ok = sheets_on_edited_net(|_| {});
    assert_eq!(ok.code, Some(0), "{}", ok.stderr);
    type Edit = fn(&mut serde_json::Value);
    let cases: Vec<(Edit, &str)> = vec![
        (|v| v["units"] = "inch".into(), "units: \"inch\""),
        (
            |v| v["folds"][0]["a"] = serde_json::json!([1e6, 1e6]),
            "folds[0].a: ",
        ),
        (
            |v| v["pieces"][0]["faces"][3]["face"] = 99_999.into(),
            "pieces[0].faces[3].face: ",
        ),
        (
            |v| v["pieces"][0]["tabs"][0]["face"] = 99_999.into(),
            "pieces[0].tabs[0].face: ",
        ),
        (|v| v["cuts"][0]["face"] = 99_999.into(), "cuts[0].face: "),
        (
            |v| v["folds"][1]["faces"][1] = 99_999.into(),
            "folds[1].faces[1]: ",
        ),
        (|v| v["cuts"][2]["piece"] = 7.into(), "cuts[2].piece: "),
        (
            |v| v["pieces"][0]["faces"][0]["polygon"][1] = serde_json::json!([1e300, 0.0]),
            "pieces[0].faces[0].polygon[1]: ",
        ),
        (
            |v| {
                let p = v["pieces"][0]["faces"][0]["polygon"]
                    .as_array_mut()
                    .unwrap();
                p.swap(0, 1);
            },
            "pieces[0].faces[0].polygon",
        ),
        (|v| v["pieces"] = serde_json::json!([]), "pieces: "),
    ];
    for (edit, needle) in cases {
        let r = sheets_on_edited_net(edit);
        assert_input_error(&r, &[needle], &[needle]);
    }
}

#[test]
fn shipped_meshes_go_through_unfold_and_sheets_with_default_settings() {
    // Features thinner than the default 0.1 mm kerf (fuze at 150 mm: 0.07 mm) used to be
    // refused. spot_quadrangulated (2928 faces) is left to the slower suites.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for mesh in [
        "cube",
        "fuze",
        "icosphere1",
        "icosphere2",
        "spot_control_mesh",
    ] {
        let path = format!("../shared/meshes/{mesh}.obj");
        let path = std::fs::canonicalize(&path).unwrap();
        let args = [
            "unfold",
            "--mesh",
            path.to_str().unwrap(),
            "--size",
            "150",
            "-o",
            "n.json",
            "--obj",
            "n.obj",
        ];
        let r = run_in(&args, Some(d), Sink::Capture, Sink::Capture);
        assert_eq!(r.code, Some(0), "{mesh}: {}", r.stderr);
        // Default material, profile and kerf; a sheet large enough for the piece (fitting
        // big pieces on A4 is the pages stage's job).
        let out = format!("s-{mesh}");
        let args = [
            "sheets",
            "n.json",
            "--sheet",
            "1200x1200",
            "--no-pdf",
            "-o",
            &out,
        ];
        let r = run_in(&args, Some(d), Sink::Capture, Sink::Capture);
        assert_eq!(r.code, Some(0), "{mesh}: {}", r.stderr);
        let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
        assert_eq!(v["kerf_mm"], 0.1, "{mesh}");
        assert!(d.join(&out).join("sheet-01.svg").exists(), "{mesh}");
    }
}
