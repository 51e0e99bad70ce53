//! Notches the beam cannot enter: [`filled`].
//!
//! After compensation every point of the original outline is about kerf/2 from the beam path
//! (a little more at inner corners, where the round beam leaves a fillet). A vertex more than a
//! whole kerf from every cut (the compensated rings and the slits) sits in a slot narrower than
//! the beam or at the bottom of a V sharper than 60 degrees: the beam passed over it and its
//! material stays on the part. Those vertices are counted and the deepest is reported.
//!
//! The search uses a uniform grid of the cut segments (cell at least the search radius; every
//! segment registered in the cells of points sampled along it at half a cell), so it is linear
//! in the outline's size.

use super::Outline;
use super::point_segment_distance;
use glam::DVec2;
use std::collections::HashMap;

/// Extra distance (mm) beyond one kerf before a vertex counts as passed over: absorbs the
/// integer grid of the offset (far finer) and nothing else.
pub const NOTCH_TOL_MM: f64 = 1e-6;
/// Most grid cells a cut's samples may fill; past this the cells grow instead.
const MAX_CELLS: f64 = 200_000.0;

/// See [`super::FilledNotches`]. `outer` is the original outer ring, `cut` the compensated
/// outline, `slits` the extra cut lines.
pub fn filled(
    outer: &[DVec2],
    cut: &Outline,
    slits: &[(DVec2, DVec2)],
    kerf_mm: f64,
) -> Option<super::FilledNotches> {
    let mut segs: Vec<(DVec2, DVec2)> = slits.to_vec();
    for r in cut.rings() {
        let n = r.len();
        segs.extend((0..n).map(|i| (r[i], r[(i + 1) % n])));
    }
    if segs.is_empty() || outer.is_empty() {
        return None;
    }
    let reach = kerf_mm + NOTCH_TOL_MM;
    let total: f64 = segs.iter().map(|(a, b)| a.distance(*b)).sum();
    let cell = (reach * 1.01).max(total / MAX_CELLS);
    let key = |p: DVec2| ((p.x / cell).floor() as i64, (p.y / cell).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (k, &(a, b)) in segs.iter().enumerate() {
        let steps = (a.distance(b) / (0.5 * cell)).ceil().max(1.0) as usize;
        for s in 0..=steps {
            let cells = grid
                .entry(key(a.lerp(b, s as f64 / steps as f64)))
                .or_default();
            if cells.last() != Some(&k) {
                cells.push(k);
            }
        }
    }
    let near = |p: DVec2| -> f64 {
        let (cx, cy) = key(p);
        let mut best = f64::INFINITY;
        for dx in -2..=2 {
            for dy in -2..=2 {
                for &k in grid.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    best = best.min(point_segment_distance(p, segs[k].0, segs[k].1));
                }
            }
        }
        best
    };
    let mut count = 0;
    let mut deepest: Option<(f64, DVec2)> = None;
    for &p in outer {
        if near(p) > reach {
            count += 1;
            // Its true distance (beyond the grid's reach): measured for the first few only.
            if count <= 1000 {
                let d = segs
                    .iter()
                    .map(|&(a, b)| point_segment_distance(p, a, b))
                    .fold(f64::INFINITY, f64::min);
                if deepest.is_none_or(|(best, _)| d > best) {
                    deepest = Some((d, p));
                }
            }
        }
    }
    let (d, at) = deepest?;
    Some(super::FilledNotches {
        vertices: count,
        at,
        depth_mm: d - 0.5 * kerf_mm,
    })
}
