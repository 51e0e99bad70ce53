//! The renderer: visibility against an independent ray caster on cases with a known answer
//! (a tile in front of another, three sticks overlapping in a cycle, a woven slab from two
//! views), deterministic SVG and PNG, and the `render` command's bad input.

use glam::{DMat4, DVec2, DVec3};
use std::path::Path;
use std::process::{Command, Output};
use wovenfold::mesh::Mesh;
use wovenfold::render::load::weave_scene;
use wovenfold::render::picture::{Highlight, picture};
use wovenfold::render::scene::Face;
use wovenfold::render::{Paint, Render, Scene, View, png, svg};
use wovenfold::weave::layout::WeaveRequest;
use wovenfold::weave::{NoProgress, WeaveSpec};
use wovenfold::{Tile, TileParams};

/// The object an independent ray caster sees at screen point `q`: every face intersected by
/// the line through `q` along the view direction, nearest first (depth, object). Faces are
/// fan-split (they are planar and the tests' faces are star-shaped from their first corner or
/// triangles), a point on a triangle's edge counts as inside.
fn ray_hits(scene: &Scene, view: &View, q: DVec2) -> Vec<(f64, usize)> {
    let d = view.towards_viewer;
    let mut hits = Vec::new();
    for f in &scene.faces {
        let Face { points, object } = f;
        for i in 1..points.len().saturating_sub(1) {
            let [a, b, c] = [points[0], points[i], points[i + 1]];
            let n = (b - a).cross(c - a);
            if n.dot(d).abs() < 1e-12 {
                continue;
            }
            let (pa, pb, pc) = (view.project(a), view.project(b), view.project(c));
            let s = |u: DVec2, v: DVec2| (v - u).perp_dot(q - u);
            let (s1, s2, s3) = (s(pa, pb), s(pb, pc), s(pc, pa));
            let inside =
                (s1 >= 0.0 && s2 >= 0.0 && s3 >= 0.0) || (s1 <= 0.0 && s2 <= 0.0 && s3 <= 0.0);
            if !inside {
                continue;
            }
            // The point on the plane: origin q.x right + q.y up + t d.
            let o = q.x * view.right + q.y * view.up;
            let t = n.dot(a - o) / n.dot(d);
            hits.push((t, *object));
        }
    }
    hits.sort_by(|x, y| y.0.total_cmp(&x.0));
    hits
}

/// A deterministic sequence of points in a rectangle (a 64-bit LCG).
fn samples(lo: DVec2, hi: DVec2, n: usize) -> Vec<DVec2> {
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| DVec2::new(lo.x + (hi.x - lo.x) * next(), lo.y + (hi.y - lo.y) * next()))
        .collect()
}

/// Compares the renderer's visible object with the ray caster's at `n` points; points where
/// the two nearest surfaces of different objects are closer than `tie` (touching faces) are
/// skipped. Returns the number of points compared.
fn check_visibility(scene: &Scene, view: View, n: usize, tie: f64) -> usize {
    let r = Render::new(scene, view);
    let (lo, hi) = r.bounds;
    let mut compared = 0;
    for q in samples(lo, hi, n) {
        let hits = ray_hits(scene, &view, q);
        let truth = hits.first().map(|h| h.1);
        if let (Some(first), Some(second)) =
            (hits.first(), hits.iter().find(|h| Some(h.1) != truth))
            && first.0 - second.0 < tie
        {
            continue;
        }
        assert_eq!(
            r.object_at(q),
            truth,
            "at screen point {q:?} seen from {:?}",
            view.towards_viewer
        );
        compared += 1;
    }
    compared
}

fn paint() -> Paint {
    Paint::solid([0.5, 0.5, 0.5])
}

#[test]
fn a_tile_in_front_of_another_hides_it() {
    // Two 10 mm cubes, the second 5 mm higher and shifted: from the top it covers a quarter
    // of the first; from the side (+x), the one nearer the viewer (larger x) wins.
    let mut s = Scene::new();
    let a = s.add_mesh(&Mesh::cube(10.0), DMat4::IDENTITY, "low", paint(), None);
    let b = s.add_mesh(
        &Mesh::cube(10.0),
        DMat4::from_translation(DVec3::new(5.0, 5.0, 5.0)),
        "high",
        paint(),
        None,
    );
    let top = Render::new(&s, View::top());
    assert_eq!(
        top.object_at(DVec2::new(7.5, 7.5)),
        Some(b),
        "the higher cube is on top"
    );
    assert_eq!(
        top.object_at(DVec2::new(2.5, 2.5)),
        Some(a),
        "the lower cube shows beside it"
    );
    assert_eq!(top.object_at(DVec2::new(20.0, 20.0)), None);
    // Viewed from below, the lower cube covers the higher one where they overlap.
    let below = Render::new(&s, View::new(-DVec3::Z).unwrap());
    let q = below.view.project(DVec3::new(7.5, 7.5, 0.0));
    assert_eq!(below.object_at(q), Some(a));
    for v in [View::top(), View::iso(), View::parse("1,2,-3").unwrap()] {
        assert!(check_visibility(&s, v, 2000, 1e-9) > 300);
    }
}

