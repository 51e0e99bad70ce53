//! Local search over cut sets after the greedy restarts: the smallest pieces are dissolved into
//! their neighbours face by face.
//!
//! The state is a fold set with every piece laid out and indexed by its own overlap grid. A
//! *peel* of piece `P` takes its faces in a random order and moves each one that has a dual edge
//! to another piece `Q` (or to a face of `P` already moved) onto that piece: the face is placed
//! against its new parent across the shared edge, that edge becomes a fold and every fold
//! between the face and what is left of `P` becomes a cut (one fold edge cut, one cut edge
//! folded, per face). Only the moved face's triangles are tested, against `Q`'s grid and the
//! faces moved into `Q` by the same peel (an incremental overlap test: nothing else moved);
//! the saddle rule and the largest piece (its convex hull) are checked as the greedy does.
//! Passes repeat until no face moves. The peel is kept when all of `P` moved (one piece
//! fewer), or when what is left of `P` is still one piece (same count, `P` smaller, so that it
//! dissolves more easily later); otherwise nothing changes. A *join* first tries to move a
//! small piece rigidly onto a neighbour across each of its cut edges, as the greedy does.
//!
//! Each step picks one of the [`SMALLEST`] smallest pieces; the number of steps is fixed
//! ([`STEPS_PER_PIECE`] per piece of the starting net, at most [`STEPS_PER_FACE`] per face), so
//! the result depends on the seed only.

use super::geom2::{Rigid, convex_hull};
use super::greedy::{Limits, Outcome};
use super::overlap::{Grid, OVERLAP_EPS_MM};
use super::{Prepared, SplitMix, compact};
use glam::DVec2;
use rustc_hash::FxHashMap as HashMap;
use std::collections::BTreeMap;

/// The piece of a step is drawn among this many of the smallest pieces.
pub const SMALLEST: usize = 6;
/// Steps per piece of the starting net.
pub const STEPS_PER_PIECE: usize = 40;
/// Largest number of steps per face of the mesh (bounds the work on meshes with many pieces).
pub const STEPS_PER_FACE: f64 = 0.5;
/// Peels without any improvement (fewer pieces) after which the search stops.
pub const PATIENCE_PER_PIECE: usize = 20;

/// Where a peeled face goes: (new piece, placed polygon, parent edge).
type Move = (usize, Vec<DVec2>, usize);

/// The search state: a fold set with every piece laid out.
struct State<'a, 'm> {
    prep: &'a Prepared<'m>,
    fold: Vec<bool>,
    /// Piece slot of every face.
    piece: Vec<usize>,
    /// Faces of every piece slot (empty when dissolved).
    faces: Vec<Vec<usize>>,
    /// Placed polygon of every face (in its piece's frame).
    placed: Vec<Vec<DVec2>>,
    /// Overlap grid of every piece slot.
    grids: Vec<Grid>,
    /// Convex hull of every piece (only with a largest piece).
    hulls: Vec<Vec<DVec2>>,
    folds_at: Vec<usize>,
    degree: Vec<usize>,
    cell: f64,
    max_piece: Option<(f64, f64)>,
}

impl<'a, 'm> State<'a, 'm> {
    fn new(prep: &'a Prepared<'m>, fold: &[bool], max_piece: Option<(f64, f64)>) -> Self {
        let nf = prep.mesh.faces.len();
        let cell = 2.0 * prep.typical_edge;
        let mut piece = vec![0; nf];
        let mut placed = vec![Vec::new(); nf];
        let mut faces = Vec::new();
        let mut grids = Vec::new();
        let mut hulls = Vec::new();
        for (pid, p) in prep.place(fold).into_iter().enumerate() {
            let mut grid = Grid::new(cell, OVERLAP_EPS_MM);
            let mut list = Vec::with_capacity(p.len());
            for (f, poly) in p {
                for t in prep.face_tris(f, &poly) {
                    grid.insert(f, t);
                }
                piece[f] = pid;
                placed[f] = poly;
                list.push(f);
            }
            hulls.push(if max_piece.is_some() {
                convex_hull(&hull_points(&placed, &list))
            } else {
                Vec::new()
            });
            faces.push(list);
            grids.push(grid);
        }
        let mut degree = vec![0usize; prep.mesh.positions.len()];
        let mut folds_at = vec![0usize; prep.mesh.positions.len()];
        for (id, e) in prep.topo.edges.iter().enumerate() {
            for &v in &e.v {
                degree[v] += 1;
                if fold[id] {
                    folds_at[v] += 1;
                }
            }
        }
        Self {
            prep,
            fold: fold.to_vec(),
            piece,
            faces,
            placed,
            grids,
            hulls,
            folds_at,
            degree,
            cell,
            max_piece,
        }
    }

