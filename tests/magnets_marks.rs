//! Pocket marks on the nets and the sheets: every pocket lands inside a face of the net at
//! true distances; the drawn marks stay inside their face, clear of fold lines and edge
//! numbers; thick material gets kerf-compensated holes cut before the outer cut; the marks go
//! to the mirrored back (the inside of the tile).

use glam::DVec2;
use wovenfold::magnets::{MagnetPlan, MagnetSpec, plan};
use wovenfold::mesh::Mesh;
use wovenfold::net::Net;
use wovenfold::sheets::compose::marks::{
    MARK_CLEAR_MM, PocketMark, disc_inside, hole_radius, pocket_marks,
};
use wovenfold::sheets::compose::{
    CAP_HEIGHT_EM, ComposeInput, ComposeOptions, Composition, TEXT_ADVANCE_EM, compose_with_pockets,
};
use wovenfold::sheets::drawing::{Drawing, Operation, TextItem};
use wovenfold::sheets::kit::{SheetsRequest, make_sheets_with_pockets, print_back, split_back};
use wovenfold::sheets::material::Catalogue;
use wovenfold::weave::layout::{WeaveRequest, WeaveSpec};
use wovenfold::weave::{NoProgress, build};
use wovenfold::{Tile, TileParams};

/// Positions compared after a rigid map (mm).
const EPS_MM: f64 = 1e-6;

struct Case {
    net: Net,
    mesh: Mesh,
    plan: MagnetPlan,
    marks: Vec<PocketMark>,
}

fn twill(cell_mm: f64) -> Case {
    let req = WeaveRequest {
        pattern: "twill-2/1".into(),
        layout: "planar".into(),
        cells: "3x3".into(),
        ..WeaveRequest::default()
    };
    let spec = WeaveSpec::from_request(&req, "", cell_mm, &|_| Err(String::new())).unwrap();
    let tile = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
    let w = build(&spec, &tile, &NoProgress).unwrap();
    let p = plan(&w, &MagnetSpec::default()).unwrap();
    let u = wovenfold::unfold::unfold(&w.types[0].mesh, &Default::default()).unwrap();
    let mine: Vec<_> = p
        .pockets
        .iter()
        .filter(|k| k.type_index == 0)
        .cloned()
        .collect();
    let marks = pocket_marks(&u.net, &u.mesh, &mine, 3.0);
    Case {
        net: u.net,
        mesh: u.mesh,
        plan: p,
        marks,
    }
}

fn input(c: &Case, copies: usize, material: &str, profile: &str) -> ComposeInput {
    let cat = Catalogue::builtin();
    ComposeInput {
        nets: vec![("A".into(), c.net.clone(), copies)],
        material: cat.material(material).unwrap().clone(),
        sheet: cat.sheet("bed-600x400").unwrap(),
        profile: cat.profile(profile).unwrap().clone(),
        title: "pockets".into(),
        params_text: vec![],
        options: ComposeOptions::default(),
    }
}

#[test]
fn pockets_map_onto_the_net_at_true_distances() {
    let c = twill(50.0);
    assert_eq!(c.marks.len(), c.plan.pockets.len());
    assert_eq!(c.marks.len(), 4);
    assert_eq!(c.marks.iter().filter(|m| m.pole == "N").count(), 2);
    assert!(c.mesh.faces.len() > 4);
    for pair in c.marks.chunks(2) {
        assert_eq!(pair[0].face, pair[1].face);
        let d = (pair[0].centre - pair[1].centre).length();
        assert!((d - 2.0 * c.plan.offset_mm).abs() < EPS_MM, "{d}");
        assert_ne!(pair[0].pole, pair[1].pole);
    }
}

/// Centre of a drawn pole letter (its anchor is the baseline middle, upright).
fn letter_centre(t: &TextItem) -> DVec2 {
    assert_eq!(t.rotate_deg, 0.0);
    t.pos - DVec2::new(0.0, 0.5 * CAP_HEIGHT_EM * t.size_mm)
}

/// The glyph box of an etched text (sheet coordinates), as `oriented_text` anchors it.
fn text_box(t: &TextItem) -> Vec<DVec2> {
    let a = t.rotate_deg.to_radians();
    let al = DVec2::new(a.cos(), a.sin());
    let tops = DVec2::new(al.y, -al.x);
    let c = t.pos + tops * (0.5 * CAP_HEIGHT_EM * t.size_mm);
    let hw = 0.5 * t.text.chars().count() as f64 * TEXT_ADVANCE_EM * t.size_mm;
    let hh = 0.5 * CAP_HEIGHT_EM * t.size_mm;
    vec![
        c - al * hw - tops * hh,
        c + al * hw - tops * hh,
        c + al * hw + tops * hh,
        c - al * hw + tops * hh,
    ]
}

