use wovenfold::sheets::compose::{ComposeInput, ComposeOptions, compose};
use wovenfold::sheets::material::Catalogue;
use wovenfold::sheets::svg::write_svg;
use wovenfold::unfold::{UnfoldOptions, unfold};
use wovenfold::{Tile, TileParams, Smoothing, Scheme};

#[test]
fn explore() {
    let c = Catalogue::builtin();
    for (s, n, prof, sheet, copies) in [(Scheme::Corner, 0, "boxes", "A4", 2), (Scheme::Limit, 3, "print", "A4", 1), (Scheme::Corner, 0, "bureau", "bed-600x400", 6)] {
        let t = Tile::new(&TileParams::new(0.8, 0.5, Smoothing::new(s, n).unwrap(), 50.0).unwrap()).unwrap();
        let u = unfold(&t.scaled(), &UnfoldOptions::default()).unwrap();
        println!("tabs {:?} pieces {}", u.tabs, u.net.pieces.len());
        let input = ComposeInput {
            nets: vec![("warp".into(), u.net.clone(), copies)],
            material: c.material("cardstock-300gsm").unwrap().clone(),
            sheet: c.sheet(sheet).unwrap(),
            profile: c.profile(prof).unwrap().clone(),
            title: "wovenfold test".into(),
            params_text: vec!["a = 0.8, b = 0.5, smoothing corner x0, size 50 mm".into()],
            options: ComposeOptions::default(),
        };
        let t0 = std::time::Instant::now();
        let comp = compose(&input).unwrap();
        println!("{prof}: {:?} sheets {} util {:?} notes {:?} in {:?}", comp.report.sheets, comp.drawings.len(), comp.report.utilisation, comp.report.notes, t0.elapsed());
        for (i, d) in comp.drawings.iter().enumerate() {
            std::fs::write(format!("/tmp/explore/{prof}-{i}.svg"), write_svg(d, &input.profile)).unwrap();
        }
    }
}

