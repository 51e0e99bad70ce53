//! Weave layouts checked by routines independent of their construction: volumes against closed
//! forms, point membership by winding numbers, face contact by polygon clipping, over/under by
//! probing above and below each cell centre, transforms against tiles built from tile.md's
//! rule (mirror in z, M) and against the written files.

mod common;

use common::winding_number;
use glam::{DMat3, DVec2, DVec3};
use std::collections::HashMap;
use wovenfold::mesh::Mesh;
use wovenfold::tile::M;
use wovenfold::weave::layout::{WeaveRequest, WeaveSpec};
use wovenfold::weave::{NoProgress, Thread, Weave, build, placements};
use wovenfold::{Tile, TileParams};

const A: f64 = 0.8;
const B: f64 = 0.5;
const CELL: f64 = 50.0;

fn tile() -> Tile {
    Tile::new(&TileParams::unit(A, B).unwrap()).unwrap()
}

fn weave(req: WeaveRequest) -> Weave {
    let spec = WeaveSpec::from_request(&req, "", CELL, &|p| {
        std::fs::read_to_string(p).map_err(|e| e.to_string())
    })
    .unwrap();
    build(&spec, &tile(), &NoProgress).unwrap()
}

fn req(pattern: &str, layout: &str, cells: &str) -> WeaveRequest {
    WeaveRequest {
        pattern: pattern.into(),
        layout: layout.into(),
        cells: cells.into(),
        ..WeaveRequest::default()
    }
}

/// Deterministic pseudo-random numbers in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn bounds(m: &Mesh) -> (DVec3, DVec3) {
    m.bounds().unwrap()
}

/// Indices of the tiles containing `p` (winding number near 1); panics on a winding number
/// that is neither near 0 nor near 1.
fn containing(w: &Weave, p: DVec3) -> Vec<usize> {
    let mut out = Vec::new();
    for (i, t) in w.tiles.iter().enumerate() {
        let (lo, hi) = bounds(&t.mesh);
        if p.cmplt(lo - DVec3::splat(1e-9)).any() || p.cmpgt(hi + DVec3::splat(1e-9)).any() {
            continue;
        }
        let wn = winding_number(&t.mesh, p);
        assert!(
            wn.abs() < 1e-6 || (wn - 1.0).abs() < 1e-6,
            "winding {wn} of {} at {p:?}",
            t.object()
        );
        if wn > 0.5 {
            out.push(i);
        }
    }
    out
}

/// The unit tile of tile.md's rule for a thread in a cell (improper maps, as written there).
fn rule_tile(t: &Tile, warp_over: bool, thread: Thread) -> Mesh {
    let mz = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
    let base = match thread {
        Thread::Warp => t.warp.clone(),
        Thread::Weft => t.weft(),
    };
    let m = if warp_over {
        base.transformed(mz)
    } else {
        base
    };
    m.scaled(CELL / 2.0)
}

/// Every point of `a` is within `tol` of a point of `b` and vice versa (same counts).
fn same_vertex_set(a: &[DVec3], b: &[DVec3], tol: f64) -> bool {
    a.len() == b.len()
        && a.iter().all(|p| b.iter().any(|q| p.distance(*q) <= tol))
        && b.iter().all(|p| a.iter().any(|q| p.distance(*q) <= tol))
}

#[test]
fn planar_slab_fills_its_volume_and_each_point_is_in_one_tile() {
    let w = weave(req("twill-2/1", "planar", "4x3"));
    assert_eq!(w.tiles.len(), 24);
    assert_eq!(w.types.len(), 1);
    assert_eq!(w.types[0].count, 24);
    let total: f64 = w.tiles.iter().map(|t| t.mesh.volume()).sum();
    common::assert_close(total, 12.0 * CELL.powi(3), 1e-6, "slab volume");
    // Random points strictly inside the slab's box land in exactly one tile.
    let mut rng = Lcg(7);
    for _ in 0..400 {
        let p = DVec3::new(
            (rng.next() * 4.0 - 0.5) * CELL,
            (rng.next() * 3.0 - 0.5) * CELL,
            (rng.next() - 0.5) * CELL,
        );
        assert_eq!(containing(&w, p).len(), 1, "{p:?}");
    }
}

