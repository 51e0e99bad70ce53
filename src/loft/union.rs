//! Per-line unions of Voronoi cells (i_overlay boolean union, non-zero fill): each control
//! line's polygon on a layer, convex, non-convex, with holes or in several pieces.

use glam::DVec2;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::overlay::FloatOverlay;
use serde::Serialize;

/// A polygon with holes: the outer ring counter-clockwise, holes clockwise, no repeated
/// closing point.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Polygon {
    /// Outer ring.
    pub outer: Vec<DVec2>,
    /// Holes.
    pub holes: Vec<Vec<DVec2>>,
}

impl Polygon {
    /// Area (outer minus holes).
    pub fn area(&self) -> f64 {
        super::voronoi::signed_area(&self.outer)
            + self
                .holes
                .iter()
                .map(|h| super::voronoi::signed_area(h))
                .sum::<f64>()
    }

    /// All rings, outer first.
    pub fn rings(&self) -> impl Iterator<Item = &Vec<DVec2>> {
        std::iter::once(&self.outer).chain(self.holes.iter())
    }

    /// Maps every point.
    pub fn map(&self, f: impl Fn(DVec2) -> DVec2) -> Polygon {
        Polygon {
            outer: self.outer.iter().map(|&p| f(p)).collect(),
            holes: self
                .holes
                .iter()
                .map(|h| h.iter().map(|&p| f(p)).collect())
                .collect(),
        }
    }

    /// True when `p` is inside (even-odd over all rings; boundary points either way).
    pub fn contains(&self, p: DVec2) -> bool {
        self.rings().filter(|r| ring_contains(r, p)).count() % 2 == 1
    }

    /// Distance from `p` to the nearest boundary point.
    pub fn boundary_distance(&self, p: DVec2) -> f64 {
        self.rings()
            .flat_map(|r| (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()])))
            .map(|(a, b)| segment_distance(p, a, b))
            .fold(f64::INFINITY, f64::min)
    }
}

/// Even-odd point in ring.
pub fn ring_contains(ring: &[DVec2], p: DVec2) -> bool {
    let mut inside = false;
    let n = ring.len();
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Distance from `p` to the segment `ab`.
pub fn segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let l2 = d.length_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + d * t - p).length()
}

fn to_ring(r: &[DVec2]) -> Vec<[f64; 2]> {
    r.iter().map(|p| [p.x, p.y]).collect()
}

fn from_shapes(shapes: Vec<Vec<Vec<[f64; 2]>>>) -> Vec<Polygon> {
    let mut out: Vec<Polygon> = shapes
        .into_iter()
        .filter_map(|shape| {
            let mut rings = shape.into_iter().map(|r| {
                r.into_iter()
                    .map(|p| DVec2::new(p[0], p[1]))
                    .collect::<Vec<_>>()
            });
            let outer = rings.next()?;
            Some(Polygon {
                outer,
                holes: rings.filter(|h| h.len() >= 3).collect(),
            })
        })
        .filter(|p| p.outer.len() >= 3 && p.area() > 0.0)
        .collect();
    // A deterministic order: largest first, then by the lowest point.
    out.sort_by(|a, b| {
        b.area()
            .total_cmp(&a.area())
            .then_with(|| low_point(a).total_cmp(&low_point(b)))
    });
    out
}

fn low_point(p: &Polygon) -> f64 {
    p.outer
        .iter()
        .map(|q| q.x + 1e3 * q.y)
        .fold(f64::INFINITY, f64::min)
}

/// The union of convex cells (counter-clockwise polygons).
pub fn union(cells: &[&Vec<DVec2>]) -> Vec<Polygon> {
    let contours: Vec<Vec<[f64; 2]>> = cells
        .iter()
        .filter(|c| c.len() >= 3)
        .map(|c| to_ring(c))
        .collect();
    if contours.is_empty() {
        return Vec::new();
    }
    from_shapes(
        FloatOverlay::<[f64; 2], i32>::from_subj(&contours)
            .overlay(OverlayRule::Subject, FillRule::NonZero),
    )
}

/// The intersection of two polygon sets.
pub fn intersection(a: &[Polygon], b: &[Polygon]) -> Vec<Polygon> {
    let rings = |s: &[Polygon]| -> Vec<Vec<[f64; 2]>> {
        s.iter()
            .flat_map(|p| p.rings().map(|r| to_ring(r)))
            .collect()
    };
    let (ra, rb) = (rings(a), rings(b));
    if ra.is_empty() || rb.is_empty() {
        return Vec::new();
    }
    from_shapes(
        FloatOverlay::<[f64; 2], i32>::with_subj_and_clip(&ra, &rb)
            .overlay(OverlayRule::Intersect, FillRule::EvenOdd),
    )
}

/// The polygons grown (positive) or shrunk (negative) by `d`.
pub fn offset(a: &[Polygon], d: f64) -> Vec<Polygon> {
    use i_overlay::mesh::float::outline::offset::OutlineOffset;
    use i_overlay::mesh::float::style::{LineJoin, OutlineStyle};
    let shapes: Vec<Vec<Vec<[f64; 2]>>> = a
        .iter()
        .map(|p| p.rings().map(|r| to_ring(r)).collect())
        .collect();
    if shapes.is_empty() {
        return Vec::new();
    }
    let style = OutlineStyle::new(d).line_join(LineJoin::Round(0.1));
    from_shapes(shapes.outline(&style))
}
