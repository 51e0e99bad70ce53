//! The general search for any mesh: islands (connected groups of placed faces) are merged
//! across dual edges in weighted order, Kruskal style, whenever the merged layout stays free of
//! overlaps and the saddle cut rule still holds; then leftover islands are retried until no
//! merge succeeds. Restarts with other weightings (steepest-edge directions, flatness and
//! length, random perturbation) run in parallel; the best fold set wins (fewest pieces, then
//! fewest tab-less tight vertices, then shortest cut length). Deterministic for a given seed and restart count.

use super::geom2::Rigid;
use super::overlap::{Grid, OVERLAP_EPS_MM};
use super::{Prepared, SplitMix, UnfoldOptions};
use glam::{DVec2, DVec3};
use rayon::prelude::*;

/// Restarts evaluated per batch; the search stops after a batch that reaches the lower bound
/// (one piece per connected component). Fixed, so results do not depend on the thread count.
const BATCH: usize = 4;

/// Meshes with fewer faces than this run their restarts on one thread.
const PARALLEL_FACES: usize = 200;

/// The outcome of one search run.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Fold flag per mesh edge.
    pub fold: Vec<bool>,
    /// Number of pieces.
    pub pieces: usize,
    /// Total length of cut edges (mesh units).
    pub cut_length: f64,
    /// Vertices left with one cut edge and a small angle defect, where no glue tab fits
    /// ([`super::tile_net::tight_leaves`]).
    pub tight: usize,
    /// Index of the restart that produced it.
    pub restart: usize,
}

/// Runs the general search with the options' seed and restart budget.
pub fn search(prep: &Prepared, opts: &UnfoldOptions) -> Outcome {
    let lower = components(prep);
    let defects = prep.mesh.angle_defects();
    let restarts = opts.restarts.max(1);
    let mut best: Option<Outcome> = None;
    let mut start = 0;
    while start < restarts {
        let end = (start + BATCH).min(restarts);
        let one = |r: usize| {
            let order = edge_order(prep, r, opts.seed);
            let mut o = run(prep, &order, r);
            o.tight = super::tile_net::tight_leaves(prep, &o.fold, &defects);
            o
        };
        // Threads cost more than they save on small meshes; the result is the same either way.
        let batch: Vec<Outcome> = if prep.mesh.faces.len() < PARALLEL_FACES {
            (start..end).map(one).collect()
        } else {
            (start..end).into_par_iter().map(one).collect()
        };
        for o in batch {
            let better = match &best {
                None => true,
                Some(b) => (o.pieces, o.tight, o.cut_length) < (b.pieces, b.tight, b.cut_length),
            };
            if better {
                best = Some(o);
            }
        }
        if best.as_ref().is_some_and(|b| b.pieces <= lower) {
            break;
        }
        start = end;
    }
    best.expect("at least one restart")
}

/// Number of connected components of the dual graph (a lower bound on the piece count).
pub fn components(prep: &Prepared) -> usize {
    petgraph::algo::connected_components(&prep.dual.graph)
}

/// Dual edge indices in the order restart `r` tries them.
fn edge_order(prep: &Prepared, r: usize, seed: u64) -> Vec<usize> {
    let g = &prep.dual.graph;
    let mut rng = SplitMix::new(seed ^ (r as u64).wrapping_mul(0xA24B_AED4_963E_E407));
    let max_len = g
        .edge_weights()
        .map(|d| d.length)
        .fold(f64::MIN_POSITIVE, f64::max);
    let steep = if r == 0 {
        None
    } else {
        // A random direction on the sphere.
        let z = 2.0 * rng.next_f64() - 1.0;
        let t = std::f64::consts::TAU * rng.next_f64();
        let s = (1.0 - z * z).sqrt();
        Some(steepest_cuts(prep, DVec3::new(s * t.cos(), s * t.sin(), z)))
    };
    let noise = if r <= 1 { 0.0 } else { 0.25 };
    let mut w: Vec<(f64, usize)> = g
        .edge_indices()
        .map(|i| {
            let d = &g[i];
            let mut x = d.fold_angle.abs() / std::f64::consts::PI - 0.5 * d.length / max_len;
            if let Some(cut) = &steep
                && cut[d.edge]
            {
                x += 1.0;
            }
            x += noise * rng.next_f64();
            (x, i.index())
        })
        .collect();
    w.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    w.into_iter().map(|(_, i)| i).collect()
}

