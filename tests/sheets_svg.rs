//! Cut files end to end: real tile nets -> compose -> SVG, re-parsed with usvg and checked the
//! way a laser operator's software would read them.

use glam::DVec2;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::single::SingleFloatOverlay;
use std::collections::BTreeMap;
use usvg::tiny_skia_path::PathSegment;
use wovenfold::net::{Net, NetFace, Piece};
use wovenfold::sheets::compose::{
    ComposeError, ComposeInput, ComposeOptions, Composition, compose,
};
use wovenfold::sheets::kerf::{point_segment_distance, signed_area2};
use wovenfold::sheets::material::{Catalogue, MaterialError};
use wovenfold::sheets::svg::write_svg;
use wovenfold::unfold::{UnfoldOptions, unfold};
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

/// A dash endpoint may be this far (mm) from its fold line: 3 written decimals and f32 parsing.
const ON_FOLD_MM: f64 = 1e-3;
/// Largest overlap area (mm^2) of two parts' outer outlines.
const OVERLAP_MM2: f64 = 1e-6;
/// usvg's pixels per mm (96 dpi).
const PX_PER_MM: f64 = 96.0 / 25.4;

fn net(scheme: Scheme, rounds: u32) -> Net {
    let smoothing = Smoothing::new(scheme, rounds).unwrap();
    let t = Tile::new(&TileParams::new(0.8, 0.5, smoothing, 50.0).unwrap()).unwrap();
    unfold(&t.scaled(), &UnfoldOptions::default()).unwrap().net
}

fn input(
    nets: Vec<(String, Net, usize)>,
    material: &str,
    sheet: &str,
    profile: &str,
) -> ComposeInput {
    let c = Catalogue::builtin();
    ComposeInput {
        nets,
        material: c.material(material).unwrap().clone(),
        sheet: c.sheet(sheet).unwrap(),
        profile: c.profile(profile).unwrap().clone(),
        title: "wovenfold test kit".into(),
        params_text: vec!["a = 0.8, b = 0.5, size 50 mm".into()],
        options: ComposeOptions::default(),
    }
}

/// Every path under the group with id `group_id` (any depth), in mm, with its part group id.
fn paths_in(tree: &usvg::Tree, layer: &str) -> Vec<(String, Vec<DVec2>, bool)> {
    fn walk(
        g: &usvg::Group,
        part: &str,
        inside: bool,
        layer: &str,
        out: &mut Vec<(String, Vec<DVec2>, bool)>,
    ) {
        let inside = inside || g.id() == layer;
        // Part groups are "part-PART-LAYER".
        let suffix = format!("-{layer}");
        let part = match g.id().strip_suffix(&suffix) {
            Some(p) if p.starts_with("part-") => p,
            _ => part,
        };
        for n in g.children() {
            match n {
                usvg::Node::Group(c) => walk(c, part, inside, layer, out),
                usvg::Node::Path(p) if inside => {
                    let t = p.abs_transform();
                    let (mut pts, mut closed) = (Vec::new(), false);
                    for s in p.data().segments() {
                        match s {
                            PathSegment::MoveTo(q) | PathSegment::LineTo(q) => {
                                let mut q = q;
                                t.map_point(&mut q);
                                pts.push(DVec2::new(q.x as f64, q.y as f64) / PX_PER_MM);
                            }
                            PathSegment::Close => closed = true,
                            _ => panic!("only straight segments are written"),
                        }
                    }
                    out.push((part.to_string(), pts, closed));
                }
                _ => {}
            }
        }
    }
    let mut out = Vec::new();
    walk(tree.root(), "", false, layer, &mut out);
    out
}

fn parse(svg: &str) -> usvg::Tree {
    usvg::Tree::from_str(svg, &usvg::Options::default()).expect("valid SVG")
}

