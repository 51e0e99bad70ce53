//! Geometry of the congruent woven tile (tile.md): the facts that must hold, on a grid of
//! parameters, for the reference rows of the spec, and as property tests.
//!
//! Grid: a in {0.05, 0.25, 0.5, 0.8, 1}, b in {0, 0.25, 0.5, 0.75, 1}, every scheme and
//! n = 0..=4 (375 tiles, the extremes (1, 0) and (1, 1) included).

mod common;

use common::{
    assert_close, assert_close_vec, fan_triangles, open_cube_samples, tile, winding_number_tris,
};
use glam::DVec3;
use proptest::prelude::*;
use std::f64::consts::TAU;
use wovenfold::mesh::metrics::{loop_diameter, planarity_deviation};
use wovenfold::mesh::{CellFace, FaceKind, Mesh, Topology};
use wovenfold::tolerance::PLANARITY_REL;
use wovenfold::{BoundaryCurve, Part, Scheme, Tile};

const A_GRID: [f64; 5] = [0.05, 0.25, 0.5, 0.8, 1.0];
const B_GRID: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];
const MAX_ROUNDS_GRID: u32 = 4;
const SIZE_MM: f64 = 50.0;

/// One grid case: the tile and a name for messages.
struct Case {
    name: String,
    a: f64,
    b: f64,
    rounds: u32,
    tile: Tile,
}

fn grid() -> Vec<Case> {
    let mut out = Vec::new();
    for a in A_GRID {
        for b in B_GRID {
            for scheme in Scheme::ALL {
                for rounds in 0..=MAX_ROUNDS_GRID {
                    out.push(Case {
                        name: format!("a={a} b={b} {scheme} x{rounds}"),
                        a,
                        b,
                        rounds,
                        tile: tile(a, b, scheme, rounds),
                    });
                }
            }
        }
    }
    assert_eq!(out.len(), 375);
    out
}

/// M(x, y, z) = (-y, x, -z), written out independently of the crate's matrix.
fn m(p: DVec3) -> DVec3 {
    DVec3::new(-p.y, p.x, -p.z)
}

// ---------------------------------------------------------------------------------------------
// Invariant checks, shared by the grid tests and the property tests.

fn check_volume(t: &Tile, what: &str) {
    assert_close(t.warp.volume(), 4.0, 1e-12, &format!("{what}: warp volume"));
    assert_close(
        t.weft().volume(),
        4.0,
        1e-12,
        &format!("{what}: weft volume"),
    );
}

fn check_volume_mm(t: &Tile, what: &str) {
    let expect = SIZE_MM.powi(3) / 2.0;
    let unit_area = t.warp.area();
    let cell = t.part_mm(Part::Cell);
    assert_eq!(cell.len(), 2, "{what}: the cell is two solids");
    // Together the two tiles span the cell [-size/2, size/2]^3.
    let s = SIZE_MM / 2.0;
    let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
    for (_, mesh) in &cell {
        let (l, h) = mesh.bounds().expect("vertices");
        (lo, hi) = (lo.min(l), hi.max(h));
    }
    assert_close_vec(
        lo,
        DVec3::splat(-s),
        1e-12 * s,
        &format!("{what}: cell min"),
    );
    assert_close_vec(hi, DVec3::splat(s), 1e-12 * s, &format!("{what}: cell max"));
    for (name, mesh) in cell {
        assert_close(
            mesh.volume(),
            expect,
            1e-12 * expect,
            &format!("{what}: {name} volume in mm^3"),
        );
        assert_close(
            mesh.area(),
            unit_area * s * s,
            1e-12 * unit_area * s * s,
            &format!("{what}: {name} area in mm^2"),
        );
    }
}

fn check_closed_oriented(mesh: &Mesh, what: &str) {
    let top = Topology::new(mesh);
    let bad: Vec<[usize; 2]> = top
        .edges
        .iter()
        .filter(|e| !e.is_manifold_consistent())
        .map(|e| e.v)
        .collect();
    assert!(
        top.is_closed_oriented(),
        "{what}: not closed and oriented, bad edges {bad:?}"
    );
    // Every vertex is used (an unused vertex would spoil Gauss-Bonnet and the counts).
    let mut used = vec![false; mesh.positions.len()];
    for f in &mesh.faces {
        for &v in f {
            used[v] = true;
        }
    }
    assert!(used.iter().all(|&u| u), "{what}: unused vertices");
    assert_eq!(
        mesh.kinds.len(),
        mesh.faces.len(),
        "{what}: one kind per face"
    );
}