    /// Pieces next to `faces` (and those holding them now) may move again.
    fn unstick(&self, faces: &[usize], stuck: &mut [bool]) {
        for &f in faces {
            stuck[self.piece[f]] = false;
            for &e in &self.prep.topo.face_edges[f] {
                if let Some(g) = self.prep.topo.opposite(e, f) {
                    stuck[self.piece[g]] = false;
                }
            }
        }
    }

    fn pieces(&self) -> usize {
        self.faces.iter().filter(|f| !f.is_empty()).count()
    }

    /// True when vertex x keeps enough cuts with `extra` more folds at it.
    fn rule_ok(&self, x: usize, extra: isize) -> bool {
        let folds = self.folds_at[x] as isize + extra;
        self.degree[x] as isize - folds > self.prep.required_cuts[x] as isize
    }

    /// Corner of face `g` whose loop edge is mesh edge `e`.
    fn corner_of_edge(&self, g: usize, e: usize) -> usize {
        self.prep.topo.face_edges[g]
            .iter()
            .position(|&x| x == e)
            .expect("edge of face")
    }

    /// Tries to move piece `p` rigidly onto a neighbour across one of its cut edges; true when
    /// it did.
    fn join(&mut self, p: usize) -> bool {
        let prep = self.prep;
        let mut edges: Vec<(usize, usize, usize)> = Vec::new();
        for &f in &self.faces[p] {
            for &e in &prep.topo.face_edges[f] {
                if self.fold[e] || prep.dual.of_edge[e].is_none() {
                    continue;
                }
                if let Some(g) = prep.topo.opposite(e, f)
                    && self.piece[g] != p
                {
                    edges.push((e, f, g));
                }
            }
        }
        // One attempt per neighbour (its first cut edge): a rigid move rarely fits where
        // the greedy already failed, so more attempts cost more than they find.
        let mut tried: Vec<usize> = Vec::new();
        for (e, f, g) in edges {
            let q = self.piece[g];
            let [u, v] = prep.topo.edges[e].v;
            if !(self.rule_ok(u, 0) && self.rule_ok(v, 0)) {
                continue;
            }
            let (pu, pv) = (
                self.placed[g][prep.corner_of(g, u)],
                self.placed[g][prep.corner_of(g, v)],
            );
            let (su, sv) = (
                self.placed[f][prep.corner_of(f, u)],
                self.placed[f][prep.corner_of(f, v)],
            );
            if tried.contains(&q) {
                continue;
            }
            tried.push(q);
            let t = Rigid::mapping(su, sv, pu, pv);
            let mut moved: Vec<(usize, Vec<DVec2>)> = Vec::with_capacity(self.faces[p].len());
            let mut clash = false;
            for &h in &self.faces[p] {
                let poly: Vec<DVec2> = self.placed[h].iter().map(|&x| t.apply(x)).collect();
                if prep
                    .face_tris(h, &poly)
                    .into_iter()
                    .any(|tri| self.grids[q].first_overlap(tri, |_| false).is_some())
                {
                    clash = true;
                    break;
                }
                moved.push((h, poly));
            }
            if clash {
                continue;
            }
            let hull = match self.max_piece {
                Some((w, h)) => {
                    let mh: Vec<DVec2> = self.hulls[p].iter().map(|&x| t.apply(x)).collect();
                    let hull = compact::hull_union(&self.hulls[q], &mh);
                    if !compact::fits(&hull, w, h) {
                        continue;
                    }
                    hull
                }
                None => Vec::new(),
            };
            let list = std::mem::take(&mut self.faces[p]);
            for (h, mut poly) in moved {
                if h == f {
                    poly[prep.corner_of(h, u)] = pu;
                    poly[prep.corner_of(h, v)] = pv;
                }
                for tri in prep.face_tris(h, &poly) {
                    self.grids[q].insert(h, tri);
                }
                self.placed[h] = poly;
                self.piece[h] = q;
            }
            self.faces[q].extend(list);
            self.grids[p] = Grid::new(self.cell, OVERLAP_EPS_MM);
            self.hulls[q] = hull;
            self.hulls[p] = Vec::new();
            self.fold[e] = true;
            self.folds_at[u] += 1;
            self.folds_at[v] += 1;
            return true;
        }
        false
    }