/// Fold segments of every part in sheet coordinates: net folds and tab hinges of its piece.
fn fold_segments(inp: &ComposeInput, comp: &Composition) -> BTreeMap<String, Vec<(DVec2, DVec2)>> {
    let mut m = BTreeMap::new();
    for p in &comp.report.parts {
        let net = &inp.nets[p.net].1;
        let mut segs: Vec<(DVec2, DVec2)> = net
            .folds
            .iter()
            .filter(|f| f.piece == p.piece)
            .map(|f| (f.a, f.b))
            .collect();
        for t in &net.pieces[p.piece].tabs {
            let c = net
                .cuts
                .iter()
                .find(|c| c.piece == p.piece && c.edge == t.edge && c.face == t.face);
            segs.push(
                c.map(|c| (c.a, c.b))
                    .unwrap_or((t.polygon[0], t.polygon[1])),
            );
        }
        let segs = segs
            .into_iter()
            .map(|(a, b)| (p.placed.to_sheet(a), p.placed.to_sheet(b)))
            .collect();
        m.insert(format!("part-{}", p.id), segs);
    }
    m
}

fn ring(points: &[DVec2]) -> Vec<[f64; 2]> {
    points.iter().map(|p| [p.x, p.y]).collect()
}

/// All checks on one composed job, for one profile.
fn check_job(inp: &ComposeInput) -> Composition {
    let comp = compose(inp).unwrap();
    assert_eq!(comp.drawings.len(), comp.report.sheets);
    assert!(comp.report.sheets > 0);
    let folds = fold_segments(inp, &comp);
    for (k, d) in comp.drawings.iter().enumerate() {
        let svg = write_svg(d, &inp.profile);
        assert_eq!(svg, write_svg(d, &inp.profile), "deterministic");
        // Size in mm, viewBox in mm, and they agree.
        let doc = usvg::roxmltree::Document::parse(&svg).unwrap();
        let root = doc.root_element();
        let (w, h) = (inp.sheet.width_mm, inp.sheet.height_mm);
        let mm = |v: f64| format!("{}mm", wovenfold::sheets::compose::fmt_mm(v));
        assert_eq!(root.attribute("width"), Some(mm(w).as_str()));
        assert_eq!(root.attribute("height"), Some(mm(h).as_str()));
        let vb: Vec<f64> = root
            .attribute("viewBox")
            .unwrap()
            .split(' ')
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(vb, [0.0, 0.0, w, h]);
        let tree = parse(&svg);
        assert!((tree.size().width() as f64 / PX_PER_MM - w).abs() < 1e-3);
        assert!((tree.size().height() as f64 / PX_PER_MM - h).abs() < 1e-3);
        assert!(svg.contains(&format!("colour profile \"{}\"", inp.profile.name)));
        if inp.profile.print {
            assert!(
                svg.contains("stroke-dasharray"),
                "print folds are dashed lines"
            );
        } else {
            assert!(
                !svg.contains("stroke-dasharray"),
                "laser output never uses stroke-dasharray"
            );
        }
        // Outer cuts: closed, inside the sheet, one per part, no two overlapping.
        let outer = paths_in(&tree, "outer-cut");
        let on_sheet = comp.report.parts.iter().filter(|p| p.sheet == k).count();
        assert_eq!(outer.len(), on_sheet, "sheet {k}");
        for (part, pts, closed) in &outer {
            assert!(*closed, "{part}: outer cut is closed");
            assert!(
                pts.iter()
                    .all(|p| p.x >= 0.0 && p.y >= 0.0 && p.x <= w && p.y <= h)
            );
        }
        for i in 0..outer.len() {
            for j in i + 1..outer.len() {
                let inter = ring(&outer[i].1).overlay(
                    &ring(&outer[j].1),
                    OverlayRule::Intersect,
                    FillRule::NonZero,
                );
                let area: f64 = inter
                    .iter()
                    .flatten()
                    .map(|r| {
                        0.5 * signed_area2(
                            &r.iter().map(|p| DVec2::new(p[0], p[1])).collect::<Vec<_>>(),
                        )
                    })
                    .sum();
                assert!(
                    area.abs() < OVERLAP_MM2,
                    "{} and {} overlap by {area} mm^2",
                    outer[i].0,
                    outer[j].0
                );
            }
        }
        // Every fold dash lies on a fold edge of its part.
        for layer in ["fold-mountain", "fold-valley"] {
            let dashes = paths_in(&tree, layer);
            assert!(!dashes.is_empty(), "sheet {k} has {layer} lines");
            for (part, pts, closed) in dashes {
                assert!(
                    !closed && pts.len() == 2,
                    "{part}: a dash is one open segment"
                );
                let segs = folds
                    .get(&part)
                    .unwrap_or_else(|| panic!("no part {part:?}; have {:?}", folds.keys()));
                let on = segs.iter().any(|&(a, b)| {
                    point_segment_distance(pts[0], a, b) < ON_FOLD_MM
                        && point_segment_distance(pts[1], a, b) < ON_FOLD_MM
                });
                assert!(on, "{part}: dash {pts:?} is on no fold");
            }
        }
        // The reference bar: 100 x 10 mm on the annotation layer, never compensated.
        let is_bar = |p: &[DVec2]| {
            let mut sides = [p[0].distance(p[1]), p[1].distance(p[2])];
            sides.sort_by(f64::total_cmp);
            (sides[0] - 10.0).abs() < 1e-3 && (sides[1] - 100.0).abs() < 1e-3
        };
        let bars = paths_in(&tree, "annotation")
            .into_iter()
            .filter(|(_, p, c)| *c && p.len() == 4 && is_bar(p))
            .count();
        assert_eq!(bars, 1, "one 100 x 10 mm reference bar on sheet {k}");
        assert!(svg.contains(&format!(
            "100 mm, kerf {} mm",
            wovenfold::sheets::compose::fmt_mm(comp.report.kerf_mm)
        )));
    }
    comp
}