/// Gauss-Bonnet with the crate's angles (`Mesh::angle_defects`).
fn check_gauss_bonnet(mesh: &Mesh, what: &str) {
    let total: f64 = mesh.angle_defects().iter().sum();
    assert_close(
        total.to_degrees(),
        720.0,
        1e-9,
        &format!("{what}: sum of angle defects (degrees)"),
    );
}

/// Gauss-Bonnet with independent, atan2-based angles (tests the construction alone).
fn check_gauss_bonnet_atan2(mesh: &Mesh, what: &str) {
    assert_close(
        common::angle_defect_sum_atan2(mesh).to_degrees(),
        720.0,
        1e-9,
        &format!("{what}: sum of angle defects, atan2 angles (degrees)"),
    );
}

fn check_planar(mesh: &Mesh, what: &str) {
    for f in 0..mesh.faces.len() {
        let pts = mesh.face_points(f);
        let dev = planarity_deviation(&pts);
        let dia = loop_diameter(&pts);
        assert!(
            dev <= PLANARITY_REL * dia,
            "{what}: face {f} ({:?}, {} vertices) is {dev:e} out of plane, diameter {dia}",
            mesh.kinds[f],
            pts.len()
        );
    }
}

fn check_no_degeneracy(mesh: &Mesh, what: &str) {
    for (f, loop_) in mesh.faces.iter().enumerate() {
        assert!(
            loop_.len() >= 3,
            "{what}: face {f} has {} vertices",
            loop_.len()
        );
        let mut sorted = loop_.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(
            sorted.len(),
            loop_.len(),
            "{what}: face {f} repeats a vertex: {loop_:?}"
        );
        let area = mesh.face_area(f);
        assert!(area >= 1e-12, "{what}: face {f} has area {area:e}");
    }
    let p = &mesh.positions;
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            let d = p[i].distance(p[j]);
            assert!(
                d >= 1e-12,
                "{what}: vertices {i} {:?} and {j} {:?} coincide (distance {d:e})",
                p[i],
                p[j]
            );
        }
    }
}

/// Distance from `q` to the nearest curve point.
fn nearest(curve: &BoundaryCurve, q: DVec3) -> f64 {
    curve
        .positions()
        .map(|p| p.distance(q))
        .fold(f64::INFINITY, f64::min)
}

fn check_curve_symmetry(curve: &BoundaryCurve, what: &str, mirrors: bool) {
    type Map = fn(DVec3) -> DVec3;
    let mut maps: Vec<(&str, Map)> = vec![("M", m), ("M^2", |p| m(m(p)))];
    if mirrors {
        maps.push(("x -> -x", |p| DVec3::new(-p.x, p.y, p.z)));
        maps.push(("y -> -y", |p| DVec3::new(p.x, -p.y, p.z)));
    }
    for (name, f) in maps {
        for (i, p) in curve.positions().enumerate() {
            let d = nearest(curve, f(p));
            assert!(
                d <= 1e-12,
                "{what}: {name} of curve point {i} {p:?} is {d:e} from the curve"
            );
        }
    }
    // Every curve point is on a side square and the curve is a closed loop of distinct points.
    let n = curve.len();
    assert!(n >= 8, "{what}: only {n} curve points");
    for (i, p) in curve.positions().enumerate() {
        assert!(
            p.x.abs().max(p.y.abs()) == 1.0 && p.z.abs() <= 1.0,
            "{what}: curve point {i} {p:?} is not on a side square"
        );
        let q = curve.points[(i + 1) % n].pos;
        assert!(
            p.distance(q) > 1e-12,
            "{what}: curve points {i}, {i}+1 coincide"
        );
    }
}

fn check_saddle(t: &Tile, what: &str) {
    let s = t.centre_angle_sum();
    assert!(
        s > TAU,
        "{what}: angle sum at the centre {} degrees is not above 360",
        s.to_degrees()
    );
    // The centre is only used by interface faces, and every interface face uses it.
    for (f, loop_) in t.warp.faces.iter().enumerate() {
        let at_centre = loop_.contains(&t.centre);
        assert_eq!(
            at_centre,
            t.warp.kinds[f] == FaceKind::Interface,
            "{what}: face {f} ({:?}) and the centre",
            t.warp.kinds[f]
        );
    }
    assert_eq!(t.warp.positions[t.centre], DVec3::ZERO, "{what}: centre");
}