#[test]
fn planar_transforms_are_proper_and_match_the_rule_of_tile_md() {
    let t = tile();
    let w = weave(req("satin-5", "planar", "5x5"));
    let ty = &w.types[0].mesh;
    for p in &w.tiles {
        let r = DMat3::from_mat4(p.transform);
        assert!((r.determinant() - 1.0).abs() < 1e-12, "{}", p.object());
        assert!(
            (r.transpose() * r).abs_diff_eq(DMat3::IDENTITY, 1e-12),
            "{}",
            p.object()
        );
        // Vertex k of the placed tile is the transform of vertex k of the type.
        for (k, v) in ty.positions.iter().enumerate() {
            assert!(
                p.transform
                    .transform_point3(*v)
                    .distance(p.mesh.positions[k])
                    < 1e-9
            );
        }
        let over = w.spec.pattern.warp_over(p.row, p.col);
        let centre = DVec3::new(p.col as f64 * CELL, p.row as f64 * CELL, 0.0);
        let expect = rule_tile(&t, over, p.thread).translated(centre);
        assert!(
            same_vertex_set(&p.mesh.positions, &expect.positions, 1e-6),
            "{} differs from tile.md's construction",
            p.object()
        );
        common::assert_close(p.mesh.volume(), expect.volume(), 1e-6, "volume");
    }
}

#[test]
fn over_thread_lies_on_the_upper_side() {
    let w = weave(req("twill-2/2", "planar", "4x4"));
    let index: HashMap<String, usize> = w
        .tiles
        .iter()
        .enumerate()
        .map(|(i, t)| (t.object(), i))
        .collect();
    for r in 0..4 {
        for c in 0..4 {
            let warp_over = w.spec.pattern.warp_over(r, c);
            let centre = DVec3::new(c as f64 * CELL, r as f64 * CELL, 0.0);
            let top = containing(&w, centre + DVec3::Z * 0.45 * CELL);
            let bottom = containing(&w, centre - DVec3::Z * 0.45 * CELL);
            let (over, under) = if warp_over {
                ("warp", "weft")
            } else {
                ("weft", "warp")
            };
            assert_eq!(top, vec![index[&format!("tile-{r}-{c}-{over}")]]);
            assert_eq!(bottom, vec![index[&format!("tile-{r}-{c}-{under}")]]);
            for t in &w.tiles {
                if t.row == r && t.col == c {
                    assert_eq!(t.over, t.thread.name() == over);
                }
            }
        }
    }
}

/// Area of the intersection of two convex polygons (Sutherland-Hodgman clipping).
fn convex_intersection_area(a: &[DVec2], b: &[DVec2]) -> f64 {
    let signed = |p: &[DVec2]| -> f64 {
        (0..p.len())
            .map(|i| p[i].perp_dot(p[(i + 1) % p.len()]))
            .sum::<f64>()
            / 2.0
    };
    let ccw = |p: &[DVec2]| -> Vec<DVec2> {
        let mut v = p.to_vec();
        if signed(&v) < 0.0 {
            v.reverse();
        }
        v
    };
    let (mut out, clip) = (ccw(a), ccw(b));
    for i in 0..clip.len() {
        let (p, q) = (clip[i], clip[(i + 1) % clip.len()]);
        let inside = |x: DVec2| (q - p).perp_dot(x - p) >= 0.0;
        let input = std::mem::take(&mut out);
        for k in 0..input.len() {
            let (s, e) = (input[k], input[(k + 1) % input.len()]);
            let cross = |s: DVec2, e: DVec2| {
                let d = e - s;
                let t = (q - p).perp_dot(p - s) / (q - p).perp_dot(d);
                s + d * t
            };
            match (inside(s), inside(e)) {
                (true, true) => out.push(e),
                (true, false) => out.push(cross(s, e)),
                (false, true) => {
                    out.push(cross(s, e));
                    out.push(e)
                }
                _ => {}
            }
        }
        if out.is_empty() {
            return 0.0;
        }
    }
    signed(&out).abs()
}

