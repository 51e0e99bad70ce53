//! The general search for any mesh: islands (connected groups of placed faces) are merged
//! across dual edges in weighted order, Kruskal style, whenever the merged layout stays free of
//! overlaps, fits the largest piece allowed and the saddle cut rule still holds; then leftover
//! islands are retried until no merge succeeds. Edges between coplanar neighbours
//! ([`super::coplanar::COPLANAR_DEG`]) always come first. Restarts with other weightings
//! (steepest-edge directions, flatness and length, random perturbation) run in parallel; then a
//! local search ([`super::local`]) dissolves the smallest pieces into their neighbours. The best
//! fold set wins (fewest pieces, then fewest tab-less tight vertices, then compactness, then shortest
//! cut length). Deterministic for a given seed and restart count, unless the time limit stops
//! the search (then [`Outcome::timed_out`] says so).

use super::geom2::{Rigid, convex_hull};
use super::overlap::{Grid, OVERLAP_EPS_MM};
use super::{Prepared, SplitMix, UnfoldOptions, compact};
use glam::{DVec2, DVec3};
use rayon::prelude::*;
use std::time::Instant;

/// Restarts evaluated per batch; the search stops after a batch that reaches the lower bound
/// (one piece per connected component). Fixed, so results do not depend on the thread count.
const BATCH: usize = 4;

/// Meshes with fewer faces than this run their restarts on one thread.
pub const PARALLEL_FACES: usize = 200;

/// [`super::coplanar::COPLANAR_DEG`] in radians.
const COPLANAR_RAD: f64 = super::coplanar::COPLANAR_DEG * std::f64::consts::PI / 180.0;

/// Weight taken off coplanar edges: more than every other term of a weight together, so they
/// come first in every order.
const COPLANAR_FIRST: f64 = 100.0;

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
    /// Compactness: the pieces' convex-hull areas over their face areas (1 for convex pieces,
    /// larger for branchy ones), rounded to 1e-3 so that rounding never decides.
    pub compactness: f64,
    /// Index of the restart that produced it.
    pub restart: usize,
    /// True when the time limit stopped the search before its budget was spent.
    pub timed_out: bool,
    /// Notes for the user.
    pub notes: Vec<String>,
}

impl Outcome {
    /// The ranking key (smaller is better).
    fn key(&self) -> (usize, usize, f64, f64) {
        (self.pieces, self.tight, self.compactness, self.cut_length)
    }

    pub(crate) fn better_than(&self, other: &Outcome) -> bool {
        self.key().partial_cmp(&other.key()) == Some(std::cmp::Ordering::Less)
    }
}

/// What every run shares: the time limit and the piece size limit.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Wall-clock deadline.
    pub deadline: Instant,
    /// Largest piece (width, height) in mm.
    pub max_piece: Option<(f64, f64)>,
}

impl Limits {
    pub fn expired(&self) -> bool {
        Instant::now() >= self.deadline
    }
}

/// Runs the general search with the options' seed and restart budget, then the local search
/// ([`super::local`]), stopping early at the deadline.
pub fn search(prep: &Prepared, opts: &UnfoldOptions, deadline: Instant) -> Outcome {
    // Tabs stand up to their width outside a piece's outline, on every side.
    let limits = Limits {
        deadline,
        max_piece: opts.max_piece_mm.map(|(w, h)| {
            (
                (w - 2.0 * opts.tab_mm).max(0.0),
                (h - 2.0 * opts.tab_mm).max(0.0),
            )
        }),
    };
    let lower = components(prep);
    let defects = prep.mesh.angle_defects();
    let restarts = opts.restarts.max(1);
    let mut best: Option<Outcome> = None;
    let mut start = 0;
    let mut timed_out = false;
    while start < restarts {
        let end = (start + BATCH).min(restarts);
        let one = |r: usize| {
            let order = edge_order(prep, r, opts.seed);
            let mut o = run(prep, &order, r, &limits);
            finish(prep, &mut o, &defects);
            o
        };
        // Threads cost more than they save on small meshes; the result is the same either way.
        let batch: Vec<Outcome> = if prep.mesh.faces.len() < PARALLEL_FACES {
            (start..end).map(one).collect()
        } else {
            (start..end).into_par_iter().map(one).collect()
        };
        for o in batch {
            timed_out |= o.timed_out;
            if best.as_ref().is_none_or(|b| o.better_than(b)) {
                best = Some(o);
            }
        }
        if best.as_ref().is_some_and(|b| b.pieces <= lower) || timed_out || limits.expired() {
            timed_out |= end < restarts && limits.expired();
            break;
        }
        start = end;
    }
    let mut best = best.expect("at least one restart");
    if best.pieces > lower && !timed_out {
        best = super::local::improve(prep, opts.seed, &limits, best, &defects, lower);
    }
    best.timed_out |= timed_out;
    best
}