    /// Peels piece `p` into its neighbours (see the module documentation). Returns the change
    /// in the number of pieces (-1, or 0), or `None` when nothing changed.
    fn peel(&mut self, p: usize, rng: &mut SplitMix) -> Option<isize> {
        let prep = self.prep;
        let members = self.faces[p].clone();
        let mut order = members.clone();
        shuffle(&mut order, rng);
        // Face -> (new piece, placed polygon, parent edge).
        let mut moved: HashMap<usize, Move> = HashMap::default();
        let mut temp: BTreeMap<usize, (Grid, Vec<DVec2>)> = BTreeMap::new();
        // Fold changes at vertices: every fold inside p counts as cut until re-folded.
        let mut delta: HashMap<usize, isize> = HashMap::default();
        for &f in &members {
            for &e in &prep.topo.face_edges[f] {
                if self.fold[e] {
                    let g = prep.topo.opposite(e, f).expect("folds are manifold");
                    if f < g {
                        for &x in &prep.topo.edges[e].v {
                            *delta.entry(x).or_default() -= 1;
                        }
                    }
                }
            }
        }
        // Folds from every face of p to faces of p not moved: only leaves (at most one) move,
        // so what is left of p stays one piece.
        let mut rest_deg: HashMap<usize, usize> = HashMap::default();
        for &f in &members {
            let d = prep.topo.face_edges[f]
                .iter()
                .filter(|&&e| self.fold[e])
                .count();
            rest_deg.insert(f, d);
        }
        let mut progress = true;
        while progress {
            progress = false;
            for &f in &order {
                if moved.contains_key(&f) || rest_deg[&f] > 1 {
                    continue;
                }
                let n = prep.topo.face_edges[f].len();
                let rot = (rng.next_u64() as usize) % n;
                for k in 0..n {
                    let e = prep.topo.face_edges[f][(k + rot) % n];
                    if prep.dual.of_edge[e].is_none() {
                        continue;
                    }
                    let Some(g) = prep.topo.opposite(e, f) else {
                        continue;
                    };
                    let (q, pos_g) = match moved.get(&g) {
                        Some((q, poly, _)) => (*q, poly),
                        None if self.piece[g] == p => continue,
                        None => (self.piece[g], &self.placed[g]),
                    };
                    let [u, v] = prep.topo.edges[e].v;
                    let d = |x: usize| delta.get(&x).copied().unwrap_or(0);
                    if !(self.rule_ok(u, d(u)) && self.rule_ok(v, d(v))) {
                        continue;
                    }
                    let c = self.corner_of_edge(g, e);
                    let poly = prep.attach(g, pos_g, c, f);
                    let tris = prep.face_tris(f, &poly);
                    let tmp = temp.get(&q);
                    let clash = tris.iter().any(|&t| {
                        self.grids[q].first_overlap(t, |_| false).is_some()
                            || tmp.is_some_and(|(gr, _)| gr.first_overlap(t, |_| false).is_some())
                    });
                    if clash {
                        continue;
                    }
                    let mut hull = Vec::new();
                    if let Some((w, h)) = self.max_piece {
                        let base = tmp.map_or(&self.hulls[q], |(_, h)| h);
                        hull = compact::hull_union(base, &poly);
                        if !compact::fits(&hull, w, h) {
                            continue;
                        }
                    }
                    let entry = temp
                        .entry(q)
                        .or_insert_with(|| (Grid::new(self.cell, OVERLAP_EPS_MM), Vec::new()));
                    for t in tris {
                        entry.0.insert(f, t);
                    }
                    entry.1 = hull;
                    *delta.entry(u).or_default() += 1;
                    *delta.entry(v).or_default() += 1;
                    moved.insert(f, (q, poly, e));
                    for &e2 in &prep.topo.face_edges[f] {
                        if self.fold[e2]
                            && let Some(h) = prep.topo.opposite(e2, f)
                            && let Some(d) = rest_deg.get_mut(&h)
                        {
                            *d = d.saturating_sub(1);
                        }
                    }
                    progress = true;
                    break;
                }
            }
        }
        if moved.is_empty() {
            return None;
        }
        // What is left of p, split along p's folds.
        let rest: Vec<usize> = members
            .iter()
            .copied()
            .filter(|f| !moved.contains_key(f))
            .collect();
        let mut comp: HashMap<usize, usize> = HashMap::default();
        let mut parts = 0;
        for &r in &rest {
            if comp.contains_key(&r) {
                continue;
            }
            parts += 1;
            if parts > 1 {
                return None;
            }
            let mut stack = vec![r];
            comp.insert(r, parts);
            while let Some(f) = stack.pop() {
                for &e in &prep.topo.face_edges[f] {
                    if !self.fold[e] {
                        continue;
                    }
                    if let Some(g) = prep.topo.opposite(e, f)
                        && self.piece[g] == p
                        && !moved.contains_key(&g)
                        && !comp.contains_key(&g)
                    {
                        comp.insert(g, parts);
                        stack.push(g);
                    }
                }
            }
        }
        // The new fold set around p: folds touching a moved face go, parent edges come.
        let mut changes: Vec<(usize, bool)> = Vec::new();
        for &f in &members {
            for &e in &prep.topo.face_edges[f] {
                if !self.fold[e] {
                    continue;
                }
                let g = prep.topo.opposite(e, f).expect("folds are manifold");
                let touches = moved.contains_key(&f) || moved.contains_key(&g);
                if touches && (f < g || self.piece[g] != p) {
                    changes.push((e, false));
                }
            }
        }
        changes.sort_unstable();
        changes.dedup();
        let mut parents: Vec<usize> = moved.values().map(|m| m.2).collect();
        parents.sort_unstable();
        let mut folds_at = HashMap::<usize, isize>::default();
        for &(e, _) in &changes {
            for &x in &prep.topo.edges[e].v {
                *folds_at.entry(x).or_default() -= 1;
            }
        }
        for &e in &parents {
            for &x in &prep.topo.edges[e].v {
                *folds_at.entry(x).or_default() += 1;
            }
        }
        // The saddle rule on the final fold set (the remainder keeps its folds).
        let ok = folds_at.iter().all(|(&x, &d)| {
            let folds = self.folds_at[x] as isize + d;
            self.degree[x] as isize - folds >= prep.required_cuts[x] as isize
        });
        if !ok {
            return None;
        }
        // Commit.
        for &(e, _) in &changes {
            self.fold[e] = false;
        }
        for &e in &parents {
            self.fold[e] = true;
        }
        for (&x, &d) in &folds_at {
            self.folds_at[x] = (self.folds_at[x] as isize + d) as usize;
        }
        let mut moved: Vec<(usize, Move)> = moved.into_iter().collect();
        moved.sort_unstable_by_key(|m| m.0);
        for (f, (q, poly, _)) in moved {
            for t in prep.face_tris(f, &poly) {
                self.grids[q].insert(f, t);
            }
            self.placed[f] = poly;
            self.piece[f] = q;
            self.faces[q].push(f);
        }
        for (q, (_, hull)) in temp {
            if self.max_piece.is_some() {
                self.hulls[q] = hull;
            }
        }
        let mut grid = Grid::new(self.cell, OVERLAP_EPS_MM);
        for &f in &rest {
            for t in prep.face_tris(f, &self.placed[f]) {
                grid.insert(f, t);
            }
        }
        self.grids[p] = grid;
        if self.max_piece.is_some() {
            self.hulls[p] = convex_hull(&hull_points(&self.placed, &rest));
        }
        self.faces[p] = rest;
        Some(if parts == 0 { -1 } else { 0 })
    }
}

