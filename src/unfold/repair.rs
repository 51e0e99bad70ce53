//! Repair of the smallest pieces: a large-neighbourhood search over cut sets after the greedy
//! restarts.
//!
//! Each step picks one of the smallest pieces of the current net and some of the pieces next to
//! it (the *region*), keeps every other piece as it is and rebuilds the region: the greedy run
//! ([`super::greedy::run`]) takes first the folds of the kept pieces (which rebuild them
//! exactly: every intermediate layout is a part of an overlap-free one), then the region's edges
//! in a fresh random order (coplanar edges first), then every other edge in the base order, so
//! region faces may also join kept pieces. Steps run in parallel batches; the best step of a
//! batch replaces the current net when it has fewer pieces, or as many pieces that are less
//! even (a larger sum of squared piece sizes: small pieces shrink, which makes them easier to
//! dissolve later). The best net seen is returned. The number of steps is fixed
//! (one per [`RESTARTS_PER_REPAIR_STEP`] restarts of the budget), so the result does not depend on
//! the machine; only the time limit can stop it early.

use super::greedy::{Limits, Outcome, PARALLEL_FACES, edge_order, run};
use super::{Prepared, SplitMix, UnfoldOptions};
use rayon::prelude::*;

/// Restarts of the search budget (`--restarts`) per repair step: 8 steps at the default 16
/// restarts, half again the greedy's work (more steps find fewer pieces on some meshes, e.g.
/// spot_control_mesh 6 -> 4 pieces at 96 steps, but cost their time on every mesh).
pub const RESTARTS_PER_REPAIR_STEP: usize = 2;

/// Steps evaluated per batch (fixed, so results do not depend on the thread count).
const BATCH: usize = 4;

/// The target piece is drawn among this many of the smallest pieces.
const SMALLEST: usize = 4;

/// Piece of every face, and the pieces' faces (pieces in order of their lowest face).
pub fn pieces_of(prep: &Prepared, fold: &[bool]) -> (Vec<usize>, Vec<Vec<usize>>) {
    let nf = prep.mesh.faces.len();
    let mut piece = vec![usize::MAX; nf];
    let mut list = Vec::new();
    for root in 0..nf {
        if piece[root] != usize::MAX {
            continue;
        }
        let id = list.len();
        let mut faces = vec![root];
        piece[root] = id;
        let mut k = 0;
        while k < faces.len() {
            let f = faces[k];
            k += 1;
            for &e in &prep.topo.face_edges[f] {
                if !fold[e] {
                    continue;
                }
                if let Some(g) = prep.topo.opposite(e, f)
                    && piece[g] == usize::MAX
                {
                    piece[g] = id;
                    faces.push(g);
                }
            }
        }
        list.push(faces);
    }
    (piece, list)
}

fn sum_sq(prep: &Prepared, fold: &[bool]) -> usize {
    pieces_of(prep, fold)
        .1
        .iter()
        .map(|p| p.len() * p.len())
        .sum()
}

/// One repair step from `cur`: the order that rebuilds the region around a small piece.
fn step_order(prep: &Prepared, cur: &Outcome, base: &[usize], seed: u64, k: usize) -> Vec<usize> {
    let g = &prep.dual.graph;
    let mut rng = SplitMix::new(seed ^ (k as u64 + 1).wrapping_mul(0x9FB2_1C65_1E98_DF25));
    let (piece, list) = pieces_of(prep, &cur.fold);
    let mut by_size: Vec<usize> = (0..list.len()).collect();
    by_size.sort_by_key(|&p| (list[p].len(), list[p][0]));
    let target = by_size[(rng.next_u64() as usize) % SMALLEST.min(by_size.len())];
    // Neighbouring pieces across dual edges, each kept with probability 1/2 (at least one).
    let mut neighbours: Vec<usize> = Vec::new();
    for &f in &list[target] {
        for &e in &prep.topo.face_edges[f] {
            if prep.dual.of_edge[e].is_none() {
                continue;
            }
            if let Some(h) = prep.topo.opposite(e, f)
                && piece[h] != target
            {
                neighbours.push(piece[h]);
            }
        }
    }
    neighbours.sort_unstable();
    neighbours.dedup();
    let mut in_region = vec![false; list.len()];
    in_region[target] = true;
    let mut any = false;
    for &p in &neighbours {
        if rng.next_u64() & 1 == 0 {
            in_region[p] = true;
            any = true;
        }
    }
    if !any && let Some(&p) = neighbours.first() {
        in_region[p] = true;
    }
    let region = |f: usize| in_region[piece[f]];
    let mut order: Vec<usize> = Vec::with_capacity(g.edge_count());
    let mut used = vec![false; g.edge_count()];
    // 1. The kept pieces' folds.
    for (i, d) in g.edge_weights().enumerate() {
        if cur.fold[d.edge] {
            let (a, b) = g
                .edge_endpoints(petgraph::graph::EdgeIndex::new(i))
                .expect("edge");
            if !region(g[a]) && !region(g[b]) {
                order.push(i);
                used[i] = true;
            }
        }
    }
    // 2. The region's edges, in a random order (coplanar neighbours first).
    let mut mine: Vec<(f64, usize)> = g
        .edge_indices()
        .filter(|&i| {
            let (a, b) = g.edge_endpoints(i).expect("edge");
            !used[i.index()] && (region(g[a]) || region(g[b]))
        })
        .map(|i| {
            let d = &g[i];
            let flat = d.fold_angle.abs() < super::coplanar::COPLANAR_DEG.to_radians();
            let x = if flat { -1.0 } else { 0.0 }
                + 0.5 * rng.next_f64()
                + 0.5 * d.fold_angle.abs() / std::f64::consts::PI;
            (x, i.index())
        })
        .collect();
    mine.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    for (_, i) in mine {
        order.push(i);
        used[i] = true;
    }
    // 3. Everything else, in the base order.
    order.extend(base.iter().copied().filter(|&i| !used[i]));
    order
}

/// The repair phase (see the module documentation), from the best restart `best`.
pub fn repair(
    prep: &Prepared,
    opts: &UnfoldOptions,
    limits: &Limits,
    best: Outcome,
    defects: &[f64],
    lower: usize,
) -> Outcome {
    let steps = opts.restarts.max(1).div_ceil(RESTARTS_PER_REPAIR_STEP);
    let base = edge_order(prep, 0, opts.seed);
    let mut cur = best.clone();
    let mut cur_sq = sum_sq(prep, &cur.fold);
    let mut best = best;
    let mut k = 0;
    while k < steps {
        if best.pieces <= lower {
            break;
        }
        if limits.expired() {
            best.timed_out = true;
            break;
        }
        let end = (k + BATCH).min(steps);
        let one = |j: usize| {
            let order = step_order(prep, &cur, &base, opts.seed, j);
            let mut o = run(prep, &order, best.restart, limits);
            super::greedy::finish(prep, &mut o, defects);
            let sq = sum_sq(prep, &o.fold);
            (o, sq)
        };
        let batch: Vec<(Outcome, usize)> = if prep.mesh.faces.len() < PARALLEL_FACES {
            (k..end).map(one).collect()
        } else {
            (k..end).into_par_iter().map(one).collect()
        };
        for (o, sq) in batch {
            if o.timed_out {
                best.timed_out = true;
                continue;
            }
            if o.better_than(&best) {
                best = o.clone();
            }
            if (o.pieces, std::cmp::Reverse(sq)) < (cur.pieces, std::cmp::Reverse(cur_sq)) {
                cur = o;
                cur_sq = sq;
            }
        }
        k = end;
    }
    best
}
