//! Slits through closed gaps (see [`super::ClosedGap`]): the shortest segment from a closed
//! gap's hole to the outer ring that stays out of the part's material.

use super::{Outline, T_JUNCTION_MM, point_in_ring, point_ring_distance};
use glam::DVec2;

/// True when `p` lies inside the part's material, deeper than `depth` from its boundary.
fn in_material(p: DVec2, o: &Outline, depth: f64) -> bool {
    point_in_ring(p, &o.outer)
        && !o.holes.iter().any(|h| point_in_ring(p, h))
        && o.rings().all(|r| point_ring_distance(p, r) > depth)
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
    let mut cands: Vec<(f64, DVec2, DVec2)> = ring_samples(hole, step)
        .into_iter()
        .map(|p| (p, closest_on_ring(p, outer)))
        .chain(outer.iter().map(|&q| (closest_on_ring(q, hole), q)))
        .map(|(p, q)| (p.distance(q), p, q))
        .collect();
    cands.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Clear of the material first; else allowed to clip it by the kerf/2 the beam burns.
    [T_JUNCTION_MM, 0.5 * kerf_mm]
        .into_iter()
        .find_map(|depth| {
            cands.iter().find_map(|&(_, p, q)| {
                let clear = (1..SLIT_SAMPLES).all(|k| {
                    let t = k as f64 / SLIT_SAMPLES as f64;
                    !in_material(p.lerp(q, t), original, depth)
                });
                clear.then_some((p, q))
            })
        })
}