#[test]
fn laser_boxes_default_tile_on_a4() {
    let inp = input(
        vec![("warp".into(), net(Scheme::Corner, 0), 2)],
        "cardstock-300gsm",
        "A4",
        "boxes",
    );
    let comp = check_job(&inp);
    assert_eq!(comp.report.parts.len(), 2);
    assert_eq!(comp.report.kerf_mm, 0.1);
    assert!(comp.report.utilisation.iter().all(|&u| u > 0.0 && u < 1.0));
}

#[test]
fn laser_bureau_many_copies_and_two_tiles_on_a_bed() {
    let nets = vec![
        ("warp".into(), net(Scheme::Corner, 0), 4),
        ("smooth".into(), net(Scheme::Limit, 2), 2),
    ];
    let comp = check_job(&input(nets, "polypropylene-0.5mm", "bed-600x400", "bureau"));
    assert_eq!(comp.report.parts.len(), 6);
    let ids: Vec<&str> = comp.report.parts.iter().map(|p| p.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "warp-1", "warp-2", "warp-3", "warp-4", "smooth-1", "smooth-2"
        ]
    );
}

#[test]
fn print_profile_smoothed_tile() {
    let comp = check_job(&input(
        vec![("warp".into(), net(Scheme::Limit, 3), 1)],
        "paper-160gsm",
        "A4",
        "print",
    ));
    assert_eq!(comp.report.kerf_mm, 0.0, "printed nets are not compensated");
    let svg = write_svg(
        &comp.drawings[0],
        &Catalogue::builtin().profile("print").unwrap().clone(),
    );
    assert!(
        svg.contains(r#"id="tab-fill""#)
            && svg.contains("valley fold")
            && svg.contains("print at 100 %")
    );
}

#[test]
fn same_input_same_bytes() {
    let inp = input(
        vec![("warp".into(), net(Scheme::Vertex, 2), 3)],
        "petg-0.3mm",
        "bed-300x200",
        "boxes",
    );
    let run = || -> Vec<String> {
        let comp = compose(&inp).unwrap();
        comp.drawings
            .iter()
            .map(|d| write_svg(d, &inp.profile))
            .collect()
    };
    assert_eq!(run(), run());
}

/// The picture check: writes the example sheet of docs/cut-files.md (the default tile, card,
/// boxes profile, 300 x 200 mm bed) to `$CARGO_TARGET_TMPDIR/sheets-example/` for rendering
/// with `rsvg-convert` (see the docs).
#[test]
fn example_sheet_for_the_picture_check() {
    for (profile, sheet) in [("boxes", "bed-300x200"), ("print", "A4")] {
        let inp = input(
            vec![("warp".into(), net(Scheme::Corner, 0), 1)],
            "cardstock-300gsm",
            sheet,
            profile,
        );
        let comp = check_job(&inp);
        assert_eq!(
            comp.report.sheets, 1,
            "one default tile fits one {sheet} sheet"
        );
        let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("sheets-example");
        std::fs::create_dir_all(&dir).unwrap();
        let svg = write_svg(&comp.drawings[0], &inp.profile);
        std::fs::write(dir.join(format!("{profile}-sheet-01.svg")), svg).unwrap();
    }
}

#[test]
fn unknown_names_list_the_options() {
    let c = Catalogue::builtin();
    let e = c.material("plywood-3mm").unwrap_err();
    assert!(matches!(&e, MaterialError::Unknown { available, .. } if available.len() >= 5));
    let msg = e.to_string();
    for m in [
        "paper-160gsm",
        "cardstock-300gsm",
        "greyboard-1mm",
        "polypropylene-0.5mm",
        "petg-0.3mm",
    ] {
        assert!(msg.contains(m), "{msg}");
    }
    let msg = c.profile("lightburn").unwrap_err().to_string();
    assert!(
        msg.contains("boxes") && msg.contains("bureau") && msg.contains("print"),
        "{msg}"
    );
    let msg = c.sheet("B5").unwrap_err().to_string();
    assert!(
        msg.contains("A4")
            && msg.contains("Letter")
            && msg.contains("A3")
            && msg.contains("bed-600x400"),
        "{msg}"
    );
}

/// A 20 x 20 square with a 10 x 0.3 mm strip on its top edge: a 0.3 mm feature (the strip's
/// ends).
fn sliver_net() -> Net {
    let mut n = Net::empty(2);
    let sq = vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(20.0, 0.0),
        DVec2::new(20.0, 20.0),
        DVec2::new(0.0, 20.0),
    ];
    let strip = vec![
        DVec2::new(5.0, 20.0),
        DVec2::new(15.0, 20.0),
        DVec2::new(15.0, 20.3),
        DVec2::new(5.0, 20.3),
    ];
    n.pieces.push(Piece {
        id: 0,
        faces: vec![
            NetFace {
                face: 0,
                polygon: sq,
            },
            NetFace {
                face: 1,
                polygon: strip,
            },
        ],
        tabs: vec![],
    });
    n
}

