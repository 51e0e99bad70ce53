use super::*;
use crate::net::{Cut, Fold, FoldKind, NetFace, Piece, Tab};

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

/// Two 10 mm squares joined by a fold, one cut edge on each side, a tab on one of them.
fn net() -> Net {
    let mut n = Net::empty(2);
    n.pieces.push(Piece {
        id: 0,
        faces: vec![
            NetFace {
                face: 0,
                polygon: vec![v(0., 0.), v(10., 0.), v(10., 10.), v(0., 10.)],
            },
            NetFace {
                face: 1,
                polygon: vec![v(10., 0.), v(20., 0.), v(20., 10.), v(10., 10.)],
            },
        ],
        tabs: vec![Tab {
            edge: 0,
            face: 0,
            polygon: vec![v(0., 0.), v(2., -3.), v(8., -3.), v(10., 0.)],
        }],
    });
    n.folds.push(Fold {
        piece: 0,
        edge: 1,
        a: v(10., 0.),
        b: v(10., 10.),
        faces: [0, 1],
        angle_deg: 90.0,
        kind: FoldKind::Mountain,
    });
    n.cuts.push(Cut {
        edge: 0,
        piece: 0,
        face: 0,
        a: v(0., 0.),
        b: v(10., 0.),
        label: 1,
    });
    n.cuts.push(Cut {
        edge: 0,
        piece: 0,
        face: 1,
        a: v(10., 0.),
        b: v(20., 0.),
        label: 1,
    });
    n
}

fn field_of(n: &Net) -> String {
    match validate(n) {
        Err(NetError::Invalid { field, message }) => {
            assert!(!message.contains('\n'), "{message}");
            field
        }
        other => panic!("expected a field error, got {other:?}"),
    }
}

#[test]
fn a_good_net_passes_and_round_trips() {
    let mut n = net();
    validate(&n).unwrap();
    // Read without seams (a net written before they existed): numbered on reading.
    let read = Net::from_json(&n.to_json()).unwrap();
    n.number_seams();
    assert_eq!(read, n);
    assert_eq!(n.seams.len(), 1);
    assert_eq!(Net::from_json(&n.to_json()).unwrap(), n);
}

#[test]
fn seams_are_checked() {
    type Edit = fn(&mut Net);
    let cases: Vec<(Edit, &str)> = vec![
        (|n| n.seams[0].number = 2, "seams[0].number"),
        (|n| n.seams[0].text = "7".into(), "seams[0].text"),
        (|n| n.seams[0].sides[1] = vec![], "seams[0].sides"),
        (|n| n.seams[0].sides[1] = vec![9], "seams[0].sides[1][0]"),
        (|n| n.seams[0].sides[1] = vec![0], "seams[0].sides[1][0]"),
        (|n| n.cuts[1].label = 3, "seams[0].sides[1][0]"),
        (|n| n.seams[0].edges = vec![1], "seams[0].sides[0][0]"),
    ];
    for (edit, field) in cases {
        let mut n = net();
        n.number_seams();
        edit(&mut n);
        assert_eq!(field_of(&n), field);
    }
}

