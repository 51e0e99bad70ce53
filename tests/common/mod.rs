//! Helpers shared by the integration tests (include with `mod common;`).
//!
//! - [`assert_close`]: approximate equality with a message naming the quantity.
//! - [`winding_number`]: the generalized winding number of a closed polygon mesh about a point
//!   (sum of the signed solid angles of its fan-triangulated faces over 4 pi): 1 inside an
//!   outward-oriented closed mesh, 0 outside, 1/2 on a face.
//! - [`tile`]: a unit-cell tile at the default size from (a, b, scheme, rounds).
//! - [`shared_mesh`]: a mesh of `../shared/meshes/` scaled to a given largest side;
//!   [`SHARED_BASELINE`]: those meshes with the baseline unfolder's piece counts.
//! - [`net_check`]: independent checks of a net against its mesh ([`net_check::check_net`]
//!   runs them all on an unfolding).
//! - [`weave`]: a sample job's weave ([`weave::sample_weave`]).
#![allow(dead_code)] // each test file uses its own subset

pub mod net_check;
pub mod weave;

use glam::DVec3;
use wovenfold::mesh::Mesh;
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

/// Panics unless `|a - b| <= tol`, naming `what` and both values.
#[track_caller]
pub fn assert_close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        a.is_finite() && b.is_finite() && (a - b).abs() <= tol,
        "{what}: {a:.17} vs {b:.17} (difference {:e}, tolerance {tol:e})",
        (a - b).abs()
    );
}

/// Panics unless the two points are within `tol` of each other.
#[track_caller]
pub fn assert_close_vec(a: DVec3, b: DVec3, tol: f64, what: &str) {
    assert!(
        a.is_finite() && b.is_finite() && a.distance(b) <= tol,
        "{what}: {a:?} vs {b:?} (distance {:e}, tolerance {tol:e})",
        a.distance(b)
    );
}

/// The tile for (a, b) smoothed `rounds` times with `scheme`, at the default 50 mm size.
#[track_caller]
pub fn tile(a: f64, b: f64, scheme: Scheme, rounds: u32) -> Tile {
    let smoothing = Smoothing::new(scheme, rounds).expect("valid smoothing");
    let params = TileParams::new(a, b, smoothing, 50.0).expect("valid parameters");
    Tile::new(&params).unwrap_or_else(|e| panic!("a={a} b={b} {scheme} x{rounds}: {e}"))
}

/// The shared mesh `../shared/meshes/NAME.obj`, scaled about the origin so that the largest
/// side of its bounding box is `size_mm`.
#[track_caller]
pub fn shared_mesh(name: &str, size_mm: f64) -> Mesh {
    let path = format!("../shared/meshes/{name}.obj");
    let m = wovenfold::mesh::obj::read_obj(std::path::Path::new(&path)).unwrap();
    let (lo, hi) = m.bounds().unwrap();
    m.scaled(size_mm / (hi - lo).max_element())
}

/// The shared meshes and the piece counts of the baseline unfolder on them (SOURCES.md; 66 is
/// the better of 66-68): the unfolder must not need more pieces.
pub const SHARED_BASELINE: [(&str, usize); 6] = [
    ("cube", 1),
    ("icosphere1", 1),
    ("icosphere2", 1),
    ("spot_control_mesh", 16),
    ("fuze", 15),
    ("spot_quadrangulated", 66),
];

/// Signed solid angle of the triangle (a, b, c) seen from the origin (Van Oosterom and
/// Strackee). Positive when the triangle is counter-clockwise seen from the origin's
/// opposite side, i.e. the origin is behind its right-hand normal.
pub fn solid_angle(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let num = a.dot(b.cross(c));
    let den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    2.0 * num.atan2(den)
}

/// The faces of a mesh as fan triangles (exact for planar faces, convex or not: the signed
/// solid angles of the fan add up to the polygon's).
pub fn fan_triangles(mesh: &Mesh) -> Vec<[DVec3; 3]> {
    let mut out = Vec::new();
    for f in &mesh.faces {
        let p0 = mesh.positions[f[0]];
        for i in 1..f.len().saturating_sub(1) {
            out.push([p0, mesh.positions[f[i]], mesh.positions[f[i + 1]]]);
        }
    }
    out
}

/// Generalized winding number of a triangle soup about `p`.
pub fn winding_number_tris(tris: &[[DVec3; 3]], p: DVec3) -> f64 {
    let s: f64 = tris
        .iter()
        .map(|t| solid_angle(t[0] - p, t[1] - p, t[2] - p))
        .sum();
    s / (4.0 * std::f64::consts::PI)
}

/// Generalized winding number of a closed polygon mesh about `p` (1 inside, 0 outside).
pub fn winding_number(mesh: &Mesh, p: DVec3) -> f64 {
    winding_number_tris(&fan_triangles(mesh), p)
}

/// A deterministic `k x k x k` grid of points in the open cube (-1, 1)^3, each axis shifted by
/// a different irrational fraction of a cell so that no point lies on a coordinate plane, a
/// diagonal plane (x = +-y, ...) or a cube face.
pub fn open_cube_samples(k: usize) -> Vec<DVec3> {
    let shift = [0.123_456_7, 0.271_828_1, 0.314_159_2];
    let c = |i: usize, s: f64| -1.0 + 2.0 * (i as f64 + 0.5 + s) / k as f64;
    let mut out = Vec::with_capacity(k * k * k);
    for i in 0..k {
        for j in 0..k {
            for l in 0..k {
                out.push(DVec3::new(c(i, shift[0]), c(j, shift[1]), c(l, shift[2])));
            }
        }
    }
    out
}

/// Interior angle at `at` of a planar face with unit normal `n` (radians, in [0, 2 pi)),
/// computed with atan2, accurate also for nearly straight corners (where acos loses half the
/// digits).
pub fn corner_angle_atan2(prev: DVec3, at: DVec3, next: DVec3, n: DVec3) -> f64 {
    let (d0, d1) = (prev - at, next - at);
    let a = d0.cross(d1).length().atan2(d0.dot(d1));
    if (at - prev).cross(next - at).dot(n) < 0.0 {
        std::f64::consts::TAU - a
    } else {
        a
    }
}

/// Sum of the angle defects of all used vertices (radians), with [`corner_angle_atan2`]: an
/// independent check of `Mesh::angle_defects`.
pub fn angle_defect_sum_atan2(mesh: &Mesh) -> f64 {
    let mut used = vec![false; mesh.positions.len()];
    let mut angles = 0.0;
    for (f, loop_) in mesh.faces.iter().enumerate() {
        let p = mesh.face_points(f);
        let n = wovenfold::mesh::metrics::newell(&p).normalize();
        let k = p.len();
        for i in 0..k {
            used[loop_[i]] = true;
            angles += corner_angle_atan2(p[(i + k - 1) % k], p[i], p[(i + 1) % k], n);
        }
    }
    let vertices = used.iter().filter(|&&u| u).count() as f64;
    vertices * std::f64::consts::TAU - angles
}
