//! Planar regions: a 2D frame on a plane in space, polygons with holes in it, their boolean
//! intersection (i_overlay) and the disc-in-region test the magnet fit needs.
//!
//! A [`Frame`] has an origin, an in-plane axis `t` (the "thickness" axis of a connecting face,
//! the line the magnet pair sits on) and `s = n x t`; 2D coordinates are `(along t, along s)`.

use glam::{DVec2, DVec3};
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::overlay::FloatOverlay;

/// A region: rings of points (outer rings counter-clockwise, holes clockwise), read with the
/// even-odd rule, so the orientation only matters for the signed area.
pub type Region = Vec<Vec<DVec2>>;

/// An orthonormal frame on a plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Origin (on the plane).
    pub origin: DVec3,
    /// Unit normal.
    pub n: DVec3,
    /// First in-plane axis.
    pub t: DVec3,
    /// Second in-plane axis, `n x t`.
    pub s: DVec3,
}

impl Frame {
    /// A frame from an origin, a normal and a direction projected into the plane. `None` when
    /// the direction is (nearly) along the normal.
    pub fn new(origin: DVec3, n: DVec3, dir: DVec3) -> Option<Self> {
        let n = n.normalize();
        let t = dir - n * dir.dot(n);
        if t.length() < 1e-9 {
            return None;
        }
        let t = t.normalize();
        Some(Self {
            origin,
            n,
            t,
            s: n.cross(t),
        })
    }

    /// 2D coordinates of a point (its component along `n` is dropped).
    pub fn to_2d(&self, p: DVec3) -> DVec2 {
        let d = p - self.origin;
        DVec2::new(d.dot(self.t), d.dot(self.s))
    }

    /// The point of the plane with 2D coordinates `q`.
    pub fn to_3d(&self, q: DVec2) -> DVec3 {
        self.origin + self.t * q.x + self.s * q.y
    }
}

/// Twice the signed area of a ring.
pub fn ring_area2(r: &[DVec2]) -> f64 {
    let n = r.len();
    (0..n).map(|i| r[i].perp_dot(r[(i + 1) % n])).sum()
}

/// Area of a region (outer rings minus holes, whatever their orientation as returned by the
/// boolean engine: it keeps outer rings and holes oppositely oriented).
pub fn area(region: &Region) -> f64 {
    0.5 * region.iter().map(|r| ring_area2(r)).sum::<f64>().abs()
}

/// Area-weighted centroid of a region; `None` for an empty one.
pub fn centroid(region: &Region) -> Option<DVec2> {
    let (mut a, mut c) = (0.0, DVec2::ZERO);
    for r in region {
        let n = r.len();
        for i in 0..n {
            let (p, q) = (r[i], r[(i + 1) % n]);
            let w = p.perp_dot(q);
            a += w;
            c += (p + q) * w;
        }
    }
    (a.abs() > 1e-18).then(|| c / (3.0 * a))
}

fn contours(region: &Region) -> Vec<Vec<[f64; 2]>> {
    region
        .iter()
        .filter(|r| r.len() >= 3)
        .map(|r| r.iter().map(|p| [p.x, p.y]).collect())
        .collect()
}

fn from_shapes(shapes: Vec<Vec<Vec<[f64; 2]>>>) -> Region {
    shapes
        .into_iter()
        .flatten()
        .map(|r| r.into_iter().map(|p| DVec2::new(p[0], p[1])).collect())
        .collect()
}

/// The union of polygons (non-zero fill: faces of one tile in one plane never overlap, so
/// this merges them along shared edges).
pub fn union(polys: &[Vec<DVec2>]) -> Region {
    let subj: Vec<Vec<DVec2>> = polys.iter().map(|p| oriented_ccw(p)).collect();
    let c = contours(&subj);
    if c.is_empty() {
        return Vec::new();
    }
    from_shapes(
        FloatOverlay::<[f64; 2], i32>::from_subj(&c)
            .overlay(OverlayRule::Subject, FillRule::NonZero),
    )
}