fn seg_dist(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let t = ((p - a).dot(d) / d.length_squared().max(1e-300)).clamp(0.0, 1.0);
    p.distance(a + d * t)
}

/// Distance from a point to a convex polygon (0 inside).
fn poly_dist(p: DVec2, q: &[DVec2]) -> f64 {
    let n = q.len();
    let inside = (0..n).all(|i| (q[(i + 1) % n] - q[i]).perp_dot(p - q[i]) >= 0.0)
        || (0..n).all(|i| (q[(i + 1) % n] - q[i]).perp_dot(p - q[i]) <= 0.0);
    if inside {
        return 0.0;
    }
    (0..n)
        .map(|i| seg_dist(p, q[i], q[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

/// Expected mark centres of every part on `sheet`, in sheet coordinates, with the part id
/// and the face polygon (sheet coordinates), from the net and the placements alone.
fn expected(
    comp: &Composition,
    marks: &[PocketMark],
    sheet: usize,
) -> Vec<(String, DVec2, Vec<DVec2>, &'static str)> {
    let mut out = Vec::new();
    for part in comp.report.parts.iter().filter(|p| p.sheet == sheet) {
        let net = &comp.nets[part.net];
        for m in marks.iter().filter(|m| m.piece == part.piece) {
            let face = net.pieces[part.piece]
                .faces
                .iter()
                .find(|f| f.face == m.face)
                .unwrap();
            let poly: Vec<DVec2> = face
                .polygon
                .iter()
                .map(|&p| part.placed.to_sheet(p))
                .collect();
            out.push((
                part.id.clone(),
                part.placed.to_sheet(m.centre),
                poly,
                m.pole,
            ));
        }
    }
    out
}

fn rings(d: &Drawing, op: Operation) -> Vec<(String, Vec<DVec2>)> {
    d.paths
        .iter()
        .filter(|p| p.op == op && p.closed)
        .map(|p| (p.part.clone().unwrap_or_default(), p.points.clone()))
        .collect()
}

#[test]
fn marks_stay_inside_their_face_clear_of_folds_and_numbers() {
    let c = twill(50.0);
    let comp = compose_with_pockets(
        &input(&c, 2, "cardstock-300gsm", "boxes"),
        std::slice::from_ref(&c.marks),
    )
    .unwrap();
    assert_eq!((comp.report.pocket_marks, comp.report.pocket_holes), (8, 0));
    // The net was not split: the expected marks come from it directly.
    assert_eq!(comp.nets[0], c.net);
    let mut seen = 0;
    for (s, d) in comp.drawings.iter().enumerate() {
        let want = expected(&comp, &c.marks, s);
        let drawn = rings(d, Operation::PocketMark);
        assert_eq!(drawn.len(), want.len());
        let letters: Vec<&TextItem> = d
            .texts
            .iter()
            .filter(|t| t.op == Operation::PocketMark)
            .collect();
        assert_eq!(letters.len(), want.len());
        for (part, centre, face, pole) in &want {
            // The ring drawn there: every vertex on the magnet's circle.
            let (_, ring) = drawn
                .iter()
                .find(|(p, r)| {
                    p == part && r.iter().all(|v| (v.distance(*centre) - 3.0).abs() < EPS_MM)
                })
                .unwrap_or_else(|| panic!("no ring of radius 3 at {centre} on {part}"));
            assert!(ring.len() >= 16);
            // Inside its face with the clearance: no fold or cut line of the face touches it.
            assert!(
                disc_inside(face, *centre, 3.0, MARK_CLEAR_MM - 1e-9),
                "{part} {centre}"
            );
            // Its letter, centred in it, the glyph box inside the circle.
            let l = letters
                .iter()
                .find(|t| letter_centre(t).distance(*centre) < EPS_MM)
                .unwrap();
            assert_eq!(l.text, *pole);
            let half = DVec2::new(0.5 * TEXT_ADVANCE_EM, 0.5 * CAP_HEIGHT_EM) * l.size_mm;
            assert!(half.length() < 3.0 && l.size_mm >= 3.0, "{}", l.size_mm);
            // Clear of every fold dash and tab hinge of the sheet.
            for p in d.paths.iter().filter(|p| {
                matches!(
                    p.op,
                    Operation::FoldMountain | Operation::FoldValley | Operation::TabHinge
                )
            }) {
                for w in p.points.windows(2) {
                    assert!(seg_dist(*centre, w[0], w[1]) >= 3.0 + MARK_CLEAR_MM - 1e-9);
                }
            }
            // Clear of every edge-match number and part label.
            for t in d.texts.iter().filter(|t| t.op == Operation::Etch) {
                let dist = poly_dist(*centre, &text_box(t));
                assert!(dist >= 3.0 + MARK_CLEAR_MM - 1e-9, "{:?} {dist}", t.text);
            }
            seen += 1;
        }
    }
    assert_eq!(seen, 8);
}

#[test]
fn greyboard_2mm_cuts_compensated_holes_before_the_outer_cut() {
    let c = twill(50.0);
    let inp = input(&c, 2, "greyboard-2mm", "boxes");
    assert_eq!(inp.material.thickness_mm, 2.0);
    let kerf = inp.material.kerf_mm;
    let comp = compose_with_pockets(&inp, std::slice::from_ref(&c.marks)).unwrap();
    assert_eq!((comp.report.pocket_marks, comp.report.pocket_holes), (0, 8));
    // The beam path: the magnet's radius less half the kerf, so the hole is 6 mm across.
    let rc = 3.0 - 0.5 * kerf;
    assert!((hole_radius(3.0, kerf) - 2.925).abs() < 1e-12);
    let mut seen = 0;
    for (s, d) in comp.drawings.iter().enumerate() {
        assert!(rings(d, Operation::PocketMark).is_empty());
        let holes = rings(d, Operation::InnerCut);
        for (part, centre, face, pole) in expected(&comp, &c.marks, s) {
            let (_, ring) = holes
                .iter()
                .find(|(p, r)| {
                    *p == part && r.iter().all(|v| (v.distance(centre) - rc).abs() < EPS_MM)
                })
                .unwrap_or_else(|| panic!("no hole of radius {rc} at {centre} on {part}"));
            // Chords stay within the tolerance of the true circle, never outside it.
            for (k, v) in ring.iter().enumerate() {
                let m = 0.5 * (*v + ring[(k + 1) % ring.len()]);
                let sag = rc - m.distance(centre);
                assert!((0.0..0.011).contains(&sag), "{sag}");
            }
            assert!(disc_inside(&face, centre, 3.0, MARK_CLEAR_MM - 1e-9));
            // The pole letter beside the hole, inside the face, clear of the hole.
            let l = d
                .texts
                .iter()
                .filter(|t| {
                    t.op == Operation::PocketMark && t.part.as_deref() == Some(part.as_str())
                })
                .map(|t| (t, letter_centre(t)))
                .filter(|(_, lc)| lc.distance(centre) < 3.0 + 6.0)
                .min_by(|a, b| a.1.distance(centre).total_cmp(&b.1.distance(centre)))
                .unwrap();
            assert_eq!(l.0.text, pole);
            let half =
                (DVec2::new(0.5 * TEXT_ADVANCE_EM, 0.5 * CAP_HEIGHT_EM) * l.0.size_mm).length();
            assert!(l.1.distance(centre) >= 3.0 + half, "letter over the hole");
            assert!(disc_inside(&face, l.1, half, MARK_CLEAR_MM - 1e-9));
            seen += 1;
        }
        // Cut order in the file: inner cuts (the holes) before the outer cut.
        let svg = wovenfold::sheets::svg::write_svg(d, &inp.profile);
        let (i, o) = (
            svg.find("id=\"inner-cut\"").unwrap(),
            svg.find("id=\"outer-cut\"").unwrap(),
        );
        assert!(i < o);
        assert!(svg.find("id=\"pocket-mark\"").unwrap() < i);
    }
    assert_eq!(seen, 8);
    // 1 mm board is marked, not holed.
    let one = compose_with_pockets(
        &input(&c, 1, "greyboard-1mm", "boxes"),
        std::slice::from_ref(&c.marks),
    )
    .unwrap();
    assert_eq!((one.report.pocket_marks, one.report.pocket_holes), (4, 0));
}

#[test]
fn marks_go_to_the_mirrored_back() {
    let c = twill(50.0);
    let comp = compose_with_pockets(
        &input(&c, 1, "cardstock-300gsm", "boxes"),
        std::slice::from_ref(&c.marks),
    )
    .unwrap();
    let d = &comp.drawings[0];
    let (front, back) = split_back(d, 1, 5.0, false);
    assert!(front.paths.iter().all(|p| p.op != Operation::PocketMark));
    assert!(front.texts.iter().all(|t| t.op != Operation::PocketMark));
    // Valleys stay on the front unless asked for.
    assert!(front.paths.iter().any(|p| p.op == Operation::FoldValley));
    let fr = rings(d, Operation::PocketMark);
    let br = rings(&back, Operation::PocketMark);
    assert_eq!(fr.len(), 4);
    assert_eq!(br.len(), 4);
    for ((_, a), (_, b)) in fr.iter().zip(&br) {
        for (p, q) in a.iter().zip(b) {
            assert!((p.x - (d.width_mm - q.x)).abs() < 1e-12 && p.y == q.y);
        }
    }
    // Registration holes on the back, rings on the front, as for valleys from the back.
    assert_eq!(rings(&back, Operation::InnerCut).len(), 3);
    // Printed: a back page, no registration holes, a note on both.
    let (pf, pb) = print_back(d, 1, 10.0);
    assert!(pf.paths.iter().all(|p| p.op != Operation::PocketMark));
    assert_eq!(rings(&pb, Operation::PocketMark).len(), 4);
    assert!(rings(&pb, Operation::InnerCut).is_empty());
    let text = |d: &Drawing| {
        d.texts
            .iter()
            .map(|t| t.text.clone())
            .collect::<Vec<_>>()
            .join(" ")
    };
    assert!(text(&pb).contains("BACK of sheet 1") && text(&pb).contains("flip on short edge"));
    assert!(text(&pf).contains("next page"));
}

#[test]
fn sheets_of_a_magnet_kit_have_backs_in_svg_and_pdf() {
    let c = twill(50.0);
    let req = SheetsRequest {
        nets: vec![("A".into(), c.net.clone(), 1)],
        material: "cardstock-300gsm".into(),
        sheet: "A4".into(),
        profile: "boxes".into(),
        catalogues: vec![],
        title: "pockets".into(),
        params_text: vec![],
        pdf: true,
        valleys_from_back: false,
        options: ComposeOptions::default(),
    };
    let f = make_sheets_with_pockets(&req, std::slice::from_ref(&c.marks)).unwrap();
    assert_eq!(f.backs.len(), f.svgs.len());
    assert!(!f.svgs[0].contains("id=\"pocket-mark\""));
    assert!(f.backs[0].contains("id=\"pocket-mark\""));
    assert_eq!(f.backs[0].matches(">N</text>").count(), 2);
    assert_eq!(f.backs[0].matches(">S</text>").count(), 2);
    let pdf = lopdf::Document::load_mem(f.pdf.as_ref().unwrap()).unwrap();
    assert_eq!(pdf.get_pages().len(), 2 * f.report.sheets);
    // Without pockets: no backs, one page per sheet.
    let g = make_sheets_with_pockets(&req, &[]).unwrap();
    assert!(g.backs.is_empty());
    let pdf = lopdf::Document::load_mem(g.pdf.as_ref().unwrap()).unwrap();
    assert_eq!(pdf.get_pages().len(), g.report.sheets);
}

#[test]
fn every_pocket_of_every_sample_layout_is_marked_inside_a_face() {
    use wovenfold::sheets::compose::marks::layout_marks;
    let req = |pattern: &str, layout: &str, cells: &str| WeaveRequest {
        pattern: pattern.into(),
        layout: layout.into(),
        cells: cells.into(),
        ..WeaveRequest::default()
    };
    let cases = [
        req("plain", "planar", "4x4"),
        req("twill-2/1", "planar", "6x3"),
        req("satin-5", "planar", "5x5"),
        WeaveRequest {
            thickness_mm: Some(40.0),
            ..req("plain", "cylinder", "2x8")
        },
        WeaveRequest {
            radius_mm: Some(60.0),
            thickness_mm: Some(30.0),
            ..req("twill-2/1", "cylinder", "2x9")
        },
        WeaveRequest {
            surface: Some("dome".into()),
            amplitude_mm: Some(30.0),
            thickness_mm: Some(30.0),
            ..req("plain", "height-field", "4x4")
        },
    ];
    let tile = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
    for r in cases {
        let spec = WeaveSpec::from_request(&r, "", 40.0, &|_| Err(String::new())).unwrap();
        let w = build(&spec, &tile, &NoProgress).unwrap();
        let p = plan(&w, &MagnetSpec::default()).unwrap();
        let mut total = 0;
        for (k, t) in w.types.iter().enumerate() {
            let u = wovenfold::unfold::unfold(&t.mesh, &Default::default()).unwrap();
            let mine: Vec<_> = p
                .pockets
                .iter()
                .filter(|x| x.type_index == k)
                .cloned()
                .collect();
            let marks = pocket_marks(&u.net, &u.mesh, &mine, 3.0);
            assert_eq!(marks.len(), mine.len(), "{} type {}", r.cells, t.label);
            for holes in [false, true] {
                for l in layout_marks(&u.net, &marks, holes) {
                    let face = u.net.pieces[l.mark.piece]
                        .faces
                        .iter()
                        .find(|f| f.face == l.mark.face)
                        .unwrap();
                    for (c, rad) in l.discs() {
                        assert!(
                            disc_inside(&face.polygon, c, rad, MARK_CLEAR_MM - 1e-9),
                            "{} {} type {}: {c} r {rad} (holes {holes})",
                            r.layout,
                            r.cells,
                            t.label
                        );
                    }
                }
            }
            total += marks.len();
        }
        assert_eq!(total, p.pockets.len());
        assert!(total >= 4);
    }
}
