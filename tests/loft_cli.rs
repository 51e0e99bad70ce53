//! `wovenfold loft` and `[loft]` jobs as users meet them: the kit folder (layers.json in the
//! documented shape, meshes, sheets, guide), byte-identical reruns, the sample jobs, and bad
//! input (one line naming the value and the allowed range, exit code 2, nothing written).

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

fn small(dir: &Path) -> Output {
    wf(&[
        "loft",
        "--cells",
        "2",
        "--sites",
        "6",
        "--layers",
        "9",
        "--size",
        "60",
        "--thickness",
        "7.5",
        "-o",
        dir.to_str().unwrap(),
    ])
}

#[test]
fn loft_writes_layers_meshes_sheets_and_guide() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("kit");
    let o = small(&dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["case"], 1);
    assert_eq!(v["lines"], 4);
    for f in [
        "layers.json",
        "layers-preview.svg",
        "tiles/tile-01.obj",
        "tiles/tile-04.stl",
        "sheet-01.svg",
        "stacking-guide.svg",
        "sheets.pdf",
        "stacking-guide.pdf",
        "summary.json",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    // layers.json: {"layers": [{"y", "lines": [{"line", "polygons": [{"outer", "holes"}]}]}]}
    let l: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("layers.json")).unwrap()).unwrap();
    let layers = l["layers"].as_array().unwrap();
    assert_eq!(layers.len(), 9);
    assert_eq!(l.as_object().unwrap().len(), 1);
    assert_eq!(layers[0]["y"], 30.0);
    assert_eq!(layers[8]["y"], -30.0);
    for layer in layers {
        let lines = layer["lines"].as_array().unwrap();
        assert_eq!(lines.len(), 4);
        let mut area = 0.0;
        for (k, line) in lines.iter().enumerate() {
            assert_eq!(line["line"], k + 1);
            assert_eq!(line.as_object().unwrap().len(), 2);
            for poly in line["polygons"].as_array().unwrap() {
                assert_eq!(poly.as_object().unwrap().len(), 2);
                let ring = |r: &serde_json::Value| -> f64 {
                    let p: Vec<(f64, f64)> = r
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|q| (q[0].as_f64().unwrap(), q[1].as_f64().unwrap()))
                        .collect();
                    assert!(
                        p.iter()
                            .all(|q| q.0.abs() <= 30.0 + 1e-9 && q.1.abs() <= 30.0 + 1e-9)
                    );
                    // Shoelace in (x, z): counter-clockwise seen from +y is negative here.
                    -(0..p.len())
                        .map(|i| {
                            let (a, b) = (p[i], p[(i + 1) % p.len()]);
                            a.0 * b.1 - b.0 * a.1
                        })
                        .sum::<f64>()
                        / 2.0
                };
                let outer = ring(&poly["outer"]);
                assert!(outer > 0.0);
                area += outer;
                for h in poly["holes"].as_array().unwrap() {
                    let a = ring(h);
                    assert!(a < 0.0);
                    area += a;
                }
            }
        }
        assert!((area - 3600.0).abs() < 1e-4, "{area}");
    }
    // The summary: watertight tiles with the expected volume, a kit with rods.
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for t in s["tiles"].as_array().unwrap() {
        assert_eq!(t["closed"], true);
        let (got, want) = (
            t["volume_mm3"].as_f64().unwrap(),
            t["expected_volume_mm3"].as_f64().unwrap(),
        );
        assert!((got - want).abs() < 1e-9 * want);
    }
    assert_eq!(s["kit"]["slices"], 36);
    assert_eq!(s["kit"]["vertical_scale"], 1.0);
    assert!(s["kit"]["sheets"].as_u64().unwrap() >= 1);
    let svg = std::fs::read_to_string(dir.join("sheet-01.svg")).unwrap();
    assert!(svg.contains("T1-L1") && svg.contains("inner-cut") && svg.contains("outer-cut"));
    let pdf = std::fs::read(dir.join("sheets.pdf")).unwrap();
    assert!(pdf.starts_with(b"%PDF"));
}

#[test]
fn reruns_are_byte_identical() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    assert_eq!(small(&a).status.code(), Some(0));
    assert_eq!(small(&b).status.code(), Some(0));
    let mut names: Vec<_> = walk(&a);
    names.sort();
    assert!(names.len() >= 10);
    for n in names {
        assert_eq!(
            std::fs::read(a.join(&n)).unwrap(),
            std::fs::read(b.join(&n)).unwrap(),
            "{n}"
        );
    }
}