/// The intersection of two regions.
pub fn intersect(a: &Region, b: &Region) -> Region {
    let (ca, cb) = (contours(a), contours(b));
    if ca.is_empty() || cb.is_empty() {
        return Vec::new();
    }
    from_shapes(
        FloatOverlay::<[f64; 2], i32>::from_subj_and_clip(&ca, &cb)
            .overlay(OverlayRule::Intersect, FillRule::EvenOdd),
    )
}

fn oriented_ccw(p: &[DVec2]) -> Vec<DVec2> {
    let mut v = p.to_vec();
    if ring_area2(&v) < 0.0 {
        v.reverse();
    }
    v
}

/// Even-odd point-in-region test (points on the boundary count either way).
pub fn contains(region: &Region, p: DVec2) -> bool {
    let mut inside = false;
    for r in region {
        let n = r.len();
        for i in 0..n {
            let (a, b) = (r[i], r[(i + 1) % n]);
            if (a.y > p.y) != (b.y > p.y) {
                let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if x > p.x {
                    inside = !inside;
                }
            }
        }
    }
    inside
}

/// Distance from a point to a segment.
pub fn segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let l2 = ab.length_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * t - p).length()
}

/// Distance from a point to the region's boundary.
pub fn boundary_distance(region: &Region, p: DVec2) -> f64 {
    let mut d = f64::INFINITY;
    for r in region {
        let n = r.len();
        for i in 0..n {
            d = d.min(segment_distance(p, r[i], r[(i + 1) % n]));
        }
    }
    d
}

/// Whether the closed disc of radius `radius` about `c` lies inside the region, up to
/// `tol` (mm): its centre is inside and no boundary point is nearer than `radius - tol`.
pub fn disc_inside(region: &Region, c: DVec2, radius: f64, tol: f64) -> bool {
    contains(region, c) && boundary_distance(region, c) >= radius - tol
}

/// The extent of a region along the first axis: (min, max); `None` when empty.
pub fn extent_t(region: &Region) -> Option<(f64, f64)> {
    let xs = region.iter().flatten().map(|p| p.x);
    let lo = xs.clone().fold(f64::INFINITY, f64::min);
    let hi = xs.fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then_some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(c: DVec2, h: f64) -> Vec<DVec2> {
        vec![
            c + DVec2::new(-h, -h),
            c + DVec2::new(h, -h),
            c + DVec2::new(h, h),
            c + DVec2::new(-h, h),
        ]
    }

    #[test]
    fn intersection_of_offset_squares_has_the_overlap_area() {
        let a = union(&[square(DVec2::ZERO, 1.0)]);
        let b = union(&[square(DVec2::new(1.0, 0.5), 1.0)]);
        let i = intersect(&a, &b);
        assert!((area(&i) - 1.0 * 1.5).abs() < 1e-9, "{}", area(&i));
        let c = centroid(&i).unwrap();
        assert!((c - DVec2::new(0.5, 0.25)).length() < 1e-9);
    }

    #[test]
    fn union_merges_faces_along_a_shared_edge() {
        let u = union(&[square(DVec2::ZERO, 1.0), square(DVec2::new(2.0, 0.0), 1.0)]);
        assert_eq!(u.len(), 1);
        assert!((area(&u) - 8.0).abs() < 1e-9);
    }

    #[test]
    fn disc_test_measures_to_the_boundary() {
        let r = union(&[square(DVec2::ZERO, 1.0)]);
        assert!(disc_inside(&r, DVec2::ZERO, 1.0, 1e-9));
        assert!(!disc_inside(&r, DVec2::new(0.01, 0.0), 1.0, 1e-9));
        assert!(!disc_inside(&r, DVec2::new(3.0, 0.0), 0.1, 1e-9));
    }
}