/// A feature thinner than the kerf (a 0.3 mm strip at kerf 0.5) is cut, not refused: the
/// beam runs around it (kerf::tests covers notches and holes narrower than the kerf).
#[test]
fn features_thinner_than_the_kerf_are_cut() {
    let mut c = Catalogue::builtin();
    let file = tempfile::NamedTempFile::new().unwrap();
    std::fs::write(
        file.path(),
        "[material.thick-beam]\nthickness_mm = 3.0\nkerf_mm = 0.5\nfold = \"score\"\n\
         dash_mm = 5.0\ngap_mm = 1.0\nbridge_mm = 2.0\ntab_mm = 5.0\n",
    )
    .unwrap();
    let m = c.material_arg(file.path().to_str().unwrap()).unwrap();
    assert_eq!(m.name, "thick-beam");
    let mut inp = input(
        vec![("sliver".into(), sliver_net(), 1)],
        "cardstock-300gsm",
        "A4",
        "boxes",
    );
    inp.material = m;
    let comp = compose(&inp).unwrap();
    assert_eq!(comp.report.kerf_mm, 0.5);
    let raw = wovenfold::sheets::kerf::piece_outline(&sliver_net().pieces[0]).unwrap();
    let cut = wovenfold::sheets::kerf::compensate(&raw, 0.5)
        .unwrap()
        .outline;
    let top = cut
        .outer
        .iter()
        .map(|p| p.y)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(
        (top - 20.55).abs() < 1e-6,
        "the strip keeps its 0.3 mm: top {top}"
    );
    // The same net at the card's 0.1 mm kerf is fine too.
    let inp = input(
        vec![("sliver".into(), sliver_net(), 1)],
        "cardstock-300gsm",
        "A4",
        "boxes",
    );
    assert!(compose(&inp).is_ok());
}