/// Fills in the measures of a finished run.
pub(crate) fn finish(prep: &Prepared, o: &mut Outcome, defects: &[f64]) {
    o.tight = super::tile_net::tight_leaves(prep, &o.fold, defects);
    o.compactness = compactness(prep, &o.fold);
}

/// Sum of the pieces' convex-hull areas over the sum of their face areas, rounded to 1e-3.
pub fn compactness(prep: &Prepared, fold: &[bool]) -> f64 {
    let pieces = prep.place(fold);
    let (mut hull, mut area) = (0.0, 0.0);
    for p in &pieces {
        let pts: Vec<DVec2> = p
            .iter()
            .flat_map(|(_, poly)| poly.iter().copied())
            .collect();
        hull += compact::hull_area(&convex_hull(&pts));
        area += p
            .iter()
            .map(|(_, poly)| 0.5 * super::geom2::signed_area2(poly).abs())
            .sum::<f64>();
    }
    if area > 0.0 {
        (hull / area * 1e3).round() / 1e3
    } else {
        1.0
    }
}

/// Number of connected components of the dual graph (a lower bound on the piece count).
pub fn components(prep: &Prepared) -> usize {
    petgraph::algo::connected_components(&prep.dual.graph)
}

/// Dual edge indices in the order restart `r` tries them.
pub fn edge_order(prep: &Prepared, r: usize, seed: u64) -> Vec<usize> {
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
            if d.fold_angle.abs() < COPLANAR_RAD {
                x -= COPLANAR_FIRST;
            }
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
    /// Convex hull of the placed faces (kept only with a piece size limit).
    hull: Vec<DVec2>,
}

/// Merge attempts between two looks at the clock.
const CLOCK_EVERY: usize = 512;

/// One greedy run over the given order of dual edges.
pub fn run(prep: &Prepared, order: &[usize], restart: usize, limits: &Limits) -> Outcome {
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
            let hull = if limits.max_piece.is_some() {
                convex_hull(&placed[f])
            } else {
                Vec::new()
            };
            Island {
                faces: vec![f],
                grid,
                hull,
            }
        })
        .collect();
    let mut attempts = 0usize;
    let mut timed_out = false;
    let mut fold = vec![false; prep.topo.edges.len()];
    let mut degree = vec![0usize; mesh.positions.len()];
    for e in &prep.topo.edges {
        degree[e.v[0]] += 1;
        degree[e.v[1]] += 1;
    }
    let mut folds_at = vec![0usize; mesh.positions.len()];
    let g = &prep.dual.graph;

    'passes: for _pass in 0..4 {
        let mut progress = false;
        for &di in order {
            attempts += 1;
            if attempts.is_multiple_of(CLOCK_EVERY) && limits.expired() {
                timed_out = true;
                break 'passes;
            }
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
            let hull = match limits.max_piece {
                Some((w, h)) => {
                    let moved_hull: Vec<DVec2> =
                        islands[small].hull.iter().map(|&p| t.apply(p)).collect();
                    let hull = compact::hull_union(&islands[big].hull, &moved_hull);
                    if !compact::fits(&hull, w, h) {
                        continue;
                    }
                    hull
                }
                None => Vec::new(),
            };
            // Commit.
            let small_island = std::mem::replace(
                &mut islands[small],
                Island {
                    faces: Vec::new(),
                    grid: Grid::new(cell, OVERLAP_EPS_MM),
                    hull: Vec::new(),
                },
            );
            islands[big].hull = hull;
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
        compactness: 0.0,
        restart,
        timed_out,
        notes: Vec::new(),
    }
}
