//! Unit tests of [`super`].
use super::*;
use crate::net::{NetFace, Piece, Tab};

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<DVec2> {
    vec![
        DVec2::new(x0, y0),
        DVec2::new(x1, y0),
        DVec2::new(x1, y1),
        DVec2::new(x0, y1),
    ]
}

fn piece(faces: Vec<Vec<DVec2>>, tabs: Vec<Vec<DVec2>>) -> Piece {
    Piece {
        id: 0,
        faces: faces
            .into_iter()
            .enumerate()
            .map(|(face, polygon)| NetFace { face, polygon })
            .collect(),
        tabs: tabs
            .into_iter()
            .map(|polygon| Tab {
                edge: 0,
                face: 0,
                polygon,
            })
            .collect(),
    }
}

#[test]
fn square_area_is_closed_form_for_a_miter() {
    for (side, kerf) in [(20.0, 0.2), (50.0, 0.08), (3.0, 0.15), (137.5, 0.1)] {
        let o = piece_outline(&piece(vec![rect(0.0, 0.0, side, side)], vec![])).unwrap();
        let c = compensate(&o, kerf).unwrap().outline;
        let want = (side + kerf) * (side + kerf);
        assert!(
            (c.area() - want).abs() < 1e-6,
            "side {side} kerf {kerf}: {} vs {want}",
            c.area()
        );
    }
}

#[test]
fn rectangle_and_offset_distance() {
    let (w, h, kerf) = (80.0, 30.0, 0.2);
    let o = piece_outline(&piece(vec![rect(-10.0, 5.0, w - 10.0, h + 5.0)], vec![])).unwrap();
    let c = compensate(&o, kerf).unwrap().outline;
    assert!((c.area() - (w + kerf) * (h + kerf)).abs() < 1e-6);
    // Every point of every compensated edge is kerf/2 from the original outline.
    let n = c.outer.len();
    for i in 0..n {
        for t in [0.1, 0.5, 0.9] {
            let p = c.outer[i].lerp(c.outer[(i + 1) % n], t);
            let d = point_ring_distance(p, &o.outer);
            assert!((d - 0.5 * kerf).abs() < 1e-6, "distance {d} at {p}");
        }
    }
    assert!(
        signed_area2(&c.outer) > 0.0,
        "outer ring stays counter-clockwise"
    );
}

#[test]
fn faces_and_tabs_unite_and_holes_shrink() {
    // A ring of four rectangles around a 10 x 10 hole, plus a tab on the outside.
    let faces = vec![
        rect(0.0, 0.0, 30.0, 10.0),
        rect(20.0, 10.0, 30.0, 20.0),
        rect(0.0, 20.0, 30.0, 30.0),
        rect(0.0, 10.0, 10.0, 20.0),
    ];
    let tab = vec![
        DVec2::new(30.0, 0.0),
        DVec2::new(0.0, 0.0),
        DVec2::new(5.0, -5.0),
        DVec2::new(25.0, -5.0),
    ];
    let mut tab_ccw = tab.clone();
    tab_ccw.reverse();
    let o = piece_outline(&piece(faces, vec![tab_ccw])).unwrap();
    assert_eq!(o.holes.len(), 1);
    assert!(
        (o.area() - (900.0 - 100.0 + 125.0)).abs() < 1e-9,
        "area {}",
        o.area()
    );
    let kerf = 0.2;
    let c = compensate(&o, kerf).unwrap().outline;
    assert_eq!(c.holes.len(), 1);
    let hole_area = -0.5 * signed_area2(&c.holes[0]);
    assert!(
        (hole_area - (10.0 - kerf).powi(2)).abs() < 1e-6,
        "hole {hole_area}"
    );
    for p in &c.holes[0] {
        assert!((point_ring_distance(*p, &o.holes[0]) - 0.5 * kerf).abs() < 1e-6);
    }
}

#[test]
fn features_smaller_than_the_kerf_are_cut_not_refused() {
    // A 0.1 mm square at kerf 0.2: the beam runs around it, 0.1 mm out, corners mitred.
    let o = piece_outline(&piece(vec![rect(0.0, 0.0, 0.1, 0.1)], vec![])).unwrap();
    assert!(o.smallest_feature().unwrap().length_mm < 0.2);
    let c = compensate(&o, 0.2).unwrap();
    assert!(
        (c.outline.area() - 0.3 * 0.3).abs() < 1e-9,
        "{}",
        c.outline.area()
    );
    assert!(c.filled.is_none() && c.narrow_holes.is_empty());
    // A 0.15 mm square hole at kerf 0.16 cannot shrink by 0.08: it is cut as far inside as
    // it allows (just under half its width), not dropped and not refused.
    let faces = vec![
        rect(0.0, 0.0, 30.0, 10.0),
        rect(10.15, 10.0, 30.0, 10.15),
        rect(0.0, 10.15, 30.0, 20.0),
        rect(0.0, 10.0, 10.0, 10.15),
    ];
    let o = piece_outline(&piece(faces, vec![])).unwrap();
    assert_eq!(o.holes.len(), 1);
    let ok = compensate(&o, 0.1).unwrap();
    assert!(ok.narrow_holes.is_empty() && ok.outline.holes.len() == 1);
    let c = compensate(&o, 0.16).unwrap();
    assert_eq!(c.narrow_holes.len(), 1);
    let inset = c.narrow_holes[0].inset_mm;
    assert!(inset > 0.07 && inset <= 0.075, "inset {inset}");
    assert_eq!(c.outline.holes.len(), 1, "the hole is still cut");
    for p in &c.outline.holes[0] {
        let d = point_ring_distance(*p, &o.holes[0]);
        assert!((d - inset).abs() < 1e-6 || d > inset, "{p}: {d}");
    }
}