fn check_weft_is_m_of_warp(t: &Tile, what: &str) {
    let (w, v) = (&t.warp, t.weft());
    assert_eq!(
        w.positions.len(),
        v.positions.len(),
        "{what}: vertex counts"
    );
    for (i, (&p, &q)) in w.positions.iter().zip(&v.positions).enumerate() {
        assert!(
            q == m(p),
            "{what}: weft vertex {i} is {q:?}, M(warp) is {:?}",
            m(p)
        );
    }
    assert_eq!(w.faces.len(), v.faces.len(), "{what}: face counts");
    for (f, (a, b)) in w.faces.iter().zip(&v.faces).enumerate() {
        let mut r = a.clone();
        r.reverse();
        assert_eq!(&r, b, "{what}: weft face {f} is not the reversed warp face");
    }
    for (f, (ka, kb)) in w.kinds.iter().zip(&v.kinds).enumerate() {
        let expect = match *ka {
            FaceKind::Boundary(c) => FaceKind::Boundary(
                CellFace::from_normal(m(c.normal())).expect("M maps axes to axes"),
            ),
            k => k,
        };
        assert_eq!(*kb, expect, "{what}: kind of weft face {f}");
    }
    // Congruence, measured: the same multisets of edge lengths and face areas.
    let lengths = |mesh: &Mesh| -> Vec<f64> {
        let mut l: Vec<f64> = Topology::new(mesh)
            .edges
            .iter()
            .map(|e| mesh.positions[e.v[0]].distance(mesh.positions[e.v[1]]))
            .collect();
        l.sort_by(f64::total_cmp);
        l
    };
    let areas = |mesh: &Mesh| -> Vec<f64> {
        let mut a: Vec<f64> = (0..mesh.faces.len()).map(|f| mesh.face_area(f)).collect();
        a.sort_by(f64::total_cmp);
        a
    };
    let (lw, lv) = (lengths(w), lengths(&v));
    assert_eq!(lw.len(), lv.len(), "{what}: edge counts");
    for (x, y) in lw.iter().zip(&lv) {
        assert_close(*x, *y, 1e-12, &format!("{what}: sorted edge lengths"));
    }
    for (x, y) in areas(w).iter().zip(&areas(&v)) {
        assert_close(*x, *y, 1e-12, &format!("{what}: sorted face areas"));
    }
}

/// The interface faces of a mesh as point loops.
fn interface_loops(mesh: &Mesh) -> Vec<Vec<DVec3>> {
    (0..mesh.faces.len())
        .filter(|&f| mesh.kinds[f] == FaceKind::Interface)
        .map(|f| mesh.face_points(f))
        .collect()
}

/// True when loop `b` is loop `a` walked backwards (up to the starting point), within `tol`.
fn is_reversed_loop(a: &[DVec3], b: &[DVec3], tol: f64) -> bool {
    let n = a.len();
    n == b.len() && (0..n).any(|s| (0..n).all(|i| a[i].distance(b[(s + n - i) % n]) <= tol))
}

fn check_interfaces_match(t: &Tile, what: &str) {
    let warp = interface_loops(&t.warp);
    let weft = interface_loops(&t.weft());
    assert_eq!(warp.len(), weft.len(), "{what}: interface face counts");
    let mut taken = vec![false; warp.len()];
    for (j, lv) in weft.iter().enumerate() {
        let hit = (0..warp.len()).find(|&i| !taken[i] && is_reversed_loop(&warp[i], lv, 1e-12));
        match hit {
            Some(i) => taken[i] = true,
            None => panic!("{what}: weft interface face {j} {lv:?} is no reversed warp face"),
        }
    }
}

