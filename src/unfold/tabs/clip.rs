//! Trimming a glue tab to the face it is glued under.
//!
//! Folded, a tab on side `a -> b` of face F lies against the back of the partner face G; seen
//! flat, it covers the copy of G carried by the seam's isometry (G's edge mapped onto `a -> b`,
//! G on the tab's side). [`GlueRegion`] is that copy of G, shrunk by [`TAB_FACE_MARGIN_MM`]
//! except along the glued edge itself, minus every tab already glued under G: a tab clipped to
//! it ([`GlueRegion::clip`]) stays inside G and never doubles another tab. The boolean work is
//! i_overlay's (offset, union, intersection, difference; non-zero fill).

use super::super::geom2::{Rigid, signed_area2};
use crate::mesh::planar::is_convex;
use glam::DVec2;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::overlay::FloatOverlay;
use i_overlay::mesh::float::outline::offset::OutlineOffset;
use i_overlay::mesh::float::style::{LineJoin, OutlineStyle};
use std::sync::OnceLock;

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
///
/// Building the region takes three boolean operations and clipping a tab to it a fourth, which
/// made them most of the unfolder's time; most partner faces, though, are convex and most
/// tabs clear of the tabs already under them, and for those cutting the tab by half-planes
/// is exact there without booleans ([`GlueRegion::clip_convex`]); the region is built (once,
/// lazily) only for the rest.
#[derive(Debug, Clone)]
pub struct GlueRegion {
    /// The partner face carried onto the tab's side (counter-clockwise).
    face: Vec<DVec2>,
    /// Index in `face` of the glued edge's first corner (the edge runs to the next corner).
    glued: usize,
    /// Tabs already glued under the partner face, carried onto the tab's side.
    under: Vec<Vec<DVec2>>,
    /// The region's contours (outer rings counter-clockwise, holes clockwise), built on first
    /// use.
    contours: OnceLock<Vec<Vec<[f64; 2]>>>,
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
        let n = partner.len();
        let glued = (0..n)
            .min_by(|&i, &j| {
                let miss = |k: usize| partner[k].distance(pa) + partner[(k + 1) % n].distance(pb);
                miss(i).total_cmp(&miss(j))
            })
            .unwrap_or(0);
        Self {
            face: partner.iter().map(|&p| back.apply(p)).collect(),
            glued,
            under: under
                .iter()
                .map(|t| t.iter().map(|&p| back.apply(p)).collect())
                .collect(),
            contours: OnceLock::new(),
            a,
            b,
            to_partner,
        }
    }

    /// The region's contours: the partner face shrunk by [`TAB_FACE_MARGIN_MM`], with a strip
    /// of twice the margin along the glued edge given back, minus the tabs under it.
    fn contours(&self) -> &[Vec<[f64; 2]>] {
        self.contours.get_or_init(|| {
            let (a, b, g) = (self.a, self.b, &self.face);
            let style = OutlineStyle::new(-TAB_FACE_MARGIN_MM).line_join(LineJoin::Miter(0.1));
            let shrunk: Shapes = ring(g).outline(&style);
            // Along the glued edge the tab keeps its whole base: a strip of the face's own
            // width margin stays allowed there.
            let d = (b - a).normalize_or_zero();
            let n = DVec2::new(d.y, -d.x) * (2.0 * TAB_FACE_MARGIN_MM);
            let strip = vec![a, a + n, b + n, b];
            let strip = if signed_area2(&strip) < 0.0 {
                strip.into_iter().rev().collect()
            } else {
                strip
            };
            let near = op(&[ring(&strip)], &[ring(g)], OverlayRule::Intersect);
            let mut allowed = op(&flat(shrunk), &flat(near), OverlayRule::Union);
            if !self.under.is_empty() {
                let others: Vec<Vec<[f64; 2]>> = self.under.iter().map(|t| ring(t)).collect();
                allowed = op(&flat(allowed), &others, OverlayRule::Difference);
            }
            flat(allowed)
        })
    }

    /// The convex `tab` (its base on the glued edge) cut to the region without boolean
    /// operations, where that is exact: the partner face is convex, so the region below the
    /// strip's top (depth 2 margins from the glued edge) is the tab cut by the face's edges and
    /// the strip, and above it the tab cut by the face's edges moved [`TAB_FACE_MARGIN_MM`]
    /// inwards (the inward offset of a convex polygon is that intersection of half-planes);
    /// the two convex parts meet along the strip's top. `None` (go the general way) when the
    /// face or the tab is not convex, the parts do not meet along a common line, or a tab
    /// under the face may share interior with them.
    pub fn clip_convex(&self, tab: &[DVec2]) -> Option<Vec<DVec2>> {
        let g = &self.face;
        let n = g.len();
        if n < 3 || !is_convex(g) || !is_convex(tab) {
            return None;
        }
        let (a, b) = (self.a, self.b);
        let d = (b - a).try_normalize()?;
        // Inward distance from the line of g's edge i (g counter-clockwise).
        let depth = |i: usize, p: DVec2| {
            let (u, v) = (g[i], g[(i + 1) % n]);
            let len = u.distance(v);
            if len == 0.0 {
                f64::NEG_INFINITY
            } else {
                (v - u).perp_dot(p - u) / len
            }
        };
        let m = TAB_FACE_MARGIN_MM;
        let top = 2.0 * m;
        let mut low = tab.to_vec();
        for i in 0..n {
            low = keep(&low, |p| depth(i, p));
        }
        low = keep(&low, |p| top - depth(self.glued, p));
        low = keep(&low, |p| (p - a).dot(d));
        low = keep(&low, |p| (b - p).dot(d));
        let mut high = tab.to_vec();
        for i in 0..n {
            high = keep(&high, |p| depth(i, p) - m);
        }
        high = keep(&high, |p| depth(self.glued, p) - top);
        let part = |p: &Vec<DVec2>| p.len() >= 3;
        if !self
            .under
            .iter()
            .all(|t| is_convex(t) && [&low, &high].iter().all(|p| !part(p) || separated(p, t)))
        {
            return None;
        }
        if !part(&high) {
            return Some(low);
        }
        if !part(&low) {
            return None;
        }
        // The edge of each part lying on the strip's top: counter-clockwise, the lower part
        // runs it from a towards b, the upper part back.
        let on_top = |p: &[DVec2]| {
            let k = p.len();
            (0..k)
                .filter(|&i| {
                    [p[i], p[(i + 1) % k]]
                        .iter()
                        .all(|&q| (depth(self.glued, q) - top).abs() <= SAFE_MM)
                })
                .max_by(|&i, &j| {
                    let len = |i: usize| p[i].distance(p[(i + 1) % k]);
                    len(i).total_cmp(&len(j))
                })
        };
        let (i, j) = (on_top(&low)?, on_top(&high)?);
        let (kl, kh) = (low.len(), high.len());
        if (low[(i + 1) % kl] - low[i]).dot(d) < 0.0 || (high[(j + 1) % kh] - high[j]).dot(d) > 0.0
        {
            return None;
        }
        // The lower part from the end of its top edge round to its start, then the upper part
        // from the end of its bottom edge round to its start.
        let mut out: Vec<DVec2> = (1..=kl).map(|s| low[(i + s) % kl]).collect();
        out.extend((1..=kh).map(|s| high[(j + s) % kh]));
        Some(out)
    }

    /// `tab` (counter-clockwise, its base on the edge) cut to the region: the piece standing on
    /// the edge with the largest area, counter-clockwise, points on the edge's line put exactly
    /// on it. `None` when nothing of at least `min_base` mm of base is left.
    pub fn clip(&self, tab: &[DVec2], min_base: f64) -> Option<Vec<DVec2>> {
        let shapes = match self.clip_convex(tab) {
            Some(poly) => vec![vec![ring(&poly)]],
            None => self.clip_booleans(tab)?,
        };
        self.pick(shapes, min_base)
    }

    /// `tab` cut to the region by boolean operations (any face, any tabs under it).
    fn clip_booleans(&self, tab: &[DVec2]) -> Option<Shapes> {
        let contours = self.contours();
        if contours.is_empty() {
            return None;
        }
        Some(op(&[ring(tab)], contours, OverlayRule::Intersect))
    }

    /// Of the pieces a tab was cut into, the one standing on the edge with the largest area,
    /// counter-clockwise, points on the edge's line put exactly on it; `None` when nothing of
    /// at least `min_base` mm of base is left.
    fn pick(&self, shapes: Shapes, min_base: f64) -> Option<Vec<DVec2>> {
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

/// Tolerance (mm) of [`GlueRegion::clip_convex`]'s tests (a point on the strip's top, tabs
/// touching): far above the rounding of a net's coordinates (about 1e-13 mm), below the
/// general path's own rounding grid (about 1e-7 mm), far below anything a cutter shows.
pub const SAFE_MM: f64 = 1e-9;

/// The part of the convex polygon where the affine function `f` is at least 0.
fn keep(poly: &[DVec2], f: impl Fn(DVec2) -> f64) -> Vec<DVec2> {
    let k = poly.len();
    let mut out = Vec::with_capacity(k + 1);
    for i in 0..k {
        let (p, q) = (poly[i], poly[(i + 1) % k]);
        let (fp, fq) = (f(p), f(q));
        if fp >= 0.0 {
            out.push(p);
        }
        if (fp >= 0.0) != (fq >= 0.0) {
            out.push(p.lerp(q, fp / (fp - fq)));
        }
    }
    out
}

/// True when two convex polygons (counter-clockwise) share no interior: some edge line of
/// one has the whole other polygon on its outer side, touching it or reaching at most
/// [`SAFE_MM`] across (below the exact path's own rounding grid of about 1e-7 mm).
fn separated(p: &[DVec2], q: &[DVec2]) -> bool {
    // An edge line of `a` separates when `a` lies on its inner side and `b` on its outer side
    // (both checked: the direction of a very short edge is rounding noise).
    let outside = |a: &[DVec2], b: &[DVec2]| {
        (0..a.len()).any(|i| {
            let (u, v) = (a[i], a[(i + 1) % a.len()]);
            let len = u.distance(v);
            let side = |x: DVec2| (v - u).perp_dot(x - u) / len;
            len > SAFE_MM
                && a.iter().all(|&x| side(x) >= -SAFE_MM)
                && b.iter().all(|&x| side(x) <= SAFE_MM)
        })
    };
    outside(p, q) || outside(q, p)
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

    fn ring_distance(p: DVec2, poly: &[DVec2]) -> f64 {
        (0..poly.len())
            .map(|i| {
                let (u, v) = (poly[i], poly[(i + 1) % poly.len()]);
                let t = ((p - u).dot(v - u) / (v - u).length_squared()).clamp(0.0, 1.0);
                p.distance(u + (v - u) * t)
            })
            .fold(f64::INFINITY, f64::min)
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]
        /// The half-plane path gives the boolean path's tab: the same outline to 1e-4 mm and
        /// the same area to 2e-5 mm times the perimeter (i_overlay's offset is exact to about
        /// 1e-5 mm), on convex partner faces (triangles and quads, sharp and
        /// blunt corners, any placement), every tab width and base, with and without a tab
        /// already glued under the face.
        #[test]
        fn convex_path_equals_booleans(
            len in 2.0f64..40.0,
            apex in (-10.0f64..50.0, 0.3f64..30.0),
            quad in proptest::option::of(0.1f64..0.9),
            place in (-50.0f64..50.0, -50.0f64..50.0, 0.0f64..std::f64::consts::TAU),
            width in 0usize..7,
            base in 0usize..8,
            under in proptest::option::of(0usize..4),
        ) {
            let (pa, pb) = (DVec2::ZERO, DVec2::new(len, 0.0));
            let apex = DVec2::new(apex.0, apex.1);
            let mut partner = vec![pa, pb, apex];
            if let Some(t) = quad {
                // A fourth corner beyond the edge apex -> pa, keeping the quad convex.
                let m = apex.lerp(pa, t);
                let out = DVec2::new(-(apex - pa).y, (apex - pa).x).normalize() * -0.2;
                let q = m + out * (apex - pa).length();
                let cand = vec![pa, pb, apex, q];
                if is_convex(&cand) {
                    partner = cand;
                }
            }
            let a = DVec2::new(place.0, place.1);
            let b = a + DVec2::from_angle(place.2) * len;
            let under: Vec<Vec<DVec2>> = under
                .and_then(|k| super::super::tab_polygon(apex, pb, 5.0 * super::super::SHRINK[k]))
                .into_iter()
                .collect();
            let r = GlueRegion::new(a, b, pa, pb, &partner, &under);
            let (s0, s1) = super::super::BASES[base];
            let Some(tab) =
                super::super::tab_polygon(a.lerp(b, s0), a.lerp(b, s1), 5.0 * super::super::SHRINK[width])
            else {
                return Ok(());
            };
            let fast = r.clip_convex(&tab);
            if under.is_empty() {
                proptest::prop_assert!(fast.is_some(), "convex face, no tabs under: the fast path");
            }
            let Some(fast) = fast else { return Ok(()) };
            let exact = r.clip_booleans(&tab).and_then(|s| r.pick(s, 1.0));
            let fast = r.pick(vec![vec![ring(&fast)]], 1.0);
            match (fast, exact) {
                (None, None) => {}
                (Some(f), Some(e)) => {
                    let (af, ae) = (signed_area2(&f) / 2.0, signed_area2(&e) / 2.0);
                    let perimeter: f64 =
                        (0..e.len()).map(|i| e[i].distance(e[(i + 1) % e.len()])).sum();
                    let tol = 2e-5 * perimeter;
                    proptest::prop_assert!((af - ae).abs() <= tol, "areas {af} {ae}");
                    for p in &f {
                        proptest::prop_assert!(ring_distance(*p, &e) <= 1e-4, "{p} off {e:?}");
                    }
                    for p in &e {
                        proptest::prop_assert!(ring_distance(*p, &f) <= 1e-4, "{p} off {f:?}");
                    }
                }
                (f, e) => proptest::prop_assert!(false, "fast {f:?} exact {e:?}"),
            }
        }
    }
}