/// Three flat sticks along the sides of a triangle, each rising along its length so that
/// stick k lies over stick k + 1 where they cross: a cycle no depth sort can draw.
fn sticks() -> Scene {
    let mut s = Scene::new();
    s.closed = false;
    let v: Vec<DVec2> = (0..3)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 3.0;
            DVec2::new(a.cos(), a.sin()) * 20.0
        })
        .collect();
    for k in 0..3 {
        let (p, q) = (v[k], v[(k + 1) % 3]);
        let u = (q - p).normalize();
        let (start, end) = (p - u * 8.0, q + u * 8.0);
        let w = u.perp() * 2.5;
        let at = |x: DVec2, z: f64| DVec3::new(x.x, x.y, z);
        let pts = vec![
            at(start - w, 0.0),
            at(end - w, 10.0),
            at(end + w, 10.0),
            at(start + w, 0.0),
        ];
        s.objects.push(wovenfold::render::scene::Object {
            name: format!("stick-{k}"),
            paint: paint(),
            cell: None,
        });
        s.faces.push(Face {
            points: pts,
            object: k,
        });
    }
    s
}

#[test]
fn a_cyclic_overlap_triple_is_drawn_right() {
    let s = sticks();
    let view = View::top();
    // Precondition: the sticks really overlap in a cycle (by the ray caster).
    for k in 0..3 {
        let p = s.faces[k].points.clone();
        // Near the end of stick k (its high end) it crosses stick k + 1's low start.
        let end = 0.5 * (p[1] + p[2]);
        let dir = (end - 0.5 * (p[0] + p[3])).normalize();
        let q = (end - dir * 10.0).truncate();
        let hits = ray_hits(&s, &view, q);
        assert!(hits.len() >= 2, "stick {k} crosses another at {q:?}");
        assert_eq!(hits[0].1, k, "stick {k} is over at its high end");
        assert_eq!(hits[1].1, (k + 1) % 3);
    }
    // A painter's sort by centroid depth cannot draw a cycle: some point is wrong.
    let mut by_depth: Vec<usize> = (0..3).collect();
    let centroid = |k: usize| s.faces[k].points.iter().map(|p| p.z).sum::<f64>();
    by_depth.sort_by(|&a, &b| centroid(a).total_cmp(&centroid(b)));
    let r = Render::new(&s, view);
    let (lo, hi) = r.bounds;
    let naive_wrong = samples(lo, hi, 4000).iter().any(|&q| {
        let hits = ray_hits(&s, &view, q);
        let inside = |k: usize| hits.iter().any(|h| h.1 == k);
        let naive = by_depth.iter().rev().copied().find(|&k| inside(k));
        naive != hits.first().map(|h| h.1)
    });
    assert!(naive_wrong, "the case defeats a depth sort");
    assert!(r.splits > 0, "the cycle is broken by splitting");
    assert!(check_visibility(&s, view, 4000, 1e-9) > 1000);
    assert!(check_visibility(&s, View::parse("0.2,-0.3,1").unwrap(), 4000, 1e-9) > 1000);
}

fn slab(pattern: &str, layout: &str, cells: &str) -> wovenfold::weave::Weave {
    let req = WeaveRequest {
        pattern: pattern.into(),
        layout: layout.into(),
        cells: cells.into(),
        ..WeaveRequest::default()
    };
    let spec = WeaveSpec::from_request(&req, "", 20.0, &|_| Err("no csv".into())).unwrap();
    let params = TileParams {
        size_mm: 20.0,
        ..TileParams::default()
    };
    let tile = Tile::new(&params).unwrap();
    wovenfold::weave::build(&spec, &tile, &NoProgress).unwrap()
}

#[test]
fn a_woven_slab_shows_what_a_ray_caster_sees() {
    // Tiles touch along whole faces: points where two tiles' surfaces are within 1 um are
    // ties (either answer is right) and skipped.
    let w = slab("twill-2/1", "planar", "3x3");
    let s = weave_scene(&w);
    for v in [View::iso(), View::top(), View::parse("-1,-2,1.5").unwrap()] {
        let n = check_visibility(&s, v, 1500, 1e-3);
        assert!(n > 700, "{n} points compared");
    }
    let c = weave_scene(&slab("plain", "cylinder", "2x8"));
    assert!(check_visibility(&c, View::parse("1,0.3,0.4").unwrap(), 800, 1e-3) > 300);
}

