//! The constructive strategy for congruent woven tiles (the paper's unfolding algorithm, made
//! to search for long hinges and compact layouts):
//!
//! 1. Unfold the cube-boundary faces (the *body*): every spanning tree of the body's dual graph
//!    is laid out and ranked by its weakest hinge, then its convex-hull area; the best few go on.
//! 2. Decompose the saddle interface (a cyclic fan of faces around the centre O, angle sum
//!    above 360 degrees) into contiguous *sectors*, each below 360 degrees, by cutting spokes.
//!    Two sectors are tried first, then three.
//! 3. Hang every sector on the body by one of its curve edges (a fold to the cube-boundary face
//!    across it), unrolling the sector about O through its remaining spokes.
//!
//! Every candidate is checked for overlaps (sector against body, sector against sector) with
//! the same exact test as the general search; among valid candidates the one with the longest
//! weakest hinge wins, ties (within [`HINGE_TIE_MM`]) going to the smaller convex hull.

use super::overlap::{Grid, OVERLAP_EPS_MM, Tri};
use super::{Prepared, geom2};
use crate::mesh::FaceKind;
use glam::DVec2;
use rayon::prelude::*;
use std::collections::HashMap;

/// Weakest hinges closer than this (mm) count as equal, so that compactness decides.
pub const HINGE_TIE_MM: f64 = 0.5;
/// Largest angle (degrees) a sector may span about O: below 360 by a margin, so that its two
/// outer spokes never touch in the net.
pub const MAX_SECTOR_DEG: f64 = 350.0;
/// Body spanning trees carried into the sector search.
const BODY_CANDIDATES: usize = 3;
/// Attachment edges tried per sector (the longest curve edges of the sector).
const ATTACH_CANDIDATES: usize = 4;
/// Spoke positions tried as sector boundaries (subsampled beyond this).
const MAX_SPOKES: usize = 16;

/// The saddle interface of a tile mesh: its fan faces in order about the centre.
#[derive(Debug, Clone)]
pub struct Fan {
    /// The centre vertex O.
    pub centre: usize,
    /// Interface faces in fan order (each face's last curve vertex is the next one's first).
    pub faces: Vec<usize>,
    /// Angle of each fan face at O (radians).
    pub angles: Vec<f64>,
    /// Spoke edge id between faces i and i + 1 (mod len).
    pub spokes: Vec<usize>,
}

impl Fan {
    /// Finds the interface fan of a mesh whose interface faces all start at a common centre
    /// vertex (as tile meshes do). `None` when the mesh has no such fan.
    pub fn of(prep: &Prepared) -> Option<Fan> {
        let mesh = prep.mesh;
        let iface: Vec<usize> = (0..mesh.faces.len())
            .filter(|&f| mesh.kinds[f] == FaceKind::Interface)
            .collect();
        let first = *iface.first()?;
        let centre = mesh.faces[first][0];
        if iface.iter().any(|&f| mesh.faces[f][0] != centre) {
            return None;
        }
        let by_first: HashMap<usize, usize> =
            iface.iter().map(|&f| (mesh.faces[f][1], f)).collect();
        let mut faces = vec![first];
        loop {
            let cur = *faces.last().expect("non-empty");
            let last_v = *mesh.faces[cur].last().expect("non-empty");
            let next = *by_first.get(&last_v)?;
            if next == first {
                break;
            }
            if faces.len() > iface.len() {
                return None;
            }
            faces.push(next);
        }
        if faces.len() != iface.len() {
            return None;
        }
        let angles = faces.iter().map(|&f| mesh.face_angles(f)[0]).collect();
        let spokes = faces
            .iter()
            .map(|&f| *prep.topo.face_edges[f].last().expect("non-empty"))
            .collect();
        Some(Fan {
            centre,
            faces,
            angles,
            spokes,
        })
    }
}