fn check_cube_faces_split(t: &Tile, what: &str) {
    let weft = t.weft();
    for face in CellFace::ALL {
        let area = |mesh: &Mesh| -> f64 {
            (0..mesh.faces.len())
                .filter(|&f| mesh.kinds[f] == FaceKind::Boundary(face))
                .map(|f| {
                    let n = mesh.face_normal(f).expect("non-degenerate");
                    assert_close_vec(n, face.normal(), 1e-12, &format!("{what}: normal"));
                    mesh.face_area(f)
                })
                .sum()
        };
        let (aw, av) = (area(&t.warp), area(&weft));
        assert_close(
            aw + av,
            4.0,
            1e-12,
            &format!("{what}: {} warp + weft area", face.name()),
        );
    }
    // Each tile holds half of the cube surface: 12 of 24.
    for (name, mesh) in [("warp", &t.warp), ("weft", &weft)] {
        let boundary: f64 = (0..mesh.faces.len())
            .filter(|&f| matches!(mesh.kinds[f], FaceKind::Boundary(_)))
            .map(|f| mesh.face_area(f))
            .sum();
        assert_close(
            boundary,
            12.0,
            1e-12,
            &format!("{what}: {name} cube-surface area"),
        );
    }
}

fn check_samples(t: &Tile, samples: &[DVec3], what: &str) {
    let tw = fan_triangles(&t.warp);
    let tv = fan_triangles(&t.weft());
    let (mut in_warp, mut in_weft) = (0usize, 0usize);
    for &p in samples {
        let ww = winding_number_tris(&tw, p);
        let wv = winding_number_tris(&tv, p);
        let near_int = |w: f64| (w - w.round()).abs() < 1e-6;
        assert!(
            near_int(ww) && near_int(wv),
            "{what}: winding numbers {ww} (warp) {wv} (weft) at {p:?} are not integers"
        );
        let (iw, iv) = (ww.round() as i64, wv.round() as i64);
        assert!(
            matches!((iw, iv), (1, 0) | (0, 1)),
            "{what}: {p:?} has winding number {iw} in the warp and {iv} in the weft"
        );
        in_warp += (iw == 1) as usize;
        in_weft += (iv == 1) as usize;
    }
    assert_eq!(in_warp + in_weft, samples.len());
    // Both tiles are hit (each has volume 4 of 8).
    assert!(in_warp > 0 && in_weft > 0, "{what}: {in_warp} {in_weft}");
}

/// Closed-form area of the unsmoothed warp tile.
fn unsmoothed_area(a: f64, b: f64) -> f64 {
    12.0 + 4.0 * b * (1.0 + a * a).sqrt() + 4.0 * (2.0 * a * a + (1.0 - b) * (1.0 - b)).sqrt()
}

/// Closed-form angle sum at the centre of the unsmoothed tile (radians).
fn unsmoothed_centre_angle(a: f64, b: f64) -> f64 {
    let q = 1.0 + a * a + b * b;
    let alpha = ((1.0 + a * a - b * b) / q).clamp(-1.0, 1.0).acos();
    let beta = ((1.0 + b) / (2.0 * q).sqrt()).clamp(-1.0, 1.0).acos();
    4.0 * alpha + 8.0 * beta
}

// ---------------------------------------------------------------------------------------------
// Grid tests.

#[test]
fn grid_volume_is_half_the_cell_unit_and_mm() {
    for c in grid() {
        check_volume(&c.tile, &c.name);
        check_volume_mm(&c.tile, &c.name);
    }
}

#[test]
fn grid_weft_is_m_of_warp_and_congruent() {
    for c in grid() {
        check_weft_is_m_of_warp(&c.tile, &c.name);
    }
}

#[test]
fn grid_interface_faces_of_weft_are_the_warp_ones_reversed() {
    for c in grid() {
        check_interfaces_match(&c.tile, &c.name);
    }
}

#[test]
fn grid_each_cube_face_is_split_between_warp_and_weft() {
    for c in grid() {
        check_cube_faces_split(&c.tile, &c.name);
    }
}

/// ~1000 sample points per tile, split in three tests (one per scheme) to run in parallel.
fn grid_samples(scheme: Scheme) {
    let samples = open_cube_samples(10);
    assert_eq!(samples.len(), 1000);
    for a in A_GRID {
        for b in B_GRID {
            let rounds = if scheme == Scheme::Corner {
                0..=MAX_ROUNDS_GRID
            } else {
                1..=MAX_ROUNDS_GRID
            };
            for n in rounds {
                let t = tile(a, b, scheme, n);
                check_samples(&t, &samples, &format!("a={a} b={b} {scheme} x{n}"));
            }
        }
    }
}