/// Contact area of two tiles across a plane through the origin's line: faces of `a` with
/// outward normal `n` and faces of `b` with normal `-n` lying in one plane, projected on the
/// in-plane axes `e1`, `e2` and intersected pairwise (the unsmoothed tile's side regions are
/// convex).
fn contact_area_plane(a: &Mesh, b: &Mesh, n: DVec3, e1: DVec3, e2: DVec3) -> f64 {
    let faces = |m: &Mesh, sign: f64| -> Vec<(f64, Vec<DVec2>)> {
        (0..m.faces.len())
            .filter(|&f| m.face_normal(f).unwrap().dot(n) * sign > 1.0 - 1e-9)
            .map(|f| {
                let pts = m.face_points(f);
                let off = pts[0].dot(n);
                (
                    off,
                    pts.iter()
                        .map(|p| DVec2::new(p.dot(e1), p.dot(e2)))
                        .collect(),
                )
            })
            .collect()
    };
    let (fa, fb) = (faces(a, 1.0), faces(b, -1.0));
    fa.iter()
        .flat_map(|(oa, p)| {
            fb.iter()
                .filter(move |(ob, _)| (oa - ob).abs() < 1e-9)
                .map(move |(_, q)| convex_intersection_area(p, q))
        })
        .sum()
}

/// Contact area across the plane `axis = at` (see [`contact_area_plane`]).
fn contact_area(a: &Mesh, b: &Mesh, axis: usize, at: f64) -> f64 {
    let e = [DVec3::X, DVec3::Y, DVec3::Z];
    let (e1, e2) = (e[(axis + 1) % 3], e[(axis + 2) % 3]);
    let _ = at;
    contact_area_plane(a, b, e[axis], e1, e2)
}

#[test]
fn tiles_of_one_thread_touch_over_the_closed_form_areas() {
    let w = weave(req("twill-2/1", "planar", "6x6"));
    let unit = (CELL / 2.0).powi(2);
    let same = (2.0 + A * (1.0 + B)) * unit;
    let change = 2.0 * A * (1.0 + B) * unit;
    let at = |r: usize, c: usize, t: &str| {
        w.tiles
            .iter()
            .find(|p| p.row == r && p.col == c && p.thread.name() == t)
            .unwrap()
    };
    let (mut n_same, mut n_change) = (0, 0);
    for r in 0..6 {
        for c in 0..6 {
            let s = w.spec.pattern.warp_over(r, c);
            if r + 1 < 6 {
                // Warps run along y.
                let s2 = w.spec.pattern.warp_over(r + 1, c);
                let area = contact_area(
                    &at(r, c, "warp").mesh,
                    &at(r + 1, c, "warp").mesh,
                    1,
                    (r as f64 + 0.5) * CELL,
                );
                let expect = if s == s2 { same } else { change };
                common::assert_close(
                    area,
                    expect,
                    1e-6,
                    &format!("warp ({r},{c})-({},{c})", r + 1),
                );
                if s == s2 { n_same += 1 } else { n_change += 1 }
            }
            if c + 1 < 6 {
                let s2 = w.spec.pattern.warp_over(r, c + 1);
                let area = contact_area(
                    &at(r, c, "weft").mesh,
                    &at(r, c + 1, "weft").mesh,
                    0,
                    (c as f64 + 0.5) * CELL,
                );
                let expect = if s == s2 { same } else { change };
                common::assert_close(
                    area,
                    expect,
                    1e-6,
                    &format!("weft ({r},{c})-({r},{})", c + 1),
                );
            }
        }
    }
    assert!(n_same > 0 && n_change > 0);
}