/// A laid-out candidate: fold flags, weakest hinge and hull area.
#[derive(Debug, Clone)]
pub struct TileLayout {
    /// Fold flag per mesh edge.
    pub fold: Vec<bool>,
    /// Shortest fold edge (mm).
    pub min_hinge: f64,
    /// Convex-hull area of the layout (mm^2).
    pub hull_area: f64,
    /// Number of interface sectors.
    pub sectors: usize,
    /// Hinge corners where the sector continues through a folded spoke: the cut curve edge
    /// there meets the body at the vertex's small angle defect, leaving little room for a tab.
    pub crowded: usize,
    /// The hinge edge of each sector (sorted mesh edge ids).
    pub hinges: Vec<usize>,
}

impl TileLayout {
    /// Ranking key, smaller is better: the weakest hinge (capped at [`GOOD_HINGE_MM`], in
    /// [`HINGE_TIE_MM`] buckets, longer first), then crowded hinge corners (fewer first: glue
    /// tabs need room there), then the weakest hinge itself, then the hull area.
    fn key(&self) -> (i64, usize, i64, f64) {
        let capped = self.min_hinge.min(GOOD_HINGE_MM);
        (
            -((capped / HINGE_TIE_MM).floor() as i64),
            self.crowded,
            -((self.min_hinge / HINGE_TIE_MM).floor() as i64),
            self.hull_area,
        )
    }
}

/// Hinges at least this long (mm) are strong enough; beyond it, room for glue tabs counts
/// more than a longer hinge.
pub const GOOD_HINGE_MM: f64 = 6.0;

/// A hinge corner whose angle defect is below this (degrees) leaves too little room for a
/// useful glue tab on the cut edge beside it.
pub const CROWDED_DEFECT_DEG: f64 = 40.0;

/// Runs the constructive strategy: every overlap-free layout found, best first (at most
/// [`MAX_LAYOUTS`]). Empty when the mesh is not a tile or no candidate is overlap-free (the
/// caller then falls back to the general search).
pub fn unfold_tile(prep: &Prepared) -> Vec<TileLayout> {
    let Some(fan) = Fan::of(prep) else {
        return Vec::new();
    };
    let mesh = prep.mesh;
    let body: Vec<usize> = (0..mesh.faces.len())
        .filter(|&f| matches!(mesh.kinds[f], FaceKind::Boundary(_)))
        .collect();
    let trees = body_trees(prep, &body);
    let results: Vec<Vec<TileLayout>> = trees
        .par_iter()
        .take(BODY_CANDIDATES)
        .map(|tree| {
            let ctx = BodyCtx::new(prep, &fan, tree);
            (2..=4)
                .map(|k| ctx.layouts(k))
                .find(|v| !v.is_empty())
                .unwrap_or_default()
        })
        .collect();
    let mut all: Vec<TileLayout> = results.into_iter().flatten().collect();
    prune(&mut all);
    all
}

/// Layouts kept per tile, best first (the caller tries them in turn, e.g. until every glue
/// tab fits).
pub const MAX_LAYOUTS: usize = 64;

/// A ranked body spanning tree.
#[derive(Debug, Clone)]
struct BodyTree {
    fold: Vec<bool>,
    min_hinge: f64,
}