fn walk(root: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p.strip_prefix(root).unwrap().to_string_lossy().into_owned());
            }
        }
    }
    out
}

#[test]
fn bad_input_is_one_line_exit_2_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["--cells", "0"], "--cells"),
        (&["--cells", "3"], "--cells"),
        (&["--pattern", "twill", "--cells", "6"], "--cells"),
        (&["--sites", "0"], "--sites"),
        (&["--sites", "100000"], "--sites"),
        (&["--layers", "1"], "--layers"),
        (&["--layers", "99999999"], "--layers"),
        (&["--length", "0"], "--length"),
        (&["--length", "nan"], "--length"),
        (&["--offset", "1"], "--offset"),
        (&["--ramp", ""], "--ramp"),
        (&["--ramp", "1,-0.5,1"], "--ramp"),
        (&["--ramp", "bell:-1"], "--ramp"),
        (&["--length", "1.5"], "--length"),
        (&["--length", "1.7", "--ramp", "1,0.95,1"], "--length"),
        (&["--pattern", "satin"], "--pattern"),
        (&["--rod", "-2"], "--rod"),
        (&["--thickness", "0"], "--thickness"),
        (&["--size", "0"], "--size"),
        (&["--formats", "ply"], "--formats"),
        (&["--sheet", "A9"], "sheet"),
    ];
    for (i, (args, name)) in cases.iter().enumerate() {
        let dir = tmp.path().join(format!("out{i}"));
        let mut all = vec!["loft", "--layers", "5", "--sites", "4"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["-o", dir.to_str().unwrap()]);
        let o = wf(&all);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert_eq!(e.trim_end().lines().count(), 1, "{args:?}: {e}");
        assert!(e.contains(name), "{args:?}: {e}");
        assert!(!e.contains("panicked"), "{args:?}: {e}");
        assert!(!dir.exists(), "{args:?}: something was written");
    }
    // A job with the same mistakes names its keys.
    for (text, key) in [
        ("[loft]\nlayers = 0\n", "loft.layers"),
        ("[loft]\nramp = []\n", "loft.ramp"),
        ("[loft]\nramp = [1, -2, 1]\n", "loft.ramp"),
        ("[loft]\nsize_mm = -5\n", "loft.size_mm"),
        ("[loft]\nlength = 1.6\n", "loft.length"),
        ("[loft]\nrod_mm = 0\nlayers = 5\n", "loft.rod_mm"),
        ("[loft]\nwidth = 3\n", "width"),
    ] {
        let job = tmp.path().join("bad.toml");
        std::fs::write(&job, text).unwrap();
        let dir = tmp.path().join("job-out");
        let o = wf(&["build", job.to_str().unwrap(), "-o", dir.to_str().unwrap()]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{text}: {e}");
        assert_eq!(e.trim_end().lines().count(), 1, "{text}: {e}");
        assert!(e.contains(key), "{text}: {e}");
        assert!(!dir.exists(), "{text}");
    }
}

#[test]
fn loft_samples_build() {
    let names = [
        "loft-plain-case1",
        "loft-plain-case2",
        "loft-twill-case1",
        "loft-twill-case2",
        "loft-twill-case2-extended",
    ];
    let tmp = tempfile::tempdir().unwrap();
    for name in names {
        let out = tmp.path().join(name);
        let job = format!("samples/{name}.toml");
        let o = wf(&["build", &job, "-o", out.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(s["layers"], 41, "{name}");
        assert_eq!(s["sites"], 20, "{name}");
        let case = if name.contains("case1") { 1 } else { 2 };
        assert_eq!(s["case"], case, "{name}");
        assert_eq!(s["cross_without_scaling"], case == 2, "{name}");
        assert!(
            s["layer_checks"]
                .as_array()
                .unwrap()
                .iter()
                .all(|l| l["partition"] == true && l["curve_violations"] == 0)
        );
        for t in s["tiles"].as_array().unwrap() {
            assert_eq!(t["closed"], true, "{name}");
        }
        assert!(s["kit"]["sheets"].as_u64().unwrap() >= 1, "{name}");
        let holes: usize = s["layer_checks"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| {
                l["holes"].as_u64().unwrap() as usize
                    + l["disconnected_lines"].as_u64().unwrap() as usize
            })
            .sum();
        if name.ends_with("extended") {
            assert!(holes > 0, "{name}: the offset opens no gap");
        }
    }
}