#[test]
fn written_files_round_trip_the_transforms() {
    let w = weave(req("plain", "cylinder", "2x6"));
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in placements::files(&w) {
        let p = dir.path().join(name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, bytes).unwrap();
    }
    let objects = read_objects(&std::fs::read_to_string(dir.path().join("assembly.obj")).unwrap());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("placements.json")).unwrap())
            .unwrap();
    assert_eq!(v["layout"], "cylinder");
    assert_eq!(v["cells"], serde_json::json!([2, 6]));
    let tiles = v["tiles"].as_array().unwrap();
    assert_eq!(tiles.len(), 24);
    let mut types = HashMap::new();
    for t in v["types"].as_array().unwrap() {
        let text = std::fs::read_to_string(dir.path().join(t["mesh"].as_str().unwrap())).unwrap();
        types.insert(
            t["label"].as_str().unwrap().to_string(),
            read_objects(&text).remove(0).1,
        );
    }
    for t in tiles {
        let name = t["object"].as_str().unwrap();
        let placed = &objects.iter().find(|(n, _)| n == name).unwrap().1;
        let m: Vec<Vec<f64>> = t["transform"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                r.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            })
            .collect();
        assert_eq!(m[3], vec![0.0, 0.0, 0.0, 1.0]);
        let r = DMat3::from_cols_array_2d(&[
            [m[0][0], m[1][0], m[2][0]],
            [m[0][1], m[1][1], m[2][1]],
            [m[0][2], m[1][2], m[2][2]],
        ]);
        assert!((r.determinant() - 1.0).abs() < 1e-9, "{name}");
        let ty = &types[t["type"].as_str().unwrap()];
        assert_eq!(ty.len(), placed.len());
        for (k, p) in ty.iter().enumerate() {
            let q = r * *p + DVec3::new(m[0][3], m[1][3], m[2][3]);
            assert!(
                q.distance(placed[k]) <= 1e-6,
                "{name} vertex {k}: {q:?} vs {:?}",
                placed[k]
            );
        }
    }
}

/// A minimal OBJ reader: (object name, its vertices in order).
fn read_objects(text: &str) -> Vec<(String, Vec<DVec3>)> {
    let mut out: Vec<(String, Vec<DVec3>)> = Vec::new();
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("o") => out.push((it.next().unwrap().to_string(), Vec::new())),
            Some("v") => {
                let c: Vec<f64> = it.map(|x| x.parse().unwrap()).collect();
                out.last_mut().unwrap().1.push(DVec3::new(c[0], c[1], c[2]));
            }
            _ => {}
        }
    }
    out
}

#[test]
fn cylinder_closes_has_four_types_and_fills_the_ring() {
    let (cols, around) = (3usize, 8usize);
    let w = weave(req("plain", "cylinder", &format!("{cols}x{around}")));
    assert_eq!(w.types.len(), 4);
    assert!(w.types.iter().all(|t| t.count == cols * around / 2));
    let radius = w.radius_mm.unwrap();
    let half = std::f64::consts::PI / around as f64;
    common::assert_close(radius, CELL / (2.0 * half.tan()), 1e-9, "default radius");
    let t = w.thickness_mm;
    let ring = cols as f64 * CELL * around as f64 * 2.0 * radius * t * half.tan();
    let total: f64 = w.tiles.iter().map(|p| p.mesh.volume()).sum();
    common::assert_close(total, ring, 1e-6 * ring, "ring volume");
    // The seam between the last row and row 0 is the plane through the axis at the angle
    // -half (from +z towards +y). Corners on it are bit for bit shared, and consecutive warp
    // tiles touch across it over the closed-form areas, stretched radially by 1 / cos(half)
    // (the side faces are cell x thickness / cos(half) rectangles: affine images of squares).
    let n = DVec3::new(0.0, half.cos(), half.sin());
    let e2 = DVec3::new(0.0, -half.sin(), half.cos());
    let on_seam = |p: &DVec3| p.dot(n).abs() < 1e-9 * radius;
    let corners = |row: usize| -> Vec<[u64; 3]> {
        w.tiles
            .iter()
            .filter(|p| p.row == row)
            .flat_map(|p| p.mesh.positions.iter().filter(|q| on_seam(q)))
            .filter(|q| {
                let r = q.dot(e2);
                let inner = (radius - t / 2.0) / half.cos();
                let outer = (radius + t / 2.0) / half.cos();
                (r - inner).abs() < 1e-9 || (r - outer).abs() < 1e-9
            })
            .map(|q| q.to_array().map(f64::to_bits))
            .collect()
    };
    let (last, first) = (corners(around - 1), corners(0));
    assert!(!last.is_empty());
    assert!(last.iter().all(|q| first.contains(q)));
    let unit = (CELL / 2.0) * (t / 2.0) / half.cos();
    for c in 0..cols {
        let find = |r: usize| {
            w.tiles
                .iter()
                .find(|p| p.row == r && p.col == c && p.thread == Thread::Warp)
                .unwrap()
        };
        let (a, b) = (find(around - 1), find(0));
        let area = contact_area_plane(&b.mesh, &a.mesh, -n, DVec3::X, e2);
        let same = w.spec.pattern.warp_over(around - 1, c) == w.spec.pattern.warp_over(0, c);
        let expect = if same {
            2.0 + A * (1.0 + B)
        } else {
            2.0 * A * (1.0 + B)
        } * unit;
        common::assert_close(area, expect, 1e-6, &format!("seam contact, column {c}"));
    }
    // Over is outside: probe radially outward and inward from each cell centre.
    for p in w.tiles.iter().filter(|p| p.over) {
        let a = 2.0 * std::f64::consts::PI * p.row as f64 / around as f64;
        let dir = DVec3::new(0.0, a.sin(), a.cos());
        let centre = DVec3::new(p.col as f64 * CELL, 0.0, 0.0) + dir * radius;
        let i = containing(&w, centre + dir * 0.45 * t);
        assert_eq!(i.len(), 1);
        assert_eq!(w.tiles[i[0]].object(), p.object());
    }
}

