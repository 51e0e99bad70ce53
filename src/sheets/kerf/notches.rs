//! Notches the beam cannot enter: [`filled`].
//!
//! After compensation every point of the original outline is about kerf/2 from the beam path
//! (a little more at inner corners, where the round beam leaves a fillet). A vertex more than a
//! whole kerf from every cut (the compensated rings and the slits) sits in a slot narrower than
//! the beam or at the bottom of a V sharper than 60 degrees: the beam passes over it. In a net
//! such a V is typically the cut seam between two faces that meet at a vertex with a small
//! angle defect; left alone the two faces would stay joined near the vertex. So each run of
//! such vertices gets a *slit*: a single beam pass from its deepest vertex to the nearest point
//! of the beam path, when that segment stays in the notch (crosses no edge of the part). It
//! parts the faces and takes at most kerf/2 from each side where the notch is narrower than
//! the kerf.
//!
//! The search uses a uniform grid of the cut segments (cell at least the search radius; every
//! segment registered in the cells of points sampled along it at half a cell), so it is linear
//! in the outline's size.

use super::Outline;
use glam::DVec2;
use std::collections::HashMap;

/// Extra distance (mm) beyond one kerf before a vertex counts as passed over: absorbs the
/// integer grid of the offset (far finer) and nothing else.
pub const NOTCH_TOL_MM: f64 = 1e-6;
/// Most grid cells a cut's samples may fill; past this the cells grow instead.
const MAX_CELLS: f64 = 200_000.0;
/// Most notches given a slit (each costs a pass over the outline).
const MAX_NOTCH_SLITS: usize = 5_000;

/// Cut segments in a uniform grid.
struct Grid {
    segs: Vec<(DVec2, DVec2)>,
    cell: f64,
    cells: HashMap<(i64, i64), Vec<usize>>,
}

impl Grid {
    fn new(segs: Vec<(DVec2, DVec2)>, min_cell: f64) -> Self {
        let total: f64 = segs.iter().map(|(a, b)| a.distance(*b)).sum();
        let cell = min_cell.max(total / MAX_CELLS);
        let mut g = Self {
            segs,
            cell,
            cells: HashMap::new(),
        };
        for k in 0..g.segs.len() {
            let (a, b) = g.segs[k];
            let steps = (a.distance(b) / (0.5 * cell)).ceil().max(1.0) as usize;
            for s in 0..=steps {
                let list = g
                    .cells
                    .entry(g.key(a.lerp(b, s as f64 / steps as f64)))
                    .or_default();
                if list.last() != Some(&k) {
                    list.push(k);
                }
            }
        }
        g
    }

    fn key(&self, p: DVec2) -> (i64, i64) {
        (
            (p.x / self.cell).floor() as i64,
            (p.y / self.cell).floor() as i64,
        )
    }

    /// The nearest segment within `rings` cells of `p`'s cell: (distance, closest point).
    fn nearest_within(&self, p: DVec2, rings: i64) -> Option<(f64, DVec2)> {
        let (cx, cy) = self.key(p);
        let mut best: Option<(f64, DVec2)> = None;
        for dx in -rings..=rings {
            for dy in -rings..=rings {
                for &k in self.cells.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    let (a, b) = self.segs[k];
                    let q = closest(p, a, b);
                    let d = p.distance(q);
                    if best.is_none_or(|(bd, _)| d < bd) {
                        best = Some((d, q));
                    }
                }
            }
        }
        best
    }

    /// The nearest segment anywhere: rings of cells grow until the answer is certain.
    fn nearest(&self, p: DVec2) -> Option<(f64, DVec2)> {
        let mut rings = 2;
        loop {
            if let Some((d, q)) = self.nearest_within(p, rings)
                && d <= (rings - 1) as f64 * self.cell
            {
                return Some((d, q));
            }
            if rings > 64 {
                return self
                    .segs
                    .iter()
                    .map(|&(a, b)| {
                        let q = closest(p, a, b);
                        (p.distance(q), q)
                    })
                    .min_by(|x, y| x.0.total_cmp(&y.0));
            }
            rings *= 2;
        }
    }
}

fn closest(p: DVec2, a: DVec2, b: DVec2) -> DVec2 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 {
        ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    a + t * d
}

/// Segments `p`-`q` and `a`-`b` cross or touch.
pub(super) fn crosses(p: DVec2, q: DVec2, a: DVec2, b: DVec2) -> bool {
    let side = |u: DVec2, v: DVec2, w: DVec2| (v - u).perp_dot(w - u);
    let (d1, d2) = (side(a, b, p), side(a, b, q));
    let (d3, d4) = (side(p, q, a), side(p, q, b));
    if crosses_strictly(p, q, a, b) {
        return true;
    }
    let on = |u: DVec2, v: DVec2, w: DVec2, d: f64| {
        d == 0.0 && w.cmpge(u.min(v)).all() && w.cmple(u.max(v)).all()
    };
    on(a, b, p, d1) || on(a, b, q, d2) || on(p, q, a, d3) || on(p, q, b, d4)
}