#[test]
fn piece_larger_than_the_sheet_names_piece_and_sizes() {
    let inp = input(
        vec![("warp".into(), net(Scheme::Corner, 0), 1)],
        "cardstock-300gsm",
        "50x40",
        "boxes",
    );
    // A face of the 50 mm tile fits a 40 x 30 mm area in no rotation: splitting cannot help.
    let e = compose(&inp).unwrap_err();
    assert!(matches!(e, ComposeError::PieceTooLarge { .. }), "{e:?}");
    let msg = e.to_string();
    assert!(
        msg.contains("\"warp-1") && msg.contains("50 x 40 mm") && msg.contains("40.0 x 30.0"),
        "{msg}"
    );
    if let ComposeError::PieceTooLarge {
        part_w_mm,
        part_h_mm,
        ..
    } = e
    {
        assert!(
            part_w_mm.max(part_h_mm) > 40.0,
            "the piece's own size is named"
        );
    }
}

#[test]
fn bad_jobs_are_errors() {
    let n = net(Scheme::Corner, 0);
    let inp = input(
        vec![("warp".into(), n.clone(), 0)],
        "cardstock-300gsm",
        "A4",
        "boxes",
    );
    assert!(matches!(compose(&inp), Err(ComposeError::Nothing)));
    let inp = input(
        vec![("warp".into(), n.clone(), 1), ("Warp".into(), n, 1)],
        "cardstock-300gsm",
        "A4",
        "boxes",
    );
    assert!(matches!(
        compose(&inp),
        Err(ComposeError::DuplicateTile { .. })
    ));
}

