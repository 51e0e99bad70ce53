//! The weave commands as users meet them: `pattern`, `weave`, the weave sample jobs (each
//! builds, with nets per type and `count` labelled copies on the sheets), and bad input (one
//! line naming the value and what is allowed, exit code 2, nothing written).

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
fn pattern_reports_matrix_verdict_and_notations() {
    let o = wf(&["pattern", "( C , 1 )", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(
        v["matrix"],
        serde_json::json!([[1, 1, 0, 0], [0, 1, 1, 0], [0, 0, 1, 1], [1, 0, 0, 1]])
    );
    assert_eq!(v["hangs_together"], true);
    assert_eq!(v["liftable"], serde_json::Value::Null);
    let n: Vec<&str> = v["notations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap())
        .collect();
    assert!(n.contains(&"twill-2/2") && n.contains(&"2/2/1") && n.contains(&"(C,1)"));
    let o = wf(&["pattern", "matrix:0010/1011/1000/1110", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["hangs_together"], false);
    assert_eq!(
        v["liftable"],
        serde_json::json!({"warps": [0, 2], "wefts": [0, 2]})
    );
    // The text picture: the top line is the last row; | = warp over.
    let o = wf(&["pattern", "twill-2/1"]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("row 2  | - |"), "{text}");
    assert!(text.contains("row 0  | | -"), "{text}");
    assert!(text.contains("hangs together: yes"), "{text}");
}

#[test]
fn weave_writes_the_files_and_a_json_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cyl");
    let o = wf(&[
        "weave",
        "--pattern",
        "twill-2/1",
        "--cells",
        "2x6",
        "--layout",
        "cylinder",
        "--thickness",
        "30",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["tiles"], 24);
    assert_eq!(v["hangs_together"], true);
    assert!(v["seconds"].as_f64().unwrap() >= 0.0);
    let types = v["types"].as_array().unwrap();
    assert_eq!(types.len(), 4);
    assert_eq!(
        types
            .iter()
            .map(|t| t["count"].as_u64().unwrap())
            .sum::<u64>(),
        24
    );
    for f in [
        "assembly.obj",
        "assembly.mtl",
        "placements.json",
        "types/A.obj",
        "types/D.obj",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let obj = std::fs::read_to_string(out.join("assembly.obj")).unwrap();
    assert!(obj.contains("mtllib assembly.mtl"));
    assert!(obj.contains("o tile-5-1-weft\nusemtl weft\n"));
    assert_eq!(obj.matches("\no tile-").count(), 24);
    // Deterministic: a second run writes the same bytes.
    let out2 = dir.path().join("cyl2");
    let o = wf(&[
        "weave",
        "--pattern",
        "twill-2/1",
        "--cells",
        "2x6",
        "--layout",
        "cylinder",
        "--thickness",
        "30",
        "-o",
        out2.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0));
    for f in ["assembly.obj", "placements.json", "types/B.obj"] {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(out2.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn weave_samples_build_with_a_net_per_type_and_labelled_copies() {
    let samples = [
        "plain-slab",
        "twill-slab",
        "satin-slab",
        "cylinder-plain",
        "cylinder-twill",
        "height-field-dome",
    ];
    let dir = tempfile::tempdir().unwrap();
    let results: Vec<(String, Output)> = std::thread::scope(|s| {
        let handles: Vec<_> = samples
            .chunks(3)
            .map(|chunk| {
                let dir = dir.path();
                s.spawn(move || {
                    chunk
                        .iter()
                        .map(|name| {
                            let job = format!("samples/{name}.toml");
                            let out = dir.join(name);
                            (
                                name.to_string(),
                                wf(&["build", &job, "-o", out.to_str().unwrap()]),
                            )
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    for (name, o) in results {
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let out = dir.path().join(&name);
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                .unwrap();
        let w = &v["weave"];
        let bill = w["types"].as_array().unwrap();
        let tiles = w["tiles"].as_u64().unwrap();
        assert_eq!(
            bill.iter()
                .map(|t| t["count"].as_u64().unwrap())
                .sum::<u64>(),
            tiles,
            "{name}"
        );
        let expected_types = match name.as_str() {
            n if n.ends_with("slab") => Some(1),
            n if n.starts_with("cylinder") => Some(4),
            _ => None,
        };
        if let Some(k) = expected_types {
            assert_eq!(bill.len(), k, "{name}");
        }
        let mut parts = 0;
        for t in bill {
            let label = t["label"].as_str().unwrap();
            assert!(
                out.join(format!("types/{label}.obj")).exists(),
                "{name} {label}"
            );
            assert!(
                out.join(format!("nets/{label}.json")).exists(),
                "{name} {label}"
            );
            parts += t["count"].as_u64().unwrap() * t["pieces"].as_u64().unwrap();
        }
        assert_eq!(v["sheets"]["parts"].as_u64().unwrap(), parts, "{name}");
        // Part labels carry the type label: the last copy of the first type is on a sheet.
        // Part names read `A a0.8 b0.5 n0 40mm #32`: the type label, the parameters, the copy.
        let last = format!("#{}<", bill[0]["count"]);
        let found = (1..=v["sheets"]["sheets"].as_u64().unwrap()).any(|k| {
            let svg = std::fs::read_to_string(out.join(format!("sheet-{k:02}.svg"))).unwrap();
            svg.split(">A ").skip(1).any(|t| t.contains(&last))
        });
        assert!(found, "{name}: no part labelled {last}");
        assert!(out.join("placements.json").exists() && out.join("assembly.obj").exists());
        preview_is_the_assembled_object(&name, &out, tiles as usize);
    }
}

/// `preview.svg` is in mm and draws every tile in its thread's colour; `preview.png` is a PNG
/// of the same picture at 8 px per mm.
fn preview_is_the_assembled_object(name: &str, out: &std::path::Path, tiles: usize) {
    let svg = std::fs::read_to_string(out.join("preview.svg")).unwrap();
    let tag = &svg[svg.find("<svg").unwrap()..];
    let tag = &tag[..tag.find('>').unwrap()];
    let number = |attr: &str| -> f64 {
        let at = tag.find(&format!("{attr}=\"")).unwrap() + attr.len() + 2;
        let v = &tag[at..];
        v[..v.find("mm").unwrap()].parse().unwrap()
    };
    let (w_mm, h_mm) = (number("width"), number("height"));
    assert!(svg.contains(&format!("{tiles} tiles")), "{name}: caption");
    let png = std::fs::read(out.join("preview.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{name}");
    let be = |i: usize| u32::from_be_bytes(png[i..i + 4].try_into().unwrap()) as f64;
    let (w_px, h_px) = (be(16), be(20));
    assert!(
        (w_px - (w_mm * 8.0).round()).abs() <= 1.0,
        "{name}: {w_px} px vs {w_mm} mm"
    );
    assert!(
        (h_px - (h_mm * 8.0).round()).abs() <= 1.0,
        "{name}: {h_px} px vs {h_mm} mm"
    );
}

#[test]
fn bad_weave_input_is_one_line_exit_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let out_s = out.to_str().unwrap();
    let wrong_size = dir.path().join("small.csv");
    std::fs::write(&wrong_size, "0,0,0\n0,0,0\n").unwrap();
    let not_numbers = dir.path().join("nan.csv");
    std::fs::write(&not_numbers, "0,0,0\n0,x,0\n0,0,0\n").unwrap();
    let (ws, nn) = (wrong_size.to_str().unwrap(), not_numbers.to_str().unwrap());
    let cases: Vec<Vec<&str>> = vec![
        vec!["--pattern", "(D,1)", "--cells", "4x4"],
        vec!["--pattern", "(0C,1)", "--cells", "4x4"],
        vec!["--pattern", "(C,7)", "--cells", "4x4"],
        vec!["--pattern", "matrix:01/1", "--cells", "4x4"],
        vec!["--pattern", "matrix:012/101", "--cells", "4x4"],
        vec!["--pattern", "tweed", "--cells", "4x4"],
        vec!["--pattern", "plain", "--cells", "0x4"],
        vec!["--pattern", "plain", "--cells", "5000x5000"],
        vec!["--pattern", "plain", "--cells", "4"],
        vec!["--pattern", "(2,0)", "--cells", "4x4"],
        vec!["--pattern", "plain", "--cells", "4x4", "--layout", "sphere"],
        vec!["--pattern", "plain", "--cells", "4x4", "--radius", "80"],
        vec![
            "--pattern",
            "plain",
            "--cells",
            "2x8",
            "--layout",
            "cylinder",
            "--radius",
            "10",
            "--thickness",
            "50",
        ],
        vec![
            "--pattern",
            "twill-2/1",
            "--cells",
            "2x8",
            "--layout",
            "cylinder",
        ],
        vec![
            "--pattern",
            "plain",
            "--cells",
            "2x8",
            "--layout",
            "cylinder",
            "--thickness",
            "0",
        ],
        vec![
            "--pattern",
            "plain",
            "--cells",
            "2x2",
            "--layout",
            "height-field",
            "--surface",
            ws,
        ],
        vec![
            "--pattern",
            "plain",
            "--cells",
            "2x2",
            "--layout",
            "height-field",
            "--surface",
            nn,
        ],
        vec![
            "--pattern",
            "plain",
            "--cells",
            "2x2",
            "--layout",
            "height-field",
            "--surface",
            "blob",
        ],
        vec![
            "--pattern",
            "plain",
            "--cells",
            "4x4",
            "--layout",
            "height-field",
            "--surface",
            "saddle",
            "--amplitude",
            "3000",
            "--thickness",
            "10",
        ],
        vec!["--pattern", "plain", "--cells", "4x4", "--a", "2"],
    ];
    for mut args in cases {
        let mut full = vec!["weave"];
        full.append(&mut args);
        full.extend(["-o", out_s]);
        let o = wf(&full);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{full:?}: {e}");
        assert_eq!(e.trim_end().lines().count(), 1, "{full:?}: {e}");
        assert!(e.contains("allowed"), "{full:?}: {e}");
        assert!(!out.exists(), "{full:?} wrote something");
    }
    let o = wf(&["pattern", "(D,1)"]);
    assert_eq!(o.status.code(), Some(2));
    // A job with a bad [weave] key is refused before anything is written.
    let job = dir.path().join("bad.toml");
    std::fs::write(
        &job,
        "[weave]\npattern = \"plain\"\ncells = \"4x4\"\nlayout = \"cone\"\n",
    )
    .unwrap();
    let o = wf(&["build", job.to_str().unwrap(), "-o", out_s]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("weave.layout"), "{}", stderr(&o));
    assert!(!Path::new(out_s).exists());
}