#[test]
fn dbg_union() {
    use i_overlay::core::fill_rule::FillRule;
    use i_overlay::core::overlay_rule::OverlayRule;
    use i_overlay::float::overlay::FloatOverlay;
    let t = Tile::new(&TileParams::new(0.8, 0.5, Smoothing::new(Scheme::Limit, 3).unwrap(), 50.0).unwrap()).unwrap();
    let u = unfold(&t.scaled(), &UnfoldOptions::default()).unwrap();
    let p = &u.net.pieces[0];
    let contours: Vec<Vec<[f64; 2]>> = p.faces.iter().map(|f| &f.polygon).chain(p.tabs.iter().map(|t| &t.polygon)).map(|r| r.iter().map(|q| [q.x, q.y]).collect()).collect();
    let shapes = FloatOverlay::<[f64; 2], i32>::from_subj(&contours).overlay(OverlayRule::Subject, FillRule::NonZero);
    for s in &shapes { let r: Vec<glam::DVec2> = s[0].iter().map(|q| glam::DVec2::new(q[0], q[1])).collect(); println!("shape rings {} n {} area {} first {:?}", s.len(), r.len(), wovenfold::sheets::kerf::signed_area2(&r)/2.0, &r[..r.len().min(6)]); }
    // face areas
    for f in &p.faces { let a = wovenfold::sheets::kerf::signed_area2(&f.polygon)/2.0; if a.abs() < 1.0 { println!("face {} area {a} n {}", f.face, f.polygon.len()); } }
    for t in &p.tabs { let a = wovenfold::sheets::kerf::signed_area2(&t.polygon)/2.0; if a.abs() < 1.0 { println!("tab {} area {a} {:?}", t.edge, t.polygon); } }
}
#[test]
fn dbg_tab() {
    let t = Tile::new(&TileParams::new(0.8, 0.5, Smoothing::new(Scheme::Limit, 3).unwrap(), 50.0).unwrap()).unwrap();
    let u = unfold(&t.scaled(), &UnfoldOptions::default()).unwrap();
    let p = &u.net.pieces[0];
    for tab in &p.tabs { if tab.polygon.iter().any(|q| (q.x - 128.4698).abs() < 1e-3) { println!("tab {:?}", tab);
        let f = p.faces.iter().find(|f| f.face == tab.face).unwrap(); println!("face {:?}", f);
        for c in u.net.cuts.iter().filter(|c| c.edge == tab.edge) { println!("cut {:?}", c); }
    } }
}
#[test]
fn dbg_pair() {
    use i_overlay::core::fill_rule::FillRule;
    use i_overlay::core::overlay_rule::OverlayRule;
    use i_overlay::float::overlay::FloatOverlay;
    let t = Tile::new(&TileParams::new(0.8, 0.5, Smoothing::new(Scheme::Limit, 3).unwrap(), 50.0).unwrap()).unwrap();
    let u = unfold(&t.scaled(), &UnfoldOptions::default()).unwrap();
    let p = &u.net.pieces[0];
    let tab = p.tabs.iter().find(|t| t.edge == 68).unwrap();
    let f = p.faces.iter().find(|f| f.face == 4).unwrap();
    let contours: Vec<Vec<[f64; 2]>> = [&f.polygon, &tab.polygon].iter().map(|r| r.iter().map(|q| [q.x, q.y]).collect()).collect();
    let shapes = FloatOverlay::<[f64; 2], i32>::from_subj(&contours).overlay(OverlayRule::Subject, FillRule::NonZero);
    println!("pair i32 shapes {}", shapes.len());
    let shapes = FloatOverlay::<[f64; 2], i64>::from_subj(&contours).overlay(OverlayRule::Subject, FillRule::NonZero);
    println!("pair i64 shapes {}", shapes.len());
    // all faces only
    let contours: Vec<Vec<[f64; 2]>> = p.faces.iter().map(|f| f.polygon.iter().map(|q| [q.x, q.y]).collect()).collect();
    let shapes = FloatOverlay::<[f64; 2], i32>::from_subj(&contours).overlay(OverlayRule::Subject, FillRule::NonZero);
    println!("faces only shapes {} rings {}", shapes.len(), shapes[0].len());
}
#[test]
fn dbg_near() {
    use i_overlay::core::fill_rule::FillRule;
    use i_overlay::core::overlay_rule::OverlayRule;
    use i_overlay::float::overlay::FloatOverlay;
    let t = Tile::new(&TileParams::new(0.8, 0.5, Smoothing::new(Scheme::Limit, 3).unwrap(), 50.0).unwrap()).unwrap();
    let u = unfold(&t.scaled(), &UnfoldOptions::default()).unwrap();
    let p = &u.net.pieces[0];
    let c = glam::DVec2::new(127.7, 80.6);
    for f in &p.faces { if f.polygon.iter().any(|q| q.distance(c) < 4.0) { println!("face {} {:?}", f.face, f.polygon.iter().filter(|q| q.distance(c) < 4.0).collect::<Vec<_>>()); } }
    for t in &p.tabs { if t.polygon.iter().any(|q| q.distance(c) < 4.0) { println!("tab e{} f{} {:?}", t.edge, t.face, t.polygon); } }
    let contours: Vec<Vec<[f64; 2]>> = p.faces.iter().map(|f| f.polygon.iter().map(|q| [q.x, q.y]).collect()).collect();
    let shapes = FloatOverlay::<[f64; 2], i32>::from_subj(&contours).overlay(OverlayRule::Subject, FillRule::NonZero);
    for q in &shapes[0][0] { let q = glam::DVec2::new(q[0], q[1]); if q.distance(c) < 4.0 { println!("outline {q}"); } }
}
#[test]
fn dbg_labels() {
    let t = Tile::new(&TileParams::default()).unwrap();
    let u = unfold(&t.scaled(), &UnfoldOptions::default()).unwrap();
    let l = wovenfold::sheets::compose::seam_labels(&u.net);
    let p = wovenfold::sheets::compose::place_labels(&u.net, l, 3.0);
    for q in &p { if q.label.text == "1" || q.label.text == "2" { println!("{:?}", q); let f = u.net.pieces[0].faces.iter().find(|f| f.face == q.label.face).unwrap(); println!("   face {:?}", f.polygon); } }
}