#[test]
fn every_corruption_names_its_field() {
    type Edit = fn(&mut Net);
    let cases: Vec<(Edit, &str)> = vec![
        (|n| n.units = "inch".into(), "units"),
        (|n| n.schema = "other".into(), "schema"),
        (|n| n.version = 9, "version"),
        (|n| n.pieces.clear(), "pieces"),
        (|n| n.pieces[0].id = 3, "pieces[0].id"),
        (
            |n| n.pieces[0].faces[1].face = 99_999,
            "pieces[0].faces[1].face",
        ),
        (|n| n.pieces[0].faces[1].face = 0, "pieces[0].faces[1].face"),
        (
            |n| n.pieces[0].tabs[0].face = 99_999,
            "pieces[0].tabs[0].face",
        ),
        (|n| n.pieces[0].tabs[0].edge = 7, "pieces[0].tabs[0].edge"),
        (|n| n.cuts[0].face = 99_999, "cuts[0].face"),
        (|n| n.cuts[1].piece = 5, "cuts[1].piece"),
        (|n| n.folds[0].faces = [0, 99_999], "folds[0].faces[1]"),
        (|n| n.folds[0].faces = [0, 0], "folds[0].faces"),
        (|n| n.folds[0].a = v(1e6, 1e6), "folds[0].a"),
        (|n| n.folds[0].b = v(5., 5.), "folds[0].b"),
        (|n| n.folds[0].angle_deg = 500.0, "folds[0].angle_deg"),
        (|n| n.cuts[0].b = v(1e300, 0.), "cuts[0].b"),
        (
            |n| n.pieces[0].faces[0].polygon[2] = v(1e308, 10.),
            "pieces[0].faces[0].polygon[2]",
        ),
        (
            |n| n.pieces[0].faces[0].polygon[2] = v(f64::NAN, 10.),
            "pieces[0].faces[0].polygon[2]",
        ),
        (
            |n| n.pieces[0].faces[0].polygon.reverse(),
            "pieces[0].faces[0].polygon",
        ),
        (
            // A bow tie: edges 0 and 2 cross.
            |n| n.pieces[0].faces[0].polygon.swap(1, 2),
            "pieces[0].faces[0].polygon",
        ),
        (
            |n| n.pieces[0].tabs[0].polygon.truncate(2),
            "pieces[0].tabs[0].polygon",
        ),
        (
            |n| n.pieces[0].faces[1].polygon[1] = v(10., 0.),
            "pieces[0].faces[1].polygon[0]",
        ),
        (
            |n| {
                let c = n.cuts[0].clone();
                n.cuts.push(c);
            },
            "cuts[2].edge",
        ),
    ];
    for (edit, field) in cases {
        let mut n = net();
        edit(&mut n);
        assert_eq!(field_of(&n), field);
    }
}

#[test]
fn json_level_errors() {
    let text = net().to_json().replace("90.0", "1e400");
    assert!(matches!(Net::from_json(&text), Err(NetError::Json(_))));
    assert!(matches!(Net::from_json("{}"), Err(NetError::Json(_))));
    let mut value: serde_json::Value = serde_json::from_str(&net().to_json()).unwrap();
    value["folds"][0]["a"] = serde_json::json!([1e6, 1e6]);
    let e = Net::from_json(&value.to_string()).unwrap_err().to_string();
    assert!(e.starts_with("folds[0].a: "), "{e}");
    // A byte order mark is fine.
    assert!(Net::from_json(&format!("\u{feff}{}", net().to_json())).is_ok());
}

#[test]
fn simplicity_is_decided_exactly() {
    let sq = [v(0., 0.), v(4., 0.), v(4., 4.), v(0., 4.)];
    assert_eq!(first_crossing(&sq), None);
    // A vertex touching a non-adjacent edge (a pinch).
    let pinch = [v(0., 0.), v(4., 0.), v(4., 4.), v(2., 0.), v(0., 4.)];
    assert!(first_crossing(&pinch).is_some());
    // An edge running back along its predecessor (a spike of zero width).
    let spike = [
        v(0., 0.),
        v(4., 0.),
        v(4., 4.),
        v(4., 6.),
        v(4., 5.),
        v(0., 4.),
    ];
    assert!(first_crossing(&spike).is_some());
    // Nearly touching but apart by one ulp-ish gap: simple.
    let close = [v(0., 0.), v(4., 0.), v(4., 4.), v(2., 1e-12), v(0., 4.)];
    assert_eq!(first_crossing(&close), None);
    // A large regular polygon is simple (and the sweep handles it quickly).
    let n = 100_000;
    let big: Vec<DVec2> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            v(100.0 * t.cos(), 100.0 * t.sin())
        })
        .collect();
    assert_eq!(first_crossing(&big), None);
    polygon("big", &big).unwrap();
}
