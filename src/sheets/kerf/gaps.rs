//! Slits through closed gaps (see [`super::ClosedGap`]): the shortest segment from a closed
//! gap's hole to the outer ring that stays out of the part's material.

use super::Outline;
use glam::DVec2;

/// The part's material around one closed gap, for fast queries: the segments of every ring
/// that cross the gap's horizontal band (enough for an exact even-odd parity test of points in
/// the band) and those near its box (enough for the distance test of points in the box).
struct Local {
    band: Vec<(DVec2, DVec2)>,
    near: Vec<(DVec2, DVec2)>,
}

impl Local {
    fn new(o: &Outline, lo: DVec2, hi: DVec2, depth: f64) -> Self {
        let (mut band, mut near) = (Vec::new(), Vec::new());
        for r in o.rings() {
            let n = r.len();
            for i in 0..n {
                let (a, b) = (r[i], r[(i + 1) % n]);
                if a.y.max(b.y) >= lo.y && a.y.min(b.y) <= hi.y {
                    band.push((a, b));
                }
                let (slo, shi) = (a.min(b), a.max(b));
                if shi.cmpge(lo - depth).all() && slo.cmple(hi + depth).all() {
                    near.push((a, b));
                }
            }
        }
        Self { band, near }
    }

    /// True when `p` (inside the box) lies inside the material, deeper than `depth` from its
    /// boundary.
    fn in_material(&self, p: DVec2, depth: f64) -> bool {
        let mut inside = false;
        for &(a, b) in &self.band {
            if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
                inside = !inside;
            }
        }
        inside
            && self
                .near
                .iter()
                .all(|&(a, b)| super::point_segment_distance(p, a, b) > depth)
    }
}

/// The closest point to `p` on a closed ring.
fn closest_on_ring(p: DVec2, ring: &[DVec2]) -> DVec2 {
    let n = ring.len();
    let mut best = (f64::INFINITY, p);
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let d = b - a;
        let t = if d.length_squared() > 0.0 {
            ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = a + t * d;
        if p.distance(q) < best.0 {
            best = (p.distance(q), q);
        }
    }
    best.1
}

/// Samples along a slit candidate that must all lie outside the material.
const SLIT_SAMPLES: usize = 15;
/// Spacing (mm) of the points along a closed gap's hole tried as slit ends: finer than any
/// gap that matters (a gap is narrower than the kerf, at least 0.08 mm for paper).
pub const SLIT_STEP_MM: f64 = 0.01;
/// Most points tried along one hole (the spacing grows on long holes).
const MAX_SLIT_STARTS: usize = 20_000;
/// Most slit candidates tested for the second, corner-clipping clearance (shortest first).
const MAX_SLIT_CANDIDATES: usize = 256;

/// The vertices of a ring and points between them about `step` apart.
fn ring_samples(ring: &[DVec2], step: f64) -> Vec<DVec2> {
    let n = ring.len();
    let mut out = Vec::new();
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let k = (a.distance(b) / step).ceil().max(1.0) as usize;
        out.extend((0..k).map(|j| a.lerp(b, j as f64 / k as f64)));
    }
    out
}

/// The shortest segment from a closed gap's hole to the outer ring that stays out of the
/// part's material (`original`) but for the kerf/2 the beam burns anyway (where flaps touch,
/// the slit clips a corner by up to that much), if any.
pub(super) fn gap_slit(
    hole: &[DVec2],
    outer: &[DVec2],
    original: &Outline,
    kerf_mm: f64,
) -> Option<(DVec2, DVec2)> {
    let n = hole.len();
    let perimeter: f64 = (0..n).map(|i| hole[i].distance(hole[(i + 1) % n])).sum();
    let step = SLIT_STEP_MM.max(perimeter / MAX_SLIT_STARTS as f64);
    // Only the part of the outer ring near the hole can end a short slit.
    let (hlo, hhi) = hole.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let margin = 4.0 * (hhi - hlo).length() + 2.0 * kerf_mm + 1.0;
    let near_outer: Vec<DVec2> = {
        let m = outer.len();
        let close = |q: DVec2| q.cmpge(hlo - margin).all() && q.cmple(hhi + margin).all();
        let keep: Vec<DVec2> = (0..m)
            .filter(|&i| close(outer[i]) || close(outer[(i + 1) % m]))
            .flat_map(|i| [outer[i], outer[(i + 1) % m]])
            .collect();
        if keep.is_empty() {
            outer.to_vec()
        } else {
            keep
        }
    };
    let closest = |p: DVec2| {
        near_outer
            .chunks(2)
            .map(|s| {
                let (a, b) = (s[0], *s.get(1).unwrap_or(&s[0]));
                let d = b - a;
                let t = if d.length_squared() > 0.0 {
                    ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                a + t * d
            })
            .min_by(|x, y| p.distance(*x).total_cmp(&p.distance(*y)))
            .unwrap_or(p)
    };
    let mut cands: Vec<(f64, DVec2, DVec2)> = ring_samples(hole, step)
        .into_iter()
        .map(|p| (p, closest(p)))
        .chain(near_outer.iter().map(|&q| (closest_on_ring(q, hole), q)))
        .map(|(p, q)| (p.distance(q), p, q))
        .collect();
    cands.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (lo, hi) = cands.iter().fold((hlo, hhi), |(lo, hi), &(_, p, q)| {
        (lo.min(p).min(q), hi.max(p).max(q))
    });
    let local = Local::new(original, lo, hi, 0.5 * kerf_mm);
    // Clear of the material first: both ends lie outside it (on the grown rings), so a
    // segment that crosses none of its edges stays outside.
    if let Some(&(_, p, q)) = cands
        .iter()
        .find(|&&(_, p, q)| !local.near.iter().any(|&(a, b)| crosses(p, q, a, b)))
    {
        return Some((p, q));
    }
    // Else allowed to clip the material by the kerf/2 the beam burns anyway (shortest first).
    let depth = 0.5 * kerf_mm;
    cands
        .iter()
        .take(MAX_SLIT_CANDIDATES)
        .find_map(|&(_, p, q)| {
            let clear = (1..SLIT_SAMPLES).all(|k| {
                let t = k as f64 / SLIT_SAMPLES as f64;
                !local.in_material(p.lerp(q, t), depth)
            });
            clear.then_some((p, q))
        })
}

/// Segments `p`-`q` and `a`-`b` cross or touch.
fn crosses(p: DVec2, q: DVec2, a: DVec2, b: DVec2) -> bool {
    let side = |u: DVec2, v: DVec2, w: DVec2| (v - u).perp_dot(w - u);
    let (d1, d2) = (side(a, b, p), side(a, b, q));
    let (d3, d4) = (side(p, q, a), side(p, q, b));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    let on = |u: DVec2, v: DVec2, w: DVec2, d: f64| {
        d == 0.0 && w.cmpge(u.min(v)).all() && w.cmple(u.max(v)).all()
    };
    on(a, b, p, d1) || on(a, b, q, d2) || on(p, q, a, d3) || on(p, q, b, d4)
}