#[test]
fn twill_cylinder_has_four_types_and_period_must_divide() {
    let w = weave(req("twill-2/1", "cylinder", "3x9"));
    assert_eq!(w.types.len(), 4);
    assert_eq!(w.types.iter().map(|t| t.count).sum::<usize>(), 54);
    let spec = WeaveSpec::from_request(&req("twill-2/1", "cylinder", "3x8"), "", CELL, &|_| {
        Err(String::new())
    })
    .unwrap();
    let e = build(&spec, &tile(), &NoProgress).unwrap_err().to_string();
    assert!(e.contains("row period 3"), "{e}");
}

fn height_field(surface: &str, amplitude: f64, cells: &str) -> Weave {
    weave(WeaveRequest {
        surface: Some(surface.into()),
        amplitude_mm: Some(amplitude),
        thickness_mm: Some(40.0),
        ..req("plain", "height-field", cells)
    })
}

#[test]
fn height_field_cells_are_filled_and_faces_planar() {
    let w = height_field("dome", 40.0, "4x4");
    let t = w.thickness_mm / 2.0;
    for r in 0..4 {
        for c in 0..4 {
            let pair: Vec<_> = w
                .tiles
                .iter()
                .filter(|p| p.row == r && p.col == c)
                .collect();
            assert_eq!(pair.len(), 2);
            // Top and bottom are split along the same diagonal: the cell's volume is 2T cell^2.
            let v = pair[0].mesh.volume() + pair[1].mesh.volume();
            common::assert_close(v, 2.0 * t * CELL * CELL, 1e-6, &format!("cell ({r},{c})"));
        }
    }
    for p in &w.tiles {
        for f in 0..p.mesh.faces.len() {
            let pts = p.mesh.face_points(f);
            let dev = wovenfold::mesh::metrics::planarity_deviation(&pts);
            assert!(dev < 1e-9 * CELL, "{} face {f}: {dev}", p.object());
        }
        let report = p.mesh.check(&wovenfold::mesh::CheckOptions::default());
        assert!(report.is_clean(), "{}: {}", p.object(), report.summary());
    }
    // Points near the middle surface of each cell are in exactly one of its two tiles.
    let mut rng = Lcg(3);
    for p in w.tiles.iter().filter(|p| p.thread == Thread::Warp) {
        let (lo, hi) = bounds(&p.mesh);
        let _ = (lo, hi);
        let centre = p.transform.transform_point3(DVec3::ZERO);
        for _ in 0..10 {
            let d = DVec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * 0.4;
            let q = centre + DVec3::new(d.x * CELL, d.y * CELL, d.z * t);
            let inside = containing(&w, q);
            assert_eq!(inside.len(), 1, "{q:?}");
            let hit = &w.tiles[inside[0]];
            assert_eq!((hit.row, hit.col), (p.row, p.col));
        }
    }
}