#[test]
fn grid_sample_points_lie_in_exactly_one_tile_corner() {
    grid_samples(Scheme::Corner);
}

#[test]
fn grid_sample_points_lie_in_exactly_one_tile_vertex() {
    grid_samples(Scheme::Vertex);
}

#[test]
fn grid_sample_points_lie_in_exactly_one_tile_limit() {
    grid_samples(Scheme::Limit);
}

#[test]
fn grid_unsmoothed_area_and_centre_angle_match_closed_forms() {
    for c in grid().into_iter().filter(|c| c.rounds == 0) {
        assert_close(
            c.tile.warp.area(),
            unsmoothed_area(c.a, c.b),
            1e-12,
            &format!("{}: area", c.name),
        );
        assert_close(
            c.tile.centre_angle_sum(),
            unsmoothed_centre_angle(c.a, c.b),
            1e-9,
            &format!("{}: angle sum at O (radians)", c.name),
        );
    }
}

#[test]
fn grid_gauss_bonnet() {
    for c in grid() {
        check_gauss_bonnet_atan2(&c.tile.warp, &format!("{} warp", c.name));
        check_gauss_bonnet_atan2(&c.tile.weft(), &format!("{} weft", c.name));
    }
}

#[test]
fn grid_gauss_bonnet_with_the_crates_angles() {
    // Mesh::angle_defects, as the brief asks; all failures are listed at once.
    let mut failures = Vec::new();
    for c in grid() {
        for (name, mesh) in [("warp", c.tile.warp.clone()), ("weft", c.tile.weft())] {
            let total: f64 = mesh.angle_defects().iter().sum();
            let err = (total.to_degrees() - 720.0).abs();
            if err.is_nan() || err > 1e-9 {
                failures.push(format!("{} {name} ({err:.3e} degrees)", c.name));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of 750 meshes miss 720 degrees by more than 1e-9: {}",
        failures.len(),
        failures.join(", ")
    );
}

#[test]
fn grid_curve_is_closed_under_m_and_the_mirrors() {
    for c in grid() {
        check_curve_symmetry(&c.tile.curve, &c.name, true);
    }
}

#[test]
fn grid_warp_vertices_are_closed_under_the_mirrors() {
    // W is symmetric under x -> -x and y -> -y (tile.md, planar slab).
    for c in grid() {
        let p = &c.tile.warp.positions;
        for (name, f) in [
            ("x -> -x", DVec3::new(-1.0, 1.0, 1.0)),
            ("y -> -y", DVec3::new(1.0, -1.0, 1.0)),
        ] {
            for (i, &q) in p.iter().enumerate() {
                let d = p
                    .iter()
                    .map(|r| r.distance(q * f))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    d <= 1e-12,
                    "{}: {name} of vertex {i} {q:?} is {d:e} away",
                    c.name
                );
            }
        }
        // The mirrored warp has the same volume and area (it is the same solid).
        let mirrored = c
            .tile
            .warp
            .transformed(glam::DMat3::from_diagonal(DVec3::new(-1.0, 1.0, 1.0)));
        assert_close(mirrored.volume(), 4.0, 1e-12, &c.name);
    }
}

#[test]
fn grid_faces_are_planar() {
    for c in grid() {
        check_planar(&c.tile.warp, &format!("{} warp", c.name));
        check_planar(&c.tile.weft(), &format!("{} weft", c.name));
    }
}

#[test]
fn grid_meshes_are_closed_oriented_and_saddle_at_the_centre() {
    for c in grid() {
        check_closed_oriented(&c.tile.warp, &format!("{} warp", c.name));
        check_closed_oriented(&c.tile.weft(), &format!("{} weft", c.name));
        check_saddle(&c.tile, &c.name);
    }
}

#[test]
fn grid_no_degenerate_faces_or_coincident_vertices() {
    for c in grid() {
        check_no_degeneracy(&c.tile.warp, &format!("{} warp", c.name));
    }
}

#[test]
fn grid_sizes_grow_with_the_rounds() {
    // Each round doubles the smoothed polygon: the curve has at least 8 * 2^n points.
    for c in grid() {
        let min = 8usize << c.rounds;
        let have = c.tile.curve.len();
        // b = 0 merges coincident control points in the unsmoothed curve only.
        if c.rounds > 0 || c.b > 0.0 {
            assert!(
                have >= min,
                "{}: {have} curve points, expected at least {min}",
                c.name
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The reference rows of tile.md.

/// One reference row of tile.md.
struct Row {
    a: f64,
    b: f64,
    scheme: Scheme,
    rounds: u32,
    corners: usize,
    volume: f64,
    /// Warp area, as printed (6 decimals).
    area: &'static str,
    /// Angle sum at O in degrees, as printed (3 decimals).
    angle: &'static str,
}

const fn row(
    a: f64,
    b: f64,
    scheme: Scheme,
    rounds: u32,
    corners: usize,
    area: &'static str,
    angle: &'static str,
) -> Row {
    Row {
        a,
        b,
        scheme,
        rounds,
        corners,
        volume: 4.0,
        area,
        angle,
    }
}

#[test]
fn reference_rows_of_the_spec() {
    let rows = [
        row(1.0, 0.0, Scheme::Corner, 0, 8, "18.928203", "480.000"),
        row(1.0, 1.0, Scheme::Corner, 0, 8, "23.313708", "564.230"),
        row(0.5, 0.5, Scheme::Corner, 0, 12, "17.700170", "432.759"),
        row(0.75, 0.25, Scheme::Corner, 0, 12, "18.446152", "459.296"),
        row(0.5, 0.5, Scheme::Corner, 1, 20, "17.440552", "420.905"),
        row(0.5, 0.5, Scheme::Vertex, 1, 16, "17.234825", "414.453"),
    ];
    for r in rows {
        let what = format!("a={} b={} {} x{}", r.a, r.b, r.scheme, r.rounds);
        let t = tile(r.a, r.b, r.scheme, r.rounds);
        assert_eq!(t.curve.corners(), r.corners, "{what}: corners of the curve");
        assert_close(t.warp.volume(), r.volume, 1e-12, &format!("{what}: volume"));
        assert_close(
            t.weft().volume(),
            r.volume,
            1e-12,
            &format!("{what}: weft volume"),
        );
        assert_eq!(format!("{:.6}", t.warp.area()), r.area, "{what}: area");
        assert_eq!(
            format!("{:.3}", t.centre_angle_sum().to_degrees()),
            r.angle,
            "{what}: angle sum at O"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Property tests.

fn scheme_strategy() -> impl Strategy<Value = Scheme> {
    prop::sample::select(Scheme::ALL.to_vec())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 64,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn prop_tile_invariants(
        a in (0.0f64..1.0).prop_map(|x| 1.0 - x),
        b in 0.0f64..=1.0,
        n in 0u32..=5,
        scheme in scheme_strategy(),
    ) {
        let what = format!("a={a} b={b} {scheme} x{n}");
        let t = tile(a, b, scheme, n);
        let weft = t.weft();
        check_volume(&t, &what);
        check_closed_oriented(&t.warp, &what);
        check_closed_oriented(&weft, &what);
        check_gauss_bonnet_atan2(&t.warp, &what);
        check_gauss_bonnet_atan2(&weft, &what);
        check_gauss_bonnet(&t.warp, &what);
        check_planar(&t.warp, &what);
        check_curve_symmetry(&t.curve, &what, true);
        check_saddle(&t, &what);
        if n == 0 {
            assert_close(t.warp.area(), unsmoothed_area(a, b), 1e-12, &format!("{what}: area"));
            assert_close(
                t.centre_angle_sum(),
                unsmoothed_centre_angle(a, b),
                1e-9,
                &format!("{what}: angle sum at O"),
            );
        }
    }

    #[test]
    fn prop_cell_split(
        a in (0.0f64..1.0).prop_map(|x| 1.0 - x),
        b in 0.0f64..=1.0,
        n in 0u32..=3,
        scheme in scheme_strategy(),
    ) {
        let what = format!("a={a} b={b} {scheme} x{n}");
        let t = tile(a, b, scheme, n);
        check_weft_is_m_of_warp(&t, &what);
        check_interfaces_match(&t, &what);
        check_cube_faces_split(&t, &what);
        check_no_degeneracy(&t.warp, &what);
        check_samples(&t, &open_cube_samples(5), &what);
    }
}