fn square(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<DVec2> {
    vec![
        DVec2::new(x0, y0),
        DVec2::new(x1, y0),
        DVec2::new(x1, y1),
        DVec2::new(x0, y1),
    ]
}

/// Four faces around a 10 x 10 mm hole, and a slit: faces 0 and 1 touch along a cut edge.
fn holed_net() -> Net {
    use wovenfold::net::{Cut, Fold, FoldKind};
    let mut n = Net::empty(5);
    let faces = vec![
        square(0.0, 0.0, 15.0, 10.0),
        square(15.0, 0.0, 30.0, 10.0),
        square(20.0, 10.0, 30.0, 20.0),
        square(0.0, 20.0, 30.0, 30.0),
        square(0.0, 10.0, 10.0, 20.0),
    ];
    n.pieces.push(Piece {
        id: 0,
        faces: faces
            .into_iter()
            .enumerate()
            .map(|(face, polygon)| NetFace { face, polygon })
            .collect(),
        tabs: vec![],
    });
    let fold = |edge, a: (f64, f64), b: (f64, f64), faces, kind| Fold {
        piece: 0,
        edge,
        a: DVec2::new(a.0, a.1),
        b: DVec2::new(b.0, b.1),
        faces,
        angle_deg: 90.0,
        kind,
    };
    n.folds = vec![
        fold(1, (20.0, 10.0), (30.0, 10.0), [1, 2], FoldKind::Mountain),
        fold(2, (20.0, 20.0), (30.0, 20.0), [2, 3], FoldKind::Valley),
        fold(3, (0.0, 20.0), (10.0, 20.0), [3, 4], FoldKind::Mountain),
        fold(4, (0.0, 10.0), (10.0, 10.0), [4, 0], FoldKind::Valley),
    ];
    let cut = |face, a: (f64, f64), b: (f64, f64)| Cut {
        edge: 0,
        piece: 0,
        face,
        a: DVec2::new(a.0, a.1),
        b: DVec2::new(b.0, b.1),
        label: 1,
    };
    n.cuts = vec![
        cut(0, (15.0, 0.0), (15.0, 10.0)),
        cut(1, (15.0, 10.0), (15.0, 0.0)),
    ];
    n
}

#[test]
fn holes_and_slits_are_inner_cuts() {
    let inp = input(
        vec![("holed".into(), holed_net(), 1)],
        "greyboard-1mm",
        "A4",
        "boxes",
    );
    let comp = compose(&inp).unwrap();
    assert_eq!(comp.report.slits, 1);
    let tree = parse(&write_svg(&comp.drawings[0], &inp.profile));
    let inner = paths_in(&tree, "inner-cut");
    assert_eq!(inner.len(), 2, "the hole and the slit");
    let hole = inner.iter().find(|(_, _, closed)| *closed).expect("hole");
    let area = 0.5 * signed_area2(&hole.1).abs();
    let k = 0.15;
    assert!(
        (area - (10.0 - k) * (10.0 - k)).abs() < 1e-2,
        "hole shrinks by kerf/2 each side: {area}"
    );
    let slit = inner.iter().find(|(_, _, closed)| !*closed).expect("slit");
    assert!(
        (slit.1[0].distance(slit.1[1]) - 10.0).abs() < 1e-3,
        "the slit is the full cut edge"
    );
    let outer = &paths_in(&tree, "outer-cut")[0].1;
    let area = 0.5 * signed_area2(outer).abs();
    assert!(
        (area - (30.0 + k) * (30.0 + k)).abs() < 1e-2,
        "outline grows by kerf/2: {area}"
    );
}

#[test]
fn a_net_referring_to_a_missing_piece_is_an_error() {
    let mut n = holed_net();
    n.folds[2].piece = 3;
    let inp = input(vec![("holed".into(), n, 1)], "greyboard-1mm", "A4", "boxes");
    let e = compose(&inp).unwrap_err();
    assert!(e.to_string().contains("fold 2 refers to piece 3"), "{e}");
}

/// Regression: on this tile a tab corner touches the next face; growing the outline closed
/// the gap into an extra ring, which used to be a "topology changed" error. (If the unfolder
/// stops placing tabs that touch faces, the gap counts drop to zero and the test still holds;
/// `kerf::tests::a_gap_narrower_than_the_kerf_closes_into_a_hole` keeps the case covered.)
#[test]
fn tab_touching_a_face_gives_a_hole_and_a_slit_not_an_error() {
    let smoothing = Smoothing::new(Scheme::Corner, 3).unwrap();
    let t = Tile::new(&TileParams::new(1.0, 1.0, smoothing, 50.0).unwrap()).unwrap();
    let n = unfold(&t.scaled(), &UnfoldOptions::default()).unwrap().net;
    let inp = input(
        vec![("t".into(), n, 1)],
        "greyboard-1mm",
        "bed-600x400",
        "boxes",
    );
    let comp = check_job(&inp);
    assert!(comp.report.closed_gaps > 0);
    assert!(
        comp.report.slits >= comp.report.closed_gaps,
        "every gap got a slit"
    );
    assert!(
        comp.report
            .notes
            .iter()
            .any(|n| n.contains("narrower than the kerf"))
    );
    let tree = parse(&write_svg(&comp.drawings[0], &inp.profile));
    let holes = paths_in(&tree, "inner-cut")
        .into_iter()
        .filter(|(_, _, c)| *c)
        .count();
    assert_eq!(holes, comp.report.closed_gaps);
}