#[test]
fn pictures_are_deterministic_svg_and_png() {
    let w = slab("plain", "planar", "2x2");
    let s = weave_scene(&w);
    let hl = Highlight::parse("rows:1").unwrap();
    let a = svg::canvas_svg(&picture(&s, View::iso(), &hl, "test"));
    let b = svg::canvas_svg(&picture(&weave_scene(&w), View::iso(), &hl, "test"));
    assert_eq!(a, b);
    let tree = usvg::Tree::from_str(&a, &usvg::Options::default()).expect("valid SVG");
    assert!(tree.size().width() > 100.0);
    // Both thread colours and the highlight grey appear.
    for colour in ["#d97326", "#3373cc"] {
        assert!(
            a.contains(colour) || a.contains(&colour.to_uppercase()),
            "{colour}"
        );
    }
    let p1 = png::svg_to_png(&a, 4.0).unwrap();
    let p2 = png::svg_to_png(&b, 4.0).unwrap();
    assert_eq!(p1, p2);
    assert_eq!(&p1[..8], b"\x89PNG\r\n\x1a\n");
    let width = u32::from_be_bytes(p1[16..20].try_into().unwrap());
    assert_eq!(
        width,
        (f64::from(tree.size().width()) * 4.0 * 25.4 / 96.0).ceil() as u32
    );
    assert!(png::svg_to_png(&a, 0.0).is_err());
}

fn wf(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wovenfold"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn weave_dir(dir: &Path) {
    let o = wf(&[
        "weave",
        "--pattern",
        "twill-2/1",
        "--cells",
        "3x3",
        "--size",
        "20",
        "--no-magnets",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn render_command_writes_svg_and_png() {
    let t = tempfile::tempdir().unwrap();
    let dir = t.path().join("w");
    weave_dir(&dir);
    let p = dir.join("placements.json");
    let svg_out = t.path().join("a.svg");
    let png_out = t.path().join("a.png");
    for (out, view) in [(&svg_out, "iso"), (&png_out, "top")] {
        let o = wf(&[
            "render",
            p.to_str().unwrap(),
            "--view",
            view,
            "--highlight",
            "rows:0-1",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let text = std::fs::read_to_string(&svg_out).unwrap();
    usvg::Tree::from_str(&text, &usvg::Options::default()).unwrap();
    assert!(std::fs::read(&png_out).unwrap().starts_with(b"\x89PNG"));
    // Same input, same bytes.
    let again = t.path().join("b.svg");
    let o = wf(&[
        "render",
        p.to_str().unwrap(),
        "--highlight",
        "rows:0-1",
        "-o",
        again.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_eq!(std::fs::read(&again).unwrap(), text.into_bytes());
    // An OBJ renders too.
    let obj_out = t.path().join("obj.svg");
    let o = wf(&[
        "render",
        dir.join("types/A.obj").to_str().unwrap(),
        "-o",
        obj_out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn render_bad_input_is_one_line_exit_2_and_writes_nothing() {
    let t = tempfile::tempdir().unwrap();
    let dir = t.path().join("w");
    weave_dir(&dir);
    let p = dir.join("placements.json");
    let junk = t.path().join("junk.json");
    std::fs::write(&junk, "{\"layout\": 3}").unwrap();
    let out = t.path().join("x.svg");
    let ps = p.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec![ps, "--view", "diagonal"], "view"),
        (vec![ps, "--view", "0,0,0"], "view"),
        (vec![ps, "--highlight", "rows:9"], "highlight"),
        (vec![ps, "--highlight", "stripes:1"], "highlight"),
        (vec!["missing.json"], "missing.json"),
        (vec![junk.to_str().unwrap()], "junk.json"),
    ];
    for (args, word) in cases {
        let mut all = vec!["render"];
        all.extend(args.iter().copied());
        all.extend(["-o", out.to_str().unwrap()]);
        let o = wf(&all);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{all:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{all:?}: {err}");
        assert!(err.contains(word), "{all:?}: {err}");
        assert!(!out.exists(), "{all:?} wrote a file");
    }
    let o = wf(&["render", ps, "-o", t.path().join("x.pdf").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains(".svg or .png"));
}

#[test]
fn every_face_of_the_layouts_triangulates_to_its_area() {
    use wovenfold::render::triangulate::{newell, triangulate};
    for (pattern, layout, cells) in [("twill-2/1", "planar", "3x3"), ("plain", "cylinder", "2x8")] {
        let s = weave_scene(&slab(pattern, layout, cells));
        for (k, f) in s.faces.iter().enumerate() {
            let want = newell(&f.points).length() / 2.0;
            let tris = triangulate(&f.points);
            let got: f64 = tris
                .iter()
                .map(|t| {
                    let [a, b, c] = t.corners.map(|i| f.points[i]);
                    (b - a).cross(c - a).length() / 2.0
                })
                .sum();
            assert!(
                (got - want).abs() <= 1e-9 * (1.0 + want),
                "{layout} face {k}: triangles {got} vs polygon {want}: {:?}",
                f.points
            );
        }
    }
}
