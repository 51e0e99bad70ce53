//! Fitting the magnet pair into the shared regions.
//!
//! A pair sits on the thickness axis `t` of every connecting face, at `t = +d` and `t = -d`
//! from the cell-face centre. A separation `d` fits when, on every face site:
//! - both discs, grown by the margin, lie inside the site's shared region (the intersection of
//!   the regions of every contact the face takes part in, so on both tiles of every contact);
//! - the two pockets keep a web of one margin between them (`2 d >= diameter + margin`);
//! - the magnet, a solid cylinder from `recess` to `recess + height` behind the face with its
//!   axis along the face normal, lies inside its tile ([`cylinder_inside`]).
//!
//! The largest `d` that fits on every site is chosen (the widest lever against peeling), on a
//! grid of [`D_STEP_MM`] so that positions are round numbers.

use super::plane::{self, Region};
use super::site::FaceSite;
use crate::mesh::Mesh;
use glam::{DVec2, DVec3};

/// Grid of the pair's half separation (mm): fine against magnet sizes, round in the output.
pub const D_STEP_MM: f64 = 0.01;
/// Slack of the containment tests (mm): far below any cutting or printing accuracy, far above
/// the rounding of the polygon booleans (about 1e-12 mm at tile sizes).
pub const FIT_TOL_MM: f64 = 1e-7;

/// Magnet geometry as the fit sees it (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Radius.
    pub radius: f64,
    /// Height (along the face normal).
    pub height: f64,
    /// Clearance to every region boundary and between the two pockets.
    pub margin: f64,
    /// Depth of the outer face behind the tile's face.
    pub recess: f64,
}

/// Whether the pair at half separation `d` fits a site's region (the planar tests).
pub fn fits_region(region: &Region, d: f64, disc: &Disc) -> bool {
    2.0 * d + FIT_TOL_MM >= 2.0 * disc.radius + disc.margin
        && [d, -d].iter().all(|&x| {
            plane::disc_inside(
                region,
                DVec2::new(x, 0.0),
                disc.radius + disc.margin,
                FIT_TOL_MM,
            )
        })
}

/// Whether the pair at `d` lies inside the site's tile (the solid test, in the type frame).
pub fn fits_tile(site: &FaceSite, mesh: &Mesh, d: f64, disc: &Disc) -> bool {
    [d, -d].iter().all(|&x| {
        let top = site.frame.to_3d(DVec2::new(x, 0.0)) - site.frame.n * disc.recess;
        cylinder_inside(mesh, top, -site.frame.n, disc.radius, disc.height)
    })
}

/// The largest `d` on the grid at which the planar tests pass for this site, scanning down
/// from the region's extent; `None` when none does.
pub fn max_d_region(region: &Region, disc: &Disc) -> Option<f64> {
    let (lo, hi) = plane::extent_t(region)?;
    let top = hi.min(-lo) - disc.radius - disc.margin;
    let d_lo = disc.radius + disc.margin / 2.0;
    if top < d_lo - FIT_TOL_MM {
        return None;
    }
    let mut k = (top / D_STEP_MM + 1e-9).floor() as i64;
    let k_lo = ((d_lo - FIT_TOL_MM) / D_STEP_MM).ceil() as i64;
    while k >= k_lo {
        let d = k as f64 * D_STEP_MM;
        if fits_region(region, d, disc) {
            return Some(d);
        }
        k -= 1;
    }
    None
}

/// The largest `d` on the grid that fits every site (planar and solid tests); `None` when
/// no separation does.
pub fn choose_d(sites: &[FaceSite], meshes: &[&Mesh], disc: &Disc) -> Option<f64> {
    let mut d = f64::INFINITY;
    for s in sites {
        d = d.min(max_d_region(&s.region, disc)?);
    }
    let d_lo = disc.radius + disc.margin / 2.0;
    let mut k = (d / D_STEP_MM).round() as i64;
    while k as f64 * D_STEP_MM >= d_lo - FIT_TOL_MM {
        let d = k as f64 * D_STEP_MM;
        if sites
            .iter()
            .zip(meshes)
            .all(|(s, m)| fits_region(&s.region, d, disc) && fits_tile(s, m, d, disc))
        {
            return Some(d);
        }
        k -= 1;
    }
    None
}

