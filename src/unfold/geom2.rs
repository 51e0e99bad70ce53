//! Planar helpers for nets: rigid motions of the plane, face frames (3D face -> congruent 2D
//! polygon) and robust orientation.
//!
//! Net coordinates are in mm, y up, faces counter-clockwise seen from the outside of the solid.

use crate::mesh::metrics::newell;
use glam::{DVec2, DVec3};

/// A rigid motion of the plane (rotation then translation): `p -> R p + t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rigid {
    /// (cos, sin) of the rotation.
    pub rot: DVec2,
    /// Translation.
    pub t: DVec2,
}

impl Rigid {
    /// The identity motion.
    pub const IDENTITY: Rigid = Rigid {
        rot: DVec2::X,
        t: DVec2::ZERO,
    };

    /// Applies the motion to a point.
    pub fn apply(&self, p: DVec2) -> DVec2 {
        self.rot.rotate(p) + self.t
    }

    /// `self` after `other`: `p -> self(other(p))`.
    pub fn after(&self, other: &Rigid) -> Rigid {
        Rigid {
            rot: self.rot.rotate(other.rot),
            t: self.apply(other.t),
        }
    }

    /// The motion that maps segment (a0, a1) onto (b0, b1) (a0 -> b0, direction a1 - a0 onto
    /// b1 - b0). The segments should have equal length; if not, the direction is matched and
    /// a0 lands exactly on b0. A zero-length segment gives a pure translation.
    pub fn mapping(a0: DVec2, a1: DVec2, b0: DVec2, b1: DVec2) -> Rigid {
        let da = (a1 - a0).try_normalize().unwrap_or(DVec2::X);
        let db = (b1 - b0).try_normalize().unwrap_or(DVec2::X);
        // Rotation taking da to db.
        let rot = DVec2::new(da.dot(db), da.perp_dot(db));
        let rot = rot.try_normalize().unwrap_or(DVec2::X);
        Rigid {
            rot,
            t: b0 - rot.rotate(a0),
        }
    }

    /// Rotation by an angle (radians) about the origin.
    pub fn rotation(angle: f64) -> Rigid {
        Rigid {
            rot: DVec2::from_angle(angle),
            t: DVec2::ZERO,
        }
    }
}

/// A congruent copy of a planar 3D loop in the plane, counter-clockwise when the loop is
/// counter-clockwise about its Newell normal. The first vertex goes to the origin and the first
/// non-degenerate edge along +x. Non-planar loops are projected onto their Newell plane.
pub fn flatten(points: &[DVec3]) -> Vec<DVec2> {
    let n = newell(points).try_normalize().unwrap_or(DVec3::Z);
    let o = points[0];
    let ex = points
        .iter()
        .skip(1)
        .find_map(|p| (*p - o).try_normalize())
        .unwrap_or_else(|| n.any_orthonormal_vector());
    let ey = n.cross(ex);
    points
        .iter()
        .map(|p| DVec2::new((*p - o).dot(ex), (*p - o).dot(ey)))
        .collect()
}

/// Twice the signed area of a polygon (positive when counter-clockwise).
pub fn signed_area2(poly: &[DVec2]) -> f64 {
    let n = poly.len();
    (0..n).map(|i| poly[i].perp_dot(poly[(i + 1) % n])).sum()
}

/// Area centroid of a simple polygon; the mean of its vertices when its area is zero (and the
/// origin for an empty slice).
pub fn centroid(poly: &[DVec2]) -> DVec2 {
    let n = poly.len();
    let (mut a, mut c) = (0.0, DVec2::ZERO);
    for i in 0..n {
        let (p, q) = (poly[i], poly[(i + 1) % n]);
        let w = p.perp_dot(q);
        a += w;
        c += (p + q) * w;
    }
    if a != 0.0 {
        c / (3.0 * a)
    } else {
        poly.iter().copied().sum::<DVec2>() / n.max(1) as f64
    }
}

/// Exact orientation of (a, b, c): > 0 counter-clockwise, < 0 clockwise, 0 collinear.
pub fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// Axis-aligned box of points: (min, max).
pub fn bbox(points: impl IntoIterator<Item = DVec2>) -> (DVec2, DVec2) {
    points.into_iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(p), hi.max(p)),
    )
}

/// Convex hull (counter-clockwise, no collinear points) by the monotone chain, with exact
/// orientation tests.
pub fn convex_hull(points: &[DVec2]) -> Vec<DVec2> {
    let mut p: Vec<DVec2> = points.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let mut h: Vec<DVec2> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &DVec2>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && orient(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mapping_maps_segments() {
        let m = Rigid::mapping(
            DVec2::new(1.0, 1.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(0.0, 0.0),
            DVec2::new(0.0, 1.0),
        );
        assert!(m.apply(DVec2::new(1.0, 1.0)).distance(DVec2::ZERO) < 1e-15);
        assert!(m.apply(DVec2::new(2.0, 1.0)).distance(DVec2::Y) < 1e-15);
        let c = m.after(&Rigid::rotation(0.3));
        let p = DVec2::new(0.4, -2.0);
        assert!(c.apply(p).distance(m.apply(Rigid::rotation(0.3).apply(p))) < 1e-15);
    }

    #[test]
    fn flatten_is_congruent() {
        let pts = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(0.0, 2.0, 0.0),
        ];
        let f = flatten(&pts);
        for i in 0..3 {
            let j = (i + 1) % 3;
            assert!(((f[i] - f[j]).length() - (pts[i] - pts[j]).length()).abs() < 1e-15);
        }
        assert!(signed_area2(&f) > 0.0);
    }

    #[test]
    fn centroid_of_an_l() {
        let l: Vec<DVec2> = [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)]
            .iter()
            .map(|&(x, y)| DVec2::new(x, y))
            .collect();
        // Two unit squares at (0.5, 0.5) and (1.5, 0.5) plus one at (0.5, 1.5): mean of three.
        assert!(centroid(&l).distance(DVec2::new(2.5 / 3.0, 2.5 / 3.0)) < 1e-15);
        assert_eq!(centroid(&[DVec2::ONE, DVec2::ONE]), DVec2::ONE);
    }

    #[test]
    fn hull_of_square_with_inner_points() {
        let pts: Vec<DVec2> = [
            (0., 0.),
            (1., 0.),
            (1., 1.),
            (0., 1.),
            (0.5, 0.5),
            (0.5, 0.0),
        ]
        .iter()
        .map(|&(x, y)| DVec2::new(x, y))
        .collect();
        assert_eq!(convex_hull(&pts).len(), 4);
    }
}