/// All spanning trees of the body's dual graph that lay out without overlap, best first.
fn body_trees(prep: &Prepared, body: &[usize]) -> Vec<BodyTree> {
    let g = &prep.dual.graph;
    let in_body: Vec<bool> = {
        let mut v = vec![false; prep.mesh.faces.len()];
        for &f in body {
            v[f] = true;
        }
        v
    };
    let edges: Vec<(usize, usize, usize, f64)> = g
        .edge_indices()
        .filter_map(|i| {
            let (a, b) = g.edge_endpoints(i)?;
            let (fa, fb) = (g[a], g[b]);
            (in_body[fa] && in_body[fb]).then(|| (fa, fb, g[i].edge, g[i].length))
        })
        .collect();
    let index: HashMap<usize, usize> = body.iter().enumerate().map(|(i, &f)| (f, i)).collect();
    let mut out: Vec<(BodyTree, f64)> = Vec::new();
    let mut chosen: Vec<usize> = Vec::new();
    let mut uf: Vec<usize> = (0..body.len()).collect();
    enumerate_trees(
        &edges,
        &index,
        0,
        body.len() - 1,
        &mut chosen,
        &mut uf,
        &mut |sel| {
            let mut fold = vec![false; prep.topo.edges.len()];
            for &i in sel {
                fold[edges[i].2] = true;
            }
            let min_hinge = sel
                .iter()
                .map(|&i| edges[i].3)
                .fold(f64::INFINITY, f64::min);
            let pieces = prep.place(&fold);
            let Some(piece) = pieces.iter().find(|p| p.iter().any(|(f, _)| *f == body[0])) else {
                return;
            };
            let shapes: Vec<(usize, Vec<Tri>)> = piece
                .iter()
                .map(|(f, poly)| (*f, prep.face_tris(*f, poly)))
                .collect();
            if overlapping(&shapes, prep.typical_edge) {
                return;
            }
            let pts: Vec<DVec2> = piece.iter().flat_map(|(_, p)| p.iter().copied()).collect();
            let hull = geom2::signed_area2(&geom2::convex_hull(&pts)) / 2.0;
            out.push((BodyTree { fold, min_hinge }, hull));
        },
    );
    out.sort_by(|a, b| {
        let ta = (a.0.min_hinge / HINGE_TIE_MM).floor();
        let tb = (b.0.min_hinge / HINGE_TIE_MM).floor();
        tb.total_cmp(&ta).then(a.1.total_cmp(&b.1))
    });
    out.into_iter().map(|(t, _)| t).collect()
}

/// Vertices with a single cut edge and an angle defect below [`CROWDED_DEFECT_DEG`]: the two
/// sides of that cut leave the vertex at the defect angle, too close for a glue tab (a zero
/// defect makes the cut a slit).
pub fn tight_leaves(prep: &Prepared, fold: &[bool], defects: &[f64]) -> usize {
    let mut cuts = vec![0usize; prep.mesh.positions.len()];
    for (id, e) in prep.topo.edges.iter().enumerate() {
        if !fold[id] {
            cuts[e.v[0]] += 1;
            cuts[e.v[1]] += 1;
        }
    }
    (0..cuts.len())
        .filter(|&v| cuts[v] == 1 && defects[v] < CROWDED_DEFECT_DEG.to_radians())
        .count()
}