/// The largest diameter (to 0.1 mm, at the given height, margin and recess) whose pair fits
/// every site; `None` when not even 0.1 mm does.
pub fn largest_diameter(sites: &[FaceSite], meshes: &[&Mesh], disc: &Disc) -> Option<f64> {
    let ok = |dia: f64| {
        choose_d(
            sites,
            meshes,
            &Disc {
                radius: dia / 2.0,
                ..*disc
            },
        )
        .is_some()
    };
    let (mut lo, mut hi) = (0, 10_000); // tenths of a mm
    if !ok(0.1) {
        return None;
    }
    lo = lo.max(1);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if ok(mid as f64 / 10.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo as f64 / 10.0)
}

/// Signed solid angle of the triangle (a, b, c) seen from the origin (Van Oosterom and
/// Strackee).
fn solid_angle(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let num = a.dot(b.cross(c));
    let den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    2.0 * num.atan2(den)
}

/// Winding number of a closed, outward-oriented mesh about a point (1 inside, 0 outside).
pub fn winding_number(mesh: &Mesh, p: DVec3) -> f64 {
    let mut w = 0.0;
    for f in &mesh.faces {
        let a = mesh.positions[f[0]] - p;
        for k in 1..f.len() - 1 {
            w += solid_angle(a, mesh.positions[f[k]] - p, mesh.positions[f[k + 1]] - p);
        }
    }
    w / (4.0 * std::f64::consts::PI)
}

/// Whether the solid cylinder with top centre `top`, axis `axis` (unit, pointing into the
/// solid), radius and height lies inside the closed mesh: its centre is inside (winding
/// number) and no face of the mesh reaches into the cylinder (each face is clipped to the
/// cylinder's slab, projected along the axis, and kept clear of the disc), up to
/// [`FIT_TOL_MM`] (so faces touching the cylinder, like the tile face a flush magnet sits
/// under, are allowed).
pub fn cylinder_inside(mesh: &Mesh, top: DVec3, axis: DVec3, radius: f64, height: f64) -> bool {
    let centre = top + axis * (height / 2.0);
    if winding_number(mesh, centre) < 0.5 {
        return false;
    }
    let (lo, hi) = (FIT_TOL_MM, height - FIT_TOL_MM);
    let r = radius - FIT_TOL_MM;
    let u = axis.any_orthonormal_vector();
    let v = axis.cross(u);
    for f in &mesh.faces {
        let mut poly: Vec<DVec3> = f.iter().map(|&i| mesh.positions[i] - top).collect();
        poly = clip(&poly, axis, lo, true);
        poly = clip(&poly, axis, hi, false);
        if poly.is_empty() {
            continue;
        }
        let q: Vec<DVec2> = poly
            .iter()
            .map(|p| DVec2::new(p.dot(u), p.dot(v)))
            .collect();
        let n = q.len();
        if (0..n).any(|i| plane::segment_distance(DVec2::ZERO, q[i], q[(i + 1) % n]) < r) {
            return false;
        }
        if n >= 3 && plane::ring_area2(&q).abs() > 1e-12 && plane::contains(&vec![q], DVec2::ZERO) {
            return false;
        }
    }
    true
}

/// Sutherland-Hodgman clip of a polygon to `p . axis >= level` (keep_above) or `<= level`.
fn clip(poly: &[DVec3], axis: DVec3, level: f64, keep_above: bool) -> Vec<DVec3> {
    let side = |p: &DVec3| {
        let h = p.dot(axis) - level;
        if keep_above { h } else { -h }
    };
    let mut out = Vec::new();
    let n = poly.len();
    for i in 0..n {
        let (p, q) = (poly[i], poly[(i + 1) % n]);
        let (sp, sq) = (side(&p), side(&q));
        if sp >= 0.0 {
            out.push(p);
        }
        if (sp >= 0.0) != (sq >= 0.0) {
            out.push(p + (q - p) * (sp / (sp - sq)));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cylinder_in_a_cube_fits_until_it_touches_a_side() {
        let cube = Mesh::cube(10.0);
        let top = DVec3::new(5.0, 5.0, 10.0);
        assert!(cylinder_inside(&cube, top, DVec3::NEG_Z, 3.0, 2.0));
        assert!(cylinder_inside(&cube, top, DVec3::NEG_Z, 5.0, 10.0));
        assert!(!cylinder_inside(&cube, top, DVec3::NEG_Z, 5.1, 2.0));
        assert!(!cylinder_inside(&cube, top, DVec3::NEG_Z, 3.0, 10.5));
        let off = DVec3::new(8.5, 5.0, 10.0);
        assert!(!cylinder_inside(&cube, off, DVec3::NEG_Z, 2.0, 2.0));
        assert!((winding_number(&cube, DVec3::splat(5.0)) - 1.0).abs() < 1e-12);
        assert!(winding_number(&cube, DVec3::splat(11.0)).abs() < 1e-12);
    }
}
