//! Trimming a glue tab to the face it is glued under.
//!
//! Folded, a tab on side `a -> b` of face F lies against the back of the partner face G; seen
//! flat, it covers the copy of G carried by the seam's isometry (G's edge mapped onto `a -> b`,
//! G on the tab's side). [`GlueRegion`] is that copy of G, shrunk by [`TAB_FACE_MARGIN_MM`]
//! except along the glued edge itself, minus every tab already glued under G: a tab clipped to
//! it ([`GlueRegion::clip`]) stays inside G and never doubles another tab. The boolean work is
//! i_overlay's (offset, union, intersection, difference; non-zero fill).

use super::super::geom2::{Rigid, signed_area2};
use glam::DVec2;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::overlay::FloatOverlay;
use i_overlay::mesh::float::outline::offset::OutlineOffset;
use i_overlay::mesh::float::style::{LineJoin, OutlineStyle};

/// Margin (mm) a glue tab keeps inside the outline of the face it is glued under, so that a
/// slightly misaligned fold does not leave it sticking out.
pub const TAB_FACE_MARGIN_MM: f64 = 0.5;
/// Points of a clipped tab closer than this (mm) to its edge's line are put exactly on it
/// (i_overlay rounds to its integer grid, far finer than this).
pub const ON_EDGE_MM: f64 = 1e-6;
/// Clipping left-overs smaller than this (mm^2) are dropped.
pub const SLIVER_AREA_MM2: f64 = 1e-3;

type Shapes = Vec<Vec<Vec<[f64; 2]>>>;

fn ring(p: &[DVec2]) -> Vec<[f64; 2]> {
    p.iter().map(|q| [q.x, q.y]).collect()
}

fn op(subj: &[Vec<[f64; 2]>], clip: &[Vec<[f64; 2]>], rule: OverlayRule) -> Shapes {
    FloatOverlay::<[f64; 2], i32>::from_subj_and_clip(&subj.to_vec(), &clip.to_vec())
        .overlay(rule, FillRule::NonZero)
}

fn flat(shapes: Shapes) -> Vec<Vec<[f64; 2]>> {
    shapes.into_iter().flatten().collect()
}

/// Where tabs on one side of a seam may go (in the tab's own piece coordinates).
#[derive(Debug, Clone)]
pub struct GlueRegion {
    /// The region's contours (outer rings counter-clockwise, holes clockwise).
    contours: Vec<Vec<[f64; 2]>>,
    /// The glued edge, a -> b in the tab face's loop order.
    a: DVec2,
    b: DVec2,
    /// The motion carrying this side's coordinates onto the partner face's.
    pub to_partner: Rigid,
}

impl GlueRegion {
    /// The region for a tab on side `a -> b`, glued under the partner face `partner` whose side
    /// of the same edge runs `pa -> pb` (so `a` meets `pb`), with `under`: the tabs already
    /// glued under the partner face, in its coordinates.
    pub fn new(
        a: DVec2,
        b: DVec2,
        pa: DVec2,
        pb: DVec2,
        partner: &[DVec2],
        under: &[Vec<DVec2>],
    ) -> Self {
        let to_partner = Rigid::mapping(a, b, pb, pa);
        let back = Rigid::mapping(pb, pa, a, b);
        let g: Vec<DVec2> = partner.iter().map(|&p| back.apply(p)).collect();
        let style = OutlineStyle::new(-TAB_FACE_MARGIN_MM).line_join(LineJoin::Miter(0.1));
        let shrunk: Shapes = ring(&g).outline(&style);
        // Along the glued edge the tab keeps its whole base: a strip of the face's own width
        // margin stays allowed there.
        let d = (b - a).normalize_or_zero();
        let n = DVec2::new(d.y, -d.x) * (2.0 * TAB_FACE_MARGIN_MM);
        let strip = vec![a, a + n, b + n, b];
        let strip = if signed_area2(&strip) < 0.0 {
            strip.into_iter().rev().collect()
        } else {
            strip
        };
        let near = op(&[ring(&strip)], &[ring(&g)], OverlayRule::Intersect);
        let mut allowed = op(&flat(shrunk), &flat(near), OverlayRule::Union);
        if !under.is_empty() {
            let others: Vec<Vec<[f64; 2]>> = under
                .iter()
                .map(|t| ring(&t.iter().map(|&p| back.apply(p)).collect::<Vec<_>>()))
                .collect();
            allowed = op(&flat(allowed), &others, OverlayRule::Difference);
        }
        Self {
            contours: flat(allowed),
            a,
            b,
            to_partner,
        }
    }