/// Keeps the best [`MAX_LAYOUTS`] layouts, best first.
/// Layouts with the same hinges differ only in where the sectors split; the best of them is
/// kept, so that the list offers different hinge choices.
fn prune(v: &mut Vec<TileLayout>) {
    v.sort_by(|a, b| {
        a.key()
            .partial_cmp(&b.key())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut seen = std::collections::HashSet::new();
    v.retain(|l| seen.insert(l.hinges.clone()));
    v.truncate(MAX_LAYOUTS);
}

fn find(uf: &mut [usize], mut x: usize) -> usize {
    while uf[x] != x {
        x = uf[x];
    }
    x
}

/// Enumerates spanning trees (sets of `need` edges without cycles) by include/exclude
/// recursion; `visit` gets the indices of the chosen edges.
fn enumerate_trees(
    edges: &[(usize, usize, usize, f64)],
    index: &HashMap<usize, usize>,
    from: usize,
    need: usize,
    chosen: &mut Vec<usize>,
    uf: &mut Vec<usize>,
    visit: &mut dyn FnMut(&[usize]),
) {
    if chosen.len() == need {
        visit(chosen);
        return;
    }
    if edges.len() - from < need - chosen.len() {
        return;
    }
    let (a, b, _, _) = edges[from];
    let (ra, rb) = (find(uf, index[&a]), find(uf, index[&b]));
    if ra != rb {
        let saved = uf.clone();
        uf[ra] = rb;
        chosen.push(from);
        enumerate_trees(edges, index, from + 1, need, chosen, uf, visit);
        chosen.pop();
        *uf = saved;
    }
    enumerate_trees(edges, index, from + 1, need, chosen, uf, visit);
}

/// True when any two of the shapes overlap.
fn overlapping(shapes: &[(usize, Vec<Tri>)], typical: f64) -> bool {
    let mut grid = Grid::new(2.0 * typical, OVERLAP_EPS_MM);
    for (owner, tris) in shapes {
        if tris
            .iter()
            .any(|t| grid.first_overlap(*t, |o| o == *owner).is_some())
        {
            return true;
        }
        for t in tris {
            grid.insert(*owner, *t);
        }
    }
    false
}

/// A sector hung on the body: its placed faces, attachment edge and hinge length.
#[derive(Debug, Clone)]
struct Hung {
    attach_edge: usize,
    crowded: usize,
    hinge: f64,
    tris: Vec<Tri>,
    points: Vec<DVec2>,
    lo: DVec2,
    hi: DVec2,
    grid: std::rc::Rc<Grid>,
}

/// The body of one spanning tree, laid out, with caches for sector placements.
struct BodyCtx<'p, 'm> {
    prep: &'p Prepared<'m>,
    fan: &'p Fan,
    tree: &'p BodyTree,
    placed: HashMap<usize, Vec<DVec2>>,
    grid: Grid,
    body_points: Vec<DVec2>,
    cache: std::cell::RefCell<HashMap<(usize, usize), Vec<Hung>>>,
    defects: Vec<f64>,
}

impl<'p, 'm> BodyCtx<'p, 'm> {
    fn new(prep: &'p Prepared<'m>, fan: &'p Fan, tree: &'p BodyTree) -> Self {
        let pieces = prep.place(&tree.fold);
        let mut placed = HashMap::new();
        let mut grid = Grid::new(2.0 * prep.typical_edge, OVERLAP_EPS_MM);
        let mut body_points = Vec::new();
        for piece in pieces {
            if piece.len() < 2 && prep.mesh.kinds[piece[0].0] == FaceKind::Interface {
                continue;
            }
            for (f, poly) in piece {
                for t in prep.face_tris(f, &poly) {
                    grid.insert(f, t);
                }
                body_points.extend(poly.iter().copied());
                placed.insert(f, poly);
            }
        }
        Self {
            prep,
            fan,
            tree,
            placed,
            grid,
            body_points,
            cache: Default::default(),
            defects: prep.mesh.angle_defects(),
        }
    }

    /// Crowded corners of a hinge on curve edge `c` of fan face `f` (see
    /// [`TileLayout::crowded`]): hinge endpoints where the arc continues through a folded
    /// spoke and the angle defect, which is all the room a tab gets there, is below
    /// [`CROWDED_DEFECT_DEG`].
    fn crowded(&self, f: usize, c: usize, before: bool, after: bool) -> usize {
        let loop_ = &self.prep.mesh.faces[f];
        let k = loop_.len();
        let tight = |v: usize| self.defects[v] < CROWDED_DEFECT_DEG.to_radians();
        usize::from(before && c == 1 && tight(loop_[1]))
            + usize::from(after && c + 2 == k && tight(loop_[k - 1]))
    }

    /// Overlap-free placements of the arc of `len` fan faces starting at `start`, best hinge
    /// first.
    fn hung(&self, start: usize, len: usize) -> Vec<Hung> {
        if let Some(v) = self.cache.borrow().get(&(start, len)) {
            return v.clone();
        }
        let prep = self.prep;
        let m = self.fan.faces.len();
        let arc: Vec<usize> = (0..len).map(|i| self.fan.faces[(start + i) % m]).collect();
        // Candidate attachments: curve edges of the arc (not spokes) whose other face is placed.
        let mut cands: Vec<(f64, usize, usize, usize)> = Vec::new(); // (len, pos, corner, body face)
        for (pos, &f) in arc.iter().enumerate() {
            let k = prep.mesh.faces[f].len();
            for c in 1..k - 1 {
                let e = prep.topo.face_edges[f][c];
                if let Some(b) = prep.topo.opposite(e, f)
                    && self.placed.contains_key(&b)
                {
                    let d = prep.dual.edge(e).map_or(0.0, |d| d.length);
                    cands.push((d, pos, c, b));
                }
            }
        }
        cands.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        // The longest curve edges, and the longest at each end of the arc (a hinge there
        // leaves the arc's open side free for tabs).
        let mut picks: Vec<(f64, usize, usize, usize)> =
            cands.iter().take(ATTACH_CANDIDATES).copied().collect();
        for end in [0, len - 1] {
            for x in cands.iter().filter(|x| x.1 == end) {
                if !picks.contains(x) {
                    picks.push(*x);
                }
            }
        }
        let mut out = Vec::new();
        for &(hinge, pos, c, b) in &picks {
            let f = arc[pos];
            let e = prep.topo.face_edges[f][c];
            let pb = &self.placed[&b];
            let cb = prep.topo.face_edges[b]
                .iter()
                .position(|&x| x == e)
                .expect("shared edge");
            let mut polys: Vec<(usize, Vec<DVec2>)> = vec![(f, prep.attach(b, pb, cb, f))];
            // Unroll forward and backward through the spokes inside the arc.
            let mut prev = polys[0].clone();
            for &g in &arc[pos + 1..] {
                let last = prep.mesh.faces[prev.0].len() - 1;
                let p = prep.attach(prev.0, &prev.1, last, g);
                prev = (g, p);
                polys.push(prev.clone());
            }
            let mut prev = polys[0].clone();
            for &g in arc[..pos].iter().rev() {
                let p = prep.attach(prev.0, &prev.1, 0, g);
                prev = (g, p);
                polys.push(prev.clone());
            }
            let tris: Vec<Tri> = polys
                .iter()
                .flat_map(|(g, p)| prep.face_tris(*g, p))
                .collect();
            if tris
                .iter()
                .any(|t| self.grid.first_overlap(*t, |_| false).is_some())
            {
                continue;
            }
            let points: Vec<DVec2> = polys.into_iter().flat_map(|(_, p)| p).collect();
            let (lo, hi) = geom2::bbox(points.iter().copied());
            let mut grid = Grid::new(2.0 * prep.typical_edge, OVERLAP_EPS_MM);
            for t in &tris {
                grid.insert(0, *t);
            }
            out.push(Hung {
                attach_edge: e,
                crowded: self.crowded(f, c, pos > 0, pos + 1 < len),
                hinge,
                tris,
                points,
                lo,
                hi,
                grid: std::rc::Rc::new(grid),
            });
        }
        self.cache.borrow_mut().insert((start, len), out.clone());
        out
    }

    /// The best layouts with the interface cut into `k` sectors (at most [`MAX_LAYOUTS`]).
    fn layouts(&self, k: usize) -> Vec<TileLayout> {
        let m = self.fan.faces.len();
        if m < k {
            return Vec::new();
        }
        let max_sector = MAX_SECTOR_DEG.to_radians();
        // Candidate cut positions: the sector starting after spoke i starts at face i + 1.
        // Also every arc that starts or ends at a fan face touching a vertex with a large angle
        // defect (edge points, cube corners): a hinge beside such a vertex leaves tab room.
        let step = m.div_ceil(MAX_SPOKES).max(1);
        let mut starts: Vec<usize> = (0..m).step_by(step).collect();
        let roomy = CROWDED_DEFECT_DEG.to_radians();
        for (j, &f) in self.fan.faces.iter().enumerate() {
            if self.prep.mesh.faces[f][1..]
                .iter()
                .any(|&v| self.defects[v] >= roomy)
            {
                starts.push(j);
                starts.push((j + 1) % m);
            }
        }
        starts.sort_unstable();
        starts.dedup();
        let arc_angle =
            |s: usize, len: usize| -> f64 { (0..len).map(|i| self.fan.angles[(s + i) % m]).sum() };
        let mut found: Vec<TileLayout> = Vec::new();
        let mut cuts = vec![0usize; k];
        self.splits(&starts, 0, 0, &mut cuts, &mut |cuts| {
            // Sectors between consecutive cut starts.
            let mut arcs = Vec::with_capacity(k);
            for i in 0..k {
                let s = cuts[i];
                let e = if i + 1 < k { cuts[i + 1] } else { cuts[0] + m };
                let len = e - s;
                if len == 0 || arc_angle(s, len) >= max_sector {
                    return;
                }
                arcs.push((s, len));
            }
            let options: Vec<Vec<Hung>> = arcs.iter().map(|&(s, l)| self.hung(s, l)).collect();
            if options.iter().any(|o| o.is_empty()) {
                return;
            }
            self.combine(&options, 0, &mut Vec::new(), &mut |chosen| {
                found.push(self.layout(&arcs, chosen));
                if found.len() > 4 * MAX_LAYOUTS {
                    prune(&mut found);
                }
            });
        });
        prune(&mut found);
        found
    }

    /// Enumerates increasing k-tuples of start positions (the first below the second start).
    #[allow(clippy::only_used_in_recursion)]
    fn splits(
        &self,
        starts: &[usize],
        from: usize,
        depth: usize,
        cuts: &mut Vec<usize>,
        visit: &mut dyn FnMut(&[usize]),
    ) {
        if depth == cuts.len() {
            visit(cuts);
            return;
        }
        for i in from..starts.len() {
            cuts[depth] = starts[i];
            self.splits(starts, i + 1, depth + 1, cuts, visit);
        }
    }

    /// Tries combinations of one placement per sector that do not overlap each other.
    fn combine<'a>(
        &self,
        options: &'a [Vec<Hung>],
        depth: usize,
        chosen: &mut Vec<&'a Hung>,
        visit: &mut dyn FnMut(&[&Hung]),
    ) {
        if depth == options.len() {
            visit(chosen);
            return;
        }
        for h in &options[depth] {
            let clash = chosen.iter().any(|c| {
                let disjoint =
                    c.hi.x <= h.lo.x || h.hi.x <= c.lo.x || c.hi.y <= h.lo.y || h.hi.y <= c.lo.y;
                !disjoint
                    && h.tris
                        .iter()
                        .any(|t| c.grid.first_overlap(*t, |_| false).is_some())
            });
            if clash {
                continue;
            }
            chosen.push(h);
            self.combine(options, depth + 1, chosen, visit);
            chosen.pop();
        }
    }

    fn layout(&self, arcs: &[(usize, usize)], chosen: &[&Hung]) -> TileLayout {
        let m = self.fan.faces.len();
        let mut fold = self.tree.fold.clone();
        let mut min_hinge = self.tree.min_hinge;
        let mut crowded = 0;
        let mut hinges = Vec::with_capacity(arcs.len());
        let mut pts = self.body_points.clone();
        for (&(s, len), h) in arcs.iter().zip(chosen) {
            fold[h.attach_edge] = true;
            crowded += h.crowded;
            hinges.push(h.attach_edge);
            min_hinge = min_hinge.min(h.hinge);
            // Spokes inside the arc fold.
            for i in 0..len - 1 {
                let sp = self.fan.spokes[(s + i) % m];
                fold[sp] = true;
                if let Some(d) = self.prep.dual.edge(sp) {
                    min_hinge = min_hinge.min(d.length);
                }
            }
            pts.extend(h.points.iter().copied());
        }
        let hull_area = geom2::signed_area2(&geom2::convex_hull(&pts)) / 2.0;
        let crowded = crowded + tight_leaves(self.prep, &fold, &self.defects);
        TileLayout {
            fold,
            min_hinge,
            hull_area,
            sectors: arcs.len(),
            crowded,
            hinges: {
                hinges.sort_unstable();
                hinges
            },
        }
    }
}