#[test]
fn notches_narrower_than_the_kerf_are_reported_as_passed_over() {
    // A 10 mm square with a 0.05 mm wide, 2 mm deep slot from its top edge.
    let faces = vec![
        rect(0.0, 0.0, 4.975, 10.0),
        rect(5.025, 0.0, 10.0, 10.0),
        rect(4.975, 0.0, 5.025, 8.0),
    ];
    let o = piece_outline(&piece(faces, vec![])).unwrap();
    let c = compensate(&o, 0.1).unwrap();
    let f = c.filled.expect("the slot bottom is passed over");
    assert!(f.vertices >= 2, "{f:?}");
    assert!((f.depth_mm - 2.0).abs() < 0.06, "{f:?}");
    assert!((f.at.y - 8.0).abs() < 1e-9, "{f:?}");
    // The same slot is cut at a kerf narrower than it.
    assert!(compensate(&o, 0.04).unwrap().filled.is_none());
    // An L shape's inner corner is an ordinary fillet, not a passed-over notch.
    let l = piece_outline(&piece(
        vec![rect(0.0, 0.0, 10.0, 2.0), rect(0.0, 2.0, 2.0, 10.0)],
        vec![],
    ))
    .unwrap();
    assert!(compensate(&l, 0.2).unwrap().filled.is_none());
}

#[test]
fn a_gap_narrower_than_the_kerf_closes_into_a_hole() {
    // A C shape whose arms nearly meet: a 0.05 mm slot, 2 mm long, into a 6 x 6 room.
    let faces = vec![
        rect(0.0, 0.0, 10.0, 2.0),
        rect(0.0, 2.0, 2.0, 8.0),
        rect(0.0, 8.0, 10.0, 10.0),
        rect(8.0, 5.0, 10.0, 8.0),
        rect(8.0, 2.0, 10.0, 4.95),
    ];
    let o = piece_outline(&piece(faces, vec![])).unwrap();
    assert!(o.holes.is_empty());
    let wide = compensate(&o, 0.04).unwrap();
    assert!(wide.closed_gaps.is_empty() && wide.outline.holes.is_empty());
    let c = compensate(&o, 0.1).unwrap();
    assert_eq!(c.closed_gaps.len(), 1);
    // The slit runs through the slot, from the room's hole to the outer ring.
    let (p, q) = c.closed_gaps[0].slit.expect("a slit through the slot");
    assert!(
        (p.y - q.y).abs() < 0.05 && p.y > 4.95 && p.y < 5.0,
        "{p} {q}"
    );
    assert!((p.distance(q) - 2.1).abs() < 1e-3, "{p} {q}");
    assert_eq!(c.outline.holes.len(), 1, "the room is cut out as a hole");
    let room = -0.5 * signed_area2(&c.outline.holes[0]);
    assert!((room - 5.9 * 5.9).abs() < 0.2, "room {room}");
}

#[test]
fn smooth_curves_are_one_feature() {
    // A 64-gon of radius 10: chords of about 1 mm, but no corner.
    let ring: Vec<DVec2> = (0..64)
        .map(|i| DVec2::from_angle(i as f64 * std::f64::consts::TAU / 64.0) * 10.0)
        .collect();
    let o = Outline {
        outer: ring,
        holes: vec![],
    };
    let f = o.smallest_feature().unwrap();
    assert!(f.length_mm > 60.0);
    assert!(compensate(&o, 1.5).is_ok());
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let nan = piece(
        vec![vec![DVec2::ZERO, DVec2::X, DVec2::new(f64::NAN, 1.0)]],
        vec![],
    );
    assert!(matches!(
        piece_outline(&nan),
        Err(KerfError::NonFinite { .. })
    ));
    assert!(matches!(
        piece_outline(&piece(vec![], vec![])),
        Err(KerfError::Empty { .. })
    ));
    let apart = piece(
        vec![rect(0.0, 0.0, 1.0, 1.0), rect(5.0, 0.0, 6.0, 1.0)],
        vec![],
    );
    assert!(matches!(
        piece_outline(&apart),
        Err(KerfError::Disconnected { shapes: 2, .. })
    ));
    let o = piece_outline(&piece(vec![rect(0.0, 0.0, 1.0, 1.0)], vec![])).unwrap();
    assert!(matches!(
        compensate(&o, -0.1),
        Err(KerfError::InvalidKerf { .. })
    ));
    assert_eq!(compensate(&o, 0.0).unwrap().outline, o);
}