    /// `tab` (counter-clockwise, its base on the edge) cut to the region: the piece standing on
    /// the edge with the largest area, counter-clockwise, points on the edge's line put exactly
    /// on it. `None` when nothing of at least `min_base` mm of base is left.
    pub fn clip(&self, tab: &[DVec2], min_base: f64) -> Option<Vec<DVec2>> {
        if self.contours.is_empty() {
            return None;
        }
        let shapes = op(&[ring(tab)], &self.contours, OverlayRule::Intersect);
        let (a, b) = (self.a, self.b);
        let len = a.distance(b);
        let d = (b - a) / len;
        let mut best: Option<(f64, Vec<DVec2>)> = None;
        for shape in shapes {
            if shape.len() != 1 {
                continue; // a tab with a hole would double a tab glued under the same face
            }
            let mut poly: Vec<DVec2> = shape[0].iter().map(|p| DVec2::new(p[0], p[1])).collect();
            let mut on = Vec::new();
            for p in &mut poly {
                let t = (*p - a).dot(d);
                if (*p - a).perp_dot(d).abs() <= ON_EDGE_MM
                    && (-ON_EDGE_MM..=len + ON_EDGE_MM).contains(&t)
                {
                    *p = if t.abs() <= ON_EDGE_MM {
                        a
                    } else if (t - len).abs() <= ON_EDGE_MM {
                        b
                    } else {
                        a + d * t
                    };
                    on.push(t);
                }
            }
            let poly = clean(poly);
            if poly.len() < 3 || on.len() < 2 {
                continue;
            }
            // The base is the longest polygon edge lying on the hinge line: a tab that meets
            // its edge only at isolated points would be a loose part once cut.
            let on_line = |p: DVec2| (p - a).perp_dot(d).abs() <= ON_EDGE_MM;
            let n = poly.len();
            let base = (0..n)
                .filter(|&i| on_line(poly[i]) && on_line(poly[(i + 1) % n]))
                .map(|i| poly[i].distance(poly[(i + 1) % n]))
                .fold(0.0, f64::max);
            if base < min_base || !simple(&poly) {
                continue;
            }
            let area = 0.5 * signed_area2(&poly);
            if area.abs() < SLIVER_AREA_MM2 {
                continue;
            }
            let poly = if area < 0.0 {
                poly.into_iter().rev().collect()
            } else {
                poly
            };
            if best.as_ref().is_none_or(|(ba, _)| area.abs() > *ba) {
                best = Some((area.abs(), poly));
            }
        }
        best.map(|(_, p)| p)
    }
}

/// True when no two non-adjacent edges of the closed polygon come within [`ON_EDGE_MM`] of
/// each other (snapping points onto the hinge can make a clipped tab touch itself).
fn simple(poly: &[DVec2]) -> bool {
    let n = poly.len();
    let seg_dist = |p: DVec2, a: DVec2, b: DVec2| {
        let ab = b - a;
        let t = if ab.length_squared() > 0.0 {
            ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        p.distance(a + ab * t)
    };
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        for j in i + 1..n {
            if j == i + 1 || (i == 0 && j == n - 1) {
                continue;
            }
            let (c, e) = (poly[j], poly[(j + 1) % n]);
            let o1 = robust::orient2d(pt(a), pt(b), pt(c));
            let o2 = robust::orient2d(pt(a), pt(b), pt(e));
            let o3 = robust::orient2d(pt(c), pt(e), pt(a));
            let o4 = robust::orient2d(pt(c), pt(e), pt(b));
            let crosses = o1 * o2 < 0.0 && o3 * o4 < 0.0;
            let near = seg_dist(a, c, e)
                .min(seg_dist(b, c, e))
                .min(seg_dist(c, a, b))
                .min(seg_dist(e, a, b));
            if crosses || near <= ON_EDGE_MM {
                return false;
            }
        }
    }
    true
}

fn pt(p: DVec2) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

/// Drops repeated points and points on a straight line between their neighbours (i_overlay
/// keeps the input's collinear vertices).
fn clean(mut poly: Vec<DVec2>) -> Vec<DVec2> {
    poly.dedup_by(|p, q| p.distance(*q) <= ON_EDGE_MM);
    while poly.len() > 1 && poly[0].distance(poly[poly.len() - 1]) <= ON_EDGE_MM {
        poly.pop();
    }
    let mut changed = true;
    while changed && poly.len() > 3 {
        changed = false;
        let n = poly.len();
        for i in 0..n {
            let (p, q, r) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
            let twice = (q - p).perp_dot(r - q).abs();
            if twice <= ON_EDGE_MM * p.distance(r) && (q - p).dot(r - q) > 0.0 {
                poly.remove(i);
                changed = true;
                break;
            }
        }
    }
    poly
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tab_is_trimmed_to_a_narrow_partner_corner() {
        // Edge (0,0)->(20,0) of a face above it; the tab hangs below. The partner face, carried
        // onto the tab's side, is a thin triangle with a 20 degree corner at (0,0): the tab's
        // 45 degree end is cut back to it (and 0.5 mm inside).
        let (a, b) = (DVec2::ZERO, DVec2::new(20.0, 0.0));
        // Partner in its own coordinates: its side of the edge runs pa -> pb (its loop order),
        // so a meets pb.
        let (pa, pb) = (DVec2::ZERO, DVec2::new(20.0, 0.0));
        let apex = DVec2::new(20.0, 20.0 * 20f64.to_radians().tan());
        let partner = vec![pa, pb, apex];
        let tab = super::super::tab_polygon(a, b, 5.0).unwrap();
        let r = GlueRegion::new(a, b, pa, pb, &partner, &[]);
        let t = r.clip(&tab, 1.0).unwrap();
        let carried: Vec<DVec2> = t.iter().map(|&p| r.to_partner.apply(p)).collect();
        // Every point inside the partner triangle, the margin kept from its other two edges
        // (away from the glued edge's strip).
        let dist = |p: DVec2, u: DVec2, v: DVec2| (v - u).normalize().perp_dot(p - u);
        for p in &carried {
            assert!(p.y >= -1e-9, "{p}");
            for (u, v) in [(pb, apex), (apex, pa)] {
                let s = dist(*p, u, v);
                assert!(s >= -1e-6, "{p} outside");
                assert!(
                    s >= TAB_FACE_MARGIN_MM - 1e-4 || p.y <= 2.0 * TAB_FACE_MARGIN_MM + 1e-6,
                    "{p} {s}"
                );
            }
        }
        let area = 0.5 * signed_area2(&t);
        assert!(area > 0.0 && area < 0.5 * signed_area2(&tab));
        // A second tab glued under the same face cannot overlap the first.
        let r2 = GlueRegion::new(a, b, pa, pb, &partner, &[carried]);
        assert!(r2.clip(&tab, 1.0).is_none());
    }
}