/// Segments `p`-`q` and `a`-`b` cross at a point inside both (touching does not count).
pub(super) fn crosses_strictly(p: DVec2, q: DVec2, a: DVec2, b: DVec2) -> bool {
    let side = |u: DVec2, v: DVec2, w: DVec2| (v - u).perp_dot(w - u);
    side(a, b, p) * side(a, b, q) < 0.0 && side(p, q, a) * side(p, q, b) < 0.0
}

/// See [`super::FilledNotches`]. `original` is the outline before compensation, `cut` the
/// compensated one, `slits` the extra cut lines already made.
pub fn filled(
    original: &Outline,
    cut: &Outline,
    slits: &[(DVec2, DVec2)],
    kerf_mm: f64,
) -> Option<super::FilledNotches> {
    let outer = &original.outer;
    let mut segs: Vec<(DVec2, DVec2)> = slits.to_vec();
    for r in cut.rings() {
        let n = r.len();
        segs.extend((0..n).map(|i| (r[i], r[(i + 1) % n])));
    }
    let n = outer.len();
    if segs.is_empty() || n < 3 {
        return None;
    }
    let reach = kerf_mm + NOTCH_TOL_MM;
    let grid = Grid::new(segs, reach * 1.01);
    let passed: Vec<bool> = outer
        .iter()
        .map(|&p| grid.nearest_within(p, 2).is_none_or(|(d, _)| d > reach))
        .collect();
    let count = passed.iter().filter(|&&x| x).count();
    if count == 0 {
        return None;
    }
    // Runs of passed-over vertices along the ring (a run may wrap around the start).
    let start = (0..n).find(|&i| !passed[i]).unwrap_or(0);
    let mut runs: Vec<Vec<usize>> = Vec::new();
    let mut current: Vec<usize> = Vec::new();
    for k in 1..=n {
        let i = (start + k) % n;
        if passed[i] {
            current.push(i);
        } else if !current.is_empty() {
            runs.push(std::mem::take(&mut current));
        }
    }
    if !current.is_empty() {
        runs.push(current);
    }
    // The part's own edges, for the clearance of notch slits.
    let edges = Grid::new(
        original
            .rings()
            .flat_map(|r| {
                let m = r.len();
                (0..m).map(move |i| (r[i], r[(i + 1) % m]))
            })
            .collect(),
        reach * 1.01,
    );
    let mut first: Option<DVec2> = None;
    let mut open_depth: f64 = 0.0;
    let mut notch_slits = Vec::new();
    for run in runs.iter().take(MAX_NOTCH_SLITS) {
        let Some((d, i, q)) = run
            .iter()
            .filter_map(|&i| grid.nearest(outer[i]).map(|(d, q)| (d, i, q)))
            .max_by(|a, b| a.0.total_cmp(&b.0))
        else {
            continue;
        };
        let p = outer[i];
        first.get_or_insert(p);
        // The slit may touch the part only at its start (the notch's bottom). Any edge that
        // crosses it is registered within two cells of a point sampled along it.
        let (prev, next) = (outer[(i + n - 1) % n], outer[(i + 1) % n]);
        let mut seen = std::collections::HashSet::new();
        let steps = (d / (0.5 * edges.cell)).ceil().max(1.0) as usize;
        let clear = (0..=steps).all(|s| {
            let (cx, cy) = edges.key(p.lerp(q, s as f64 / steps as f64));
            (-2..=2).all(|dx| {
                (-2..=2).all(|dy| {
                    if !seen.insert((cx + dx, cy + dy)) {
                        return true;
                    }
                    edges
                        .cells
                        .get(&(cx + dx, cy + dy))
                        .into_iter()
                        .flatten()
                        .all(|&k| {
                            let (a, b) = edges.segs[k];
                            let at_start = (a == p && (b == prev || b == next))
                                || (b == p && (a == prev || a == next));
                            at_start || !crosses(p, q, a, b)
                        })
                })
            })
        });
        if clear {
            notch_slits.push((p, q));
        } else {
            open_depth = open_depth.max(d - 0.5 * kerf_mm);
        }
    }
    Some(super::FilledNotches {
        vertices: count,
        notches: runs.len(),
        at: first?,
        depth_mm: open_depth,
        slits: notch_slits,
    })
}