/// Steepest-edge cut set for direction c: every vertex but the highest cuts its steepest
/// upward edge. Indexed by mesh edge id.
fn steepest_cuts(prep: &Prepared, c: DVec3) -> Vec<bool> {
    let pos = &prep.mesh.positions;
    let mut best: Vec<(f64, usize)> = vec![(0.0, usize::MAX); pos.len()];
    for (id, e) in prep.topo.edges.iter().enumerate() {
        let (a, b) = (e.v[0], e.v[1]);
        let d = pos[b] - pos[a];
        let len = d.length();
        if len == 0.0 {
            continue;
        }
        let s = d.dot(c) / len;
        // Upward from a is +s, upward from b is -s.
        if s > best[a].0 {
            best[a] = (s, id);
        }
        if -s > best[b].0 {
            best[b] = (-s, id);
        }
    }
    let mut cut = vec![false; prep.topo.edges.len()];
    for (_, id) in best {
        if id != usize::MAX {
            cut[id] = true;
        }
    }
    cut
}

struct Island {
    faces: Vec<usize>,
    grid: Grid,
}

/// One greedy run over the given order of dual edges.
fn run(prep: &Prepared, order: &[usize], restart: usize) -> Outcome {
    let mesh = prep.mesh;
    let nf = mesh.faces.len();
    let cell = 2.0 * prep.typical_edge;
    let mut placed: Vec<Vec<DVec2>> = prep.local.clone();
    let mut island_of: Vec<usize> = (0..nf).collect();
    let mut islands: Vec<Island> = (0..nf)
        .map(|f| {
            let mut grid = Grid::new(cell, OVERLAP_EPS_MM);
            for t in prep.face_tris(f, &placed[f]) {
                grid.insert(f, t);
            }
            Island {
                faces: vec![f],
                grid,
            }
        })
        .collect();
    let mut fold = vec![false; prep.topo.edges.len()];
    let mut degree = vec![0usize; mesh.positions.len()];
    for e in &prep.topo.edges {
        degree[e.v[0]] += 1;
        degree[e.v[1]] += 1;
    }
    let mut folds_at = vec![0usize; mesh.positions.len()];
    let g = &prep.dual.graph;

    for _pass in 0..4 {
        let mut progress = false;
        for &di in order {
            let de = petgraph::graph::EdgeIndex::new(di);
            let d = &g[de];
            let e = d.edge;
            if fold[e] {
                continue;
            }
            let (na, nb) = g.edge_endpoints(de).expect("edge exists");
            let (fa, fb) = (g[na], g[nb]);
            let (ia, ib) = (island_of[fa], island_of[fb]);
            if ia == ib {
                continue;
            }
            let [u, v] = prep.topo.edges[e].v;
            let ok_rule = |x: usize| degree[x] - folds_at[x] > prep.required_cuts[x];
            if !(ok_rule(u) && ok_rule(v)) {
                continue;
            }
            // Move the smaller island onto the larger.
            let (big_f, small_f, big, small) = if islands[ia].faces.len() >= islands[ib].faces.len()
            {
                (fa, fb, ia, ib)
            } else {
                (fb, fa, ib, ia)
            };
            let pu = placed[big_f][prep.corner_of(big_f, u)];
            let pv = placed[big_f][prep.corner_of(big_f, v)];
            let su = placed[small_f][prep.corner_of(small_f, u)];
            let sv = placed[small_f][prep.corner_of(small_f, v)];
            let t = Rigid::mapping(su, sv, pu, pv);
            let moved: Vec<(usize, Vec<DVec2>)> = islands[small]
                .faces
                .iter()
                .map(|&h| (h, placed[h].iter().map(|&p| t.apply(p)).collect()))
                .collect();
            let clash = moved.iter().any(|(h, poly)| {
                prep.face_tris(*h, poly)
                    .into_iter()
                    .any(|tri| islands[big].grid.first_overlap(tri, |_| false).is_some())
            });
            if clash {
                continue;
            }
            // Commit.
            let small_island = std::mem::replace(
                &mut islands[small],
                Island {
                    faces: Vec::new(),
                    grid: Grid::new(cell, OVERLAP_EPS_MM),
                },
            );
            for (h, mut poly) in moved {
                if h == small_f {
                    poly[prep.corner_of(h, u)] = pu;
                    poly[prep.corner_of(h, v)] = pv;
                }
                for tri in prep.face_tris(h, &poly) {
                    islands[big].grid.insert(h, tri);
                }
                placed[h] = poly;
                island_of[h] = big;
            }
            islands[big].faces.extend(small_island.faces);
            fold[e] = true;
            folds_at[u] += 1;
            folds_at[v] += 1;
            progress = true;
        }
        if !progress {
            break;
        }
    }
    let pieces = islands.iter().filter(|i| !i.faces.is_empty()).count();
    let cut_length = prep
        .topo
        .edges
        .iter()
        .enumerate()
        .filter(|(id, _)| !fold[*id])
        .map(|(_, e)| mesh.positions[e.v[0]].distance(mesh.positions[e.v[1]]))
        .sum();
    Outcome {
        fold,
        pieces,
        cut_length,
        tight: 0,
        restart,
    }
}