fn hull_points(placed: &[Vec<DVec2>], faces: &[usize]) -> Vec<DVec2> {
    faces
        .iter()
        .flat_map(|&f| placed[f].iter().copied())
        .collect()
}

fn shuffle<T>(v: &mut [T], rng: &mut SplitMix) {
    for i in (1..v.len()).rev() {
        let j = (rng.next_u64() % (i as u64 + 1)) as usize;
        v.swap(i, j);
    }
}

/// The local search from `start` (see the module documentation); returns the better of the
/// two.
pub fn improve(
    prep: &Prepared,
    seed: u64,
    limits: &Limits,
    start: Outcome,
    defects: &[f64],
    lower: usize,
) -> Outcome {
    let mut st = State::new(prep, &start.fold, limits.max_piece);
    let mut rng = SplitMix::new(seed ^ 0x6A09_E667_F3BC_C908);
    let n0 = st.pieces();
    let steps = (STEPS_PER_PIECE * n0)
        .min((STEPS_PER_FACE * prep.mesh.faces.len() as f64).ceil() as usize)
        .max(1);
    let patience = PATIENCE_PER_PIECE * n0;
    let mut since = 0;
    // Pieces on which nothing moved, until something next to them changes.
    let mut stuck = vec![false; st.faces.len()];
    let mut timed_out = false;

    for step in 0..steps {
        let pieces = st.pieces();
        if pieces <= lower || since > patience {
            break;
        }
        if step % 16 == 0 && limits.expired() {
            timed_out = true;
            break;
        }
        let mut alive: Vec<usize> = (0..st.faces.len())
            .filter(|&p| !st.faces[p].is_empty() && !stuck[p])
            .collect();
        if alive.is_empty() {
            break;
        }
        alive.sort_by_key(|&p| (st.faces[p].len(), st.faces[p].iter().min().copied()));
        let p = alive[(rng.next_u64() as usize) % SMALLEST.min(alive.len())];
        since += 1;
        let before = st.faces[p].clone();
        if st.join(p) {
            since = 0;

            st.unstick(&before, &mut stuck);
            continue;
        }
        match st.peel(p, &mut rng) {
            Some(d) => {
                if d < 0 {
                    since = 0;
                }
                st.unstick(&before, &mut stuck);
            }
            None => {
                stuck[p] = true;
            }
        }
    }
    let pieces = st.pieces();
    let cut_length = prep
        .topo
        .edges
        .iter()
        .enumerate()
        .filter(|(id, _)| !st.fold[*id])
        .map(|(_, e)| prep.mesh.positions[e.v[0]].distance(prep.mesh.positions[e.v[1]]))
        .sum();
    let mut o = Outcome {
        fold: st.fold,
        pieces,
        cut_length,
        tight: 0,
        compactness: 0.0,
        restart: start.restart,
        timed_out,
        notes: Vec::new(),
    };
    super::greedy::finish(prep, &mut o, defects);
    if o.better_than(&start) {
        o
    } else {
        let mut s = start;
        s.timed_out |= timed_out;
        s
    }
}