/// Sorted pairwise vertex distances: equal for congruent meshes (mirror images included).
fn distance_signature(m: &Mesh) -> Vec<f64> {
    let p = &m.positions;
    let mut d: Vec<f64> = (0..p.len())
        .flat_map(|i| (i + 1..p.len()).map(move |j| p[i].distance(p[j])))
        .collect();
    d.sort_by(f64::total_cmp);
    d
}

fn same_signature(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
}

#[test]
fn identical_height_field_tiles_are_counted_once() {
    // A flat field is a planar slab: one type.
    let flat = height_field("dome", 0.0, "4x3");
    assert_eq!(flat.types.len(), 1);
    assert_eq!(flat.types[0].count, 24);
    // A dome is symmetric under a half-turn about its centre, which maps each tile of cell
    // (r, c) onto the same thread's tile of cell (3 - r, 3 - c) (same state for plain).
    let w = height_field("dome", 40.0, "4x4");
    let ty = |r: usize, c: usize, t: Thread| {
        w.tiles
            .iter()
            .find(|p| p.row == r && p.col == c && p.thread == t)
            .unwrap()
            .type_index
    };
    for r in 0..4 {
        for c in 0..4 {
            for t in [Thread::Warp, Thread::Weft] {
                assert_eq!(ty(r, c, t), ty(3 - r, 3 - c, t), "({r},{c}) {t:?}");
            }
        }
    }
    assert!(w.types.len() < w.tiles.len());
    // Independent count: classes under all isometries (by distance signatures) are the types
    // with mirror images merged.
    let mut classes: Vec<Vec<f64>> = Vec::new();
    for t in &w.types {
        let s = distance_signature(&t.mesh);
        if !classes.iter().any(|c| same_signature(c, &s)) {
            classes.push(s);
        }
    }
    let mirrors = w.types.iter().filter(|t| t.mirror_of.is_some()).count();
    assert_eq!(classes.len(), w.types.len() - mirrors);
    // Distinct types really differ, and counts add up.
    assert_eq!(w.types.iter().map(|t| t.count).sum::<usize>(), 32);
    for p in &w.tiles {
        let s = distance_signature(&p.mesh);
        assert!(same_signature(
            &s,
            &distance_signature(&w.types[p.type_index].mesh)
        ));
    }
    let _ = M;
}

#[test]
fn steep_or_wrong_input_is_refused() {
    let spec = |r: WeaveRequest| WeaveSpec::from_request(&r, "", CELL, &|_| Err("no file".into()));
    // A saddle twisted more than the slab is thick folds its cells over themselves.
    let s = spec(WeaveRequest {
        surface: Some("saddle".into()),
        amplitude_mm: Some(2000.0),
        thickness_mm: Some(10.0),
        ..req("plain", "height-field", "4x4")
    })
    .unwrap();
    let e = build(&s, &tile(), &NoProgress).unwrap_err().to_string();
    assert!(e.contains("folds over itself"), "{e}");
    // A radius inside the thickness.
    let s = spec(WeaveRequest {
        radius_mm: Some(10.0),
        thickness_mm: Some(40.0),
        ..req("plain", "cylinder", "2x8")
    })
    .unwrap();
    let e = build(&s, &tile(), &NoProgress).unwrap_err().to_string();
    assert!(e.contains("radius = 10") && e.contains("allowed"), "{e}");
    // Falling apart is refused unless allowed.
    let s = spec(req("(2,0)", "planar", "2x2")).unwrap();
    let e = build(&s, &tile(), &NoProgress).unwrap_err().to_string();
    assert!(e.contains("falls apart"), "{e}");
    let s = spec(WeaveRequest {
        allow_falling_apart: true,
        ..req("(2,0)", "planar", "2x2")
    })
    .unwrap();
    assert_eq!(build(&s, &tile(), &NoProgress).unwrap().tiles.len(), 8);
    for bad in ["0x4", "4x0", "2000x2", "200x200", "4", "axb", "-1x3"] {
        let e = spec(req("plain", "planar", bad)).unwrap_err().to_string();
        assert!(e.contains("cells") && e.contains("allowed"), "{bad}: {e}");
    }
}
