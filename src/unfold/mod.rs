//! The unfolder: from a mesh to an overlap-free [`Net`], by a spanning-forest search over the
//! dual graph.
//!
//! - [`dual`]: the face-adjacency graph (petgraph).
//! - [`overlap`]: the overlap test and its broad phase.
//! - [`greedy`]: the general search for any mesh (island merging in weighted order, restarts).
//! - [`local`]: the local search over cut sets that follows it (peeling the smallest pieces).
//! - [`orient`]: faces wound against their neighbours are turned before anything else.
//! - [`tile_net`]: the constructive strategy for congruent woven tiles.
//! - [`tabs`]: glue tabs on cut edges.
//! - [`Prepared`]: per-face data every strategy shares; [`Prepared::net`] turns a fold set into
//!   a net.

pub mod compact;
pub mod coplanar;
pub mod dual;
pub mod geom2;
pub mod greedy;
pub mod local;
pub mod orient;
pub mod overlap;
pub mod split;
pub mod tabs;
pub mod tile_net;
pub mod triangulate;

use crate::mesh::{Mesh, Topology, metrics};
use crate::net::{Cut, Fold, FoldKind, Net, NetFace, Piece};
use dual::DualGraph;
use geom2::{Rigid, flatten};
use glam::DVec2;
use std::collections::VecDeque;

/// Default glue-tab width in mm.
pub const DEFAULT_TAB_MM: f64 = 5.0;
/// Default number of restarts of the general search.
pub const DEFAULT_RESTARTS: usize = 16;
/// Default seed.
pub const DEFAULT_SEED: u64 = 1;

/// Fixed part of the default time limit (seconds).
pub const TIME_LIMIT_BASE_S: f64 = 5.0;
/// Default time limit per 1000 faces (seconds), on top of [`TIME_LIMIT_BASE_S`].
pub const TIME_LIMIT_PER_1000_FACES_S: f64 = 3.0;

/// The default time limit for a mesh of `faces` faces: 5 s + 3 s per 1000 faces. The searches
/// normally end long before it (their budgets are counted in restarts and steps, not seconds,
/// so that results do not depend on the machine); it only bounds hostile inputs.
pub fn default_time_limit(faces: usize) -> f64 {
    TIME_LIMIT_BASE_S + TIME_LIMIT_PER_1000_FACES_S * faces as f64 / 1000.0
}

/// Settings of the unfolder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnfoldOptions {
    /// Seed of the randomised search (same seed, same net).
    pub seed: u64,
    /// Number of randomised restarts of the general search (the budget).
    pub restarts: usize,
    /// Glue-tab width in mm (0 = no tabs).
    pub tab_mm: f64,
    /// Wall-clock limit of the general search in seconds (`None`: [`default_time_limit`]).
    /// When it is reached the best net found so far is returned, with a note.
    pub time_limit_s: Option<f64>,
    /// Largest piece (width, height) in mm, e.g. a sheet's printable area: the general search
    /// never joins faces into a piece that fits neither way round. `None`: no limit.
    pub max_piece_mm: Option<(f64, f64)>,
}

impl Default for UnfoldOptions {
    fn default() -> Self {
        Self {
            seed: DEFAULT_SEED,
            restarts: DEFAULT_RESTARTS,
            tab_mm: DEFAULT_TAB_MM,
            time_limit_s: None,
            max_piece_mm: None,
        }
    }
}

/// Why a mesh cannot be unfolded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnfoldError {
    /// The mesh has no faces.
    #[error("the mesh has no faces")]
    Empty,
    /// A coordinate is NaN or infinite.
    #[error("vertex {vertex} has a non-finite coordinate")]
    NonFinite { vertex: usize },
    /// A face is degenerate (zero area or fewer than 3 distinct vertices).
    #[error("face {face} is degenerate (area {area:e}); remove it or repair the mesh")]
    DegenerateFace { face: usize, area: f64 },
    /// The mesh is flat to a point or larger than [`MAX_EXTENT_MM`].
    #[error(
        "the mesh's largest side is {extent:e} mm: allowed above 0 and up to 1e5 mm (scale it, e.g. \
         with --size)"
    )]
    Extent { extent: f64 },
    /// The face kinds do not match the faces (a mesh built by hand without [`Mesh::new`]).
    #[error("the mesh has {faces} faces but {kinds} face kinds: one kind per face")]
    Kinds { faces: usize, kinds: usize },
    /// A face index is out of range.
    #[error("face {face} refers to vertex {index}, but the mesh has {vertices} vertices")]
    BadIndex {
        face: usize,
        index: usize,
        vertices: usize,
    },
}

/// Average number of grid cells a face triangle may cover (see [`grid_cell`]).
pub const GRID_COVER: f64 = 16.0;

/// The overlap grid cell: `start` (twice the median edge), doubled until the triangles' boxes
/// cover at most [`GRID_COVER`] cells per triangle (plus a constant), so that a mesh with a few
/// huge faces among small ones (a cube with one vertex pulled 1000 times its size away), or a
/// face of 300,000 corners, cannot fill memory with cells. Scale-free: it depends on the ratios
/// of sizes only.
pub fn grid_cell(local: &[Vec<DVec2>], tris: &[Vec<[usize; 3]>], start: f64) -> f64 {
    let boxes: Vec<DVec2> = local
        .iter()
        .zip(tris)
        .flat_map(|(poly, ts)| {
            ts.iter().map(move |t| {
                let (lo, hi) = geom2::bbox(t.iter().map(|&i| poly[i]));
                // Any orientation of the triangle fits in a square of its diameter.
                DVec2::splat((hi - lo).length())
            })
        })
        .collect();
    let budget = GRID_COVER * boxes.len() as f64 + 64.0;
    let mut cell = if start.is_finite() && start > 0.0 {
        start
    } else {
        boxes
            .iter()
            .map(|b| b.x)
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE)
    };
    for _ in 0..2100 {
        let cover: f64 = boxes
            .iter()
            .map(|b| (b.x / cell + 2.0) * (b.y / cell + 2.0))
            .sum();
        if cover <= budget {
            break;
        }
        cell *= 2.0;
    }
    cell
}

/// Per-face data shared by every strategy: the mesh, its topology, its dual graph, every face
/// flattened to a congruent local polygon and triangulated.
#[derive(Debug, Clone)]
pub struct Prepared<'m> {
    /// The mesh (planar faces).
    pub mesh: &'m Mesh,
    /// Its edge adjacency.
    pub topo: Topology,
    /// Its dual graph.
    pub dual: DualGraph,
    /// Each face as a congruent polygon in its own frame (counter-clockwise).
    pub local: Vec<Vec<DVec2>>,
    /// Each face's triangulation (indices into its loop).
    pub tris: Vec<Vec<[usize; 3]>>,
    /// Required number of cut edges at each vertex: ceil(angle sum / 2 pi) for interior
    /// vertices with angle sum above 2 pi, else 1 (0 on an open boundary).
    pub required_cuts: Vec<usize>,
    /// Half the overlap grids' cell size: the median edge length, raised (doubling) until the
    /// faces' triangles cover at most [`GRID_COVER`] cells each on average ([`grid_cell`]), so
    /// that grids stay linear in the faces whatever the spread of sizes.
    pub typical_edge: f64,
}

impl<'m> Prepared<'m> {
    /// Validates the mesh and prepares it.
    pub fn new(mesh: &'m Mesh) -> Result<Self, UnfoldError> {
        if mesh.faces.is_empty() {
            return Err(UnfoldError::Empty);
        }
        if mesh.kinds.len() != mesh.faces.len() {
            return Err(UnfoldError::Kinds {
                faces: mesh.faces.len(),
                kinds: mesh.kinds.len(),
            });
        }
        if let Some(v) = mesh.positions.iter().position(|p| !p.is_finite()) {
            return Err(UnfoldError::NonFinite { vertex: v });
        }
        for (f, loop_) in mesh.faces.iter().enumerate() {
            if let Some(&i) = loop_.iter().find(|&&i| i >= mesh.positions.len()) {
                return Err(UnfoldError::BadIndex {
                    face: f,
                    index: i,
                    vertices: mesh.positions.len(),
                });
            }
            let pts = mesh.face_points(f);
            let area = metrics::polygon_area(&pts);
            let d = metrics::loop_diameter(&pts);
            if loop_.len() < 3 || area <= crate::tolerance::DEGENERATE_AREA_REL * d * d {
                return Err(UnfoldError::DegenerateFace { face: f, area });
            }
        }
        let topo = Topology::new(mesh);
        let dual = DualGraph::new(mesh, &topo);
        let local: Vec<Vec<DVec2>> = (0..mesh.faces.len())
            .map(|f| flatten(&mesh.face_points(f)))
            .collect();
        let tris: Vec<Vec<[usize; 3]>> = (0..mesh.faces.len())
            .map(|f| triangulate::face_triangles(&mesh.face_points(f), &local[f]))
            .collect();
        let sums = mesh.angle_sums();
        let mut boundary = vec![false; mesh.positions.len()];
        for e in &topo.edges {
            if !e.is_manifold_consistent() {
                boundary[e.v[0]] = true;
                boundary[e.v[1]] = true;
            }
        }
        let required_cuts = (0..mesh.positions.len())
            .map(|v| {
                if boundary[v] {
                    0
                } else {
                    ((sums[v] / std::f64::consts::TAU) - 1e-9).ceil().max(1.0) as usize
                }
            })
            .collect();
        let mut lens: Vec<f64> = topo
            .edges
            .iter()
            .map(|e| mesh.positions[e.v[0]].distance(mesh.positions[e.v[1]]))
            .collect();
        lens.sort_by(f64::total_cmp);
        let median = lens.get(lens.len() / 2).copied().unwrap_or(1.0);
        let typical_edge = 0.5 * grid_cell(&local, &tris, 2.0 * median);
        Ok(Self {
            mesh,
            topo,
            dual,
            local,
            tris,
            required_cuts,
            typical_edge,
        })
    }

    /// Corner of face `f` at which vertex `v` sits.
    pub fn corner_of(&self, f: usize, v: usize) -> usize {
        self.mesh.faces[f]
            .iter()
            .position(|&x| x == v)
            .expect("vertex belongs to face")
    }

    /// Places every face given a set of fold edges (mesh edge ids) that forms a forest in the
    /// dual graph. Returns, per piece, its faces with their polygons, pieces in order of their
    /// smallest face index and faces in breadth-first order from it.
    pub fn place(&self, fold: &[bool]) -> Vec<Vec<(usize, Vec<DVec2>)>> {
        let nf = self.mesh.faces.len();
        let mut placed: Vec<Option<Vec<DVec2>>> = vec![None; nf];
        let mut pieces = Vec::new();
        for root in 0..nf {
            if placed[root].is_some() {
                continue;
            }
            let mut piece = Vec::new();
            placed[root] = Some(self.local[root].clone());
            let mut queue = VecDeque::from([root]);
            while let Some(f) = queue.pop_front() {
                let poly_f = placed[f].clone().expect("placed before queued");
                for (c, &e) in self.topo.face_edges[f].iter().enumerate() {
                    if !fold[e] {
                        continue;
                    }
                    let Some(g) = self.topo.opposite(e, f) else {
                        continue;
                    };
                    if placed[g].is_some() {
                        continue;
                    }
                    placed[g] = Some(self.attach(f, &poly_f, c, g));
                    queue.push_back(g);
                }
                piece.push((f, poly_f));
            }
            pieces.push(piece);
        }
        pieces
    }

    /// Face g's polygon placed against face f's placed polygon `poly_f` across f's loop edge
    /// starting at corner `c`; the shared endpoints are copied exactly.
    pub fn attach(&self, f: usize, poly_f: &[DVec2], c: usize, g: usize) -> Vec<DVec2> {
        let nf = poly_f.len();
        let (u, v) = (self.mesh.faces[f][c], self.mesh.faces[f][(c + 1) % nf]);
        let (pu, pv) = (poly_f[c], poly_f[(c + 1) % nf]);
        let (cu, cv) = (self.corner_of(g, u), self.corner_of(g, v));
        let lg = &self.local[g];
        let t = Rigid::mapping(lg[cu], lg[cv], pu, pv);
        let mut out: Vec<DVec2> = lg.iter().map(|&p| t.apply(p)).collect();
        out[cu] = pu;
        out[cv] = pv;
        out
    }

    /// Builds the net (without tabs) of a fold set: pieces, folds and both sides of every cut.
    pub fn net(&self, fold: &[bool]) -> Net {
        let mut net = Net::empty(self.mesh.faces.len());
        let pieces = self.place(fold);
        let mut labels: Vec<usize> = vec![0; self.topo.edges.len()];
        let mut next_label = 1;
        for (pid, piece) in pieces.into_iter().enumerate() {
            for (f, poly) in &piece {
                let n = poly.len();
                for (c, &e) in self.topo.face_edges[*f].iter().enumerate() {
                    let (a, b) = (poly[c], poly[(c + 1) % n]);
                    if fold[e] {
                        let g = self.topo.opposite(e, *f).expect("fold edges are manifold");
                        if *f < g {
                            let d = self.dual.edge(e).expect("fold edges are dual edges");
                            net.folds.push(Fold {
                                piece: pid,
                                edge: e,
                                a,
                                b,
                                faces: [*f, g],
                                angle_deg: d.fold_angle.abs().to_degrees(),
                                kind: if d.fold_angle >= 0.0 {
                                    FoldKind::Mountain
                                } else {
                                    FoldKind::Valley
                                },
                            });
                        }
                    } else {
                        if labels[e] == 0 {
                            labels[e] = next_label;
                            next_label += 1;
                        }
                        net.cuts.push(Cut {
                            edge: e,
                            piece: pid,
                            face: *f,
                            a,
                            b,
                            label: labels[e],
                        });
                    }
                }
            }
            net.pieces.push(Piece {
                id: pid,
                faces: piece
                    .into_iter()
                    .map(|(face, polygon)| NetFace { face, polygon })
                    .collect(),
                tabs: Vec::new(),
            });
        }
        net
    }

    /// Counts overlapping pairs of faces within each piece of a fold set's layout (the same
    /// test the search uses).
    pub fn count_overlaps(&self, net: &Net) -> usize {
        let cell = 2.0 * self.typical_edge;
        let mut total = 0;
        for p in &net.pieces {
            let mut grid = overlap::Grid::new(cell, overlap::OVERLAP_EPS_MM);
            let mut pairs = std::collections::BTreeSet::new();
            let shapes: Vec<(usize, Vec<overlap::Tri>)> =
                p.faces
                    .iter()
                    .map(|nf| (nf.face, self.face_tris(nf.face, &nf.polygon)))
                    .chain(
                        p.tabs.iter().enumerate().map(|(i, t)| {
                            (self.mesh.faces.len() + i, tabs::polygon_tris(&t.polygon))
                        }),
                    )
                    .collect();
            for (owner, tris) in &shapes {
                for t in tris {
                    for o in grid.all_overlaps(*t, |x| x == *owner) {
                        pairs.insert((o.min(*owner), o.max(*owner)));
                    }
                }
                for t in tris {
                    grid.insert(*owner, *t);
                }
            }
            total += pairs.len();
        }
        total
    }

    /// Triangles of face f given its placed polygon.
    pub fn face_tris(&self, f: usize, poly: &[DVec2]) -> Vec<overlap::Tri> {
        self.tris[f]
            .iter()
            .map(|t| [poly[t[0]], poly[t[1]], poly[t[2]]])
            .collect()
    }
}

/// A small deterministic PRNG (SplitMix64) for the randomised search: the same seed gives the
/// same sequence on every platform.
#[derive(Debug, Clone)]
pub struct SplitMix(u64);

impl SplitMix {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Splits every face that is not planar within `planarity_rel` (deviation relative to its
/// diameter) into triangles. Returns the new mesh (planar faces keep their order and kind;
/// the triangles of a split face take its place, in order) and the indices of the split input
/// faces.
pub fn planarize(mesh: &Mesh, planarity_rel: f64) -> (Mesh, Vec<usize>) {
    let mut out = Mesh {
        positions: mesh.positions.clone(),
        faces: Vec::with_capacity(mesh.faces.len()),
        kinds: Vec::with_capacity(mesh.faces.len()),
    };
    let mut split = Vec::new();
    for (f, loop_) in mesh.faces.iter().enumerate() {
        let pts = mesh.face_points(f);
        let dev = metrics::planarity_deviation(&pts);
        let diam = metrics::loop_diameter(&pts);
        if loop_.len() > 3 && dev > planarity_rel * diam {
            split.push(f);
            for t in crate::mesh::stl::triangulate_face(&pts) {
                out.faces.push(t.iter().map(|&c| loop_[c]).collect());
                out.kinds.push(mesh.kinds[f]);
            }
        } else {
            out.faces.push(loop_.clone());
            out.kinds.push(mesh.kinds[f]);
        }
    }
    (out, split)
}

/// Which strategy produced a net.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Strategy {
    /// The constructive tile strategy ([`tile_net`]).
    Tile,
    /// The general search ([`greedy`]).
    General,
}

/// A finished unfolding: the (planarised) mesh the net refers to and the net with tabs.
#[derive(Debug, Clone)]
pub struct Unfolding {
    /// The mesh the net's face indices refer to (input faces that were not planar are split
    /// into triangles).
    pub mesh: Mesh,
    /// The net, in mm.
    pub net: Net,
    /// Input faces that were split into triangles.
    pub split_faces: Vec<usize>,
    /// Vertices removed because they only split a straight edge ([`dissolve_collinear`]).
    pub dissolved_vertices: usize,
    /// The strategy used.
    pub strategy: Strategy,
    /// Overlapping pairs (faces and tabs) found by the final check; 0 unless the search failed.
    pub overlaps: usize,
    /// Tab placement report.
    pub tabs: tabs::TabReport,
    /// Coplanar neighbours merged into one face: for every face of [`Unfolding::mesh`], the
    /// input faces it is made of ([`coplanar`]).
    pub merged: coplanar::Merged,
    /// What the search could not do as asked (time limit reached, a face larger than the
    /// largest piece allowed, ...), one sentence each.
    pub notes: Vec<String>,
    /// True when the time limit stopped the search (the net is then the best found so far,
    /// and may depend on the machine's speed).
    pub timed_out: bool,
}

/// Most orientations [`arrange`] tries per piece (hull edges; all of them on smaller hulls).
pub const ARRANGE_ORIENTATIONS: usize = 1024;

/// Rounds of coplanar merging (each round usually finds nothing after the first).
const MERGE_PASSES: usize = 4;

/// Gap between pieces in the net's own arrangement (mm).
pub const PIECE_GAP_MM: f64 = 5.0;

/// Unfolds a mesh (coordinates in mm): the tile strategy for tile meshes, the general search
/// otherwise (and as a fallback), then tabs, then every piece turned to its smallest bounding
/// box and the pieces set side by side.
pub fn unfold(mesh: &Mesh, opts: &UnfoldOptions) -> Result<Unfolding, UnfoldError> {
    let start = std::time::Instant::now();
    check_input(mesh)?;
    let (oriented, turned) = orient::orient(mesh);
    let mesh: &Mesh = &oriented;
    let (planar, split_faces) = planarize(mesh, crate::tolerance::PLANARITY_REL);
    // Input face of every planarised face (a split face gives n - 2 triangles).
    let mut split_iter = split_faces.iter().peekable();
    let mut input_of = Vec::with_capacity(planar.faces.len());
    for (f, l) in mesh.faces.iter().enumerate() {
        let k = if split_iter.peek() == Some(&&f) {
            split_iter.next();
            l.len() - 2
        } else {
            1
        };
        input_of.extend(std::iter::repeat_n(f, k));
    }
    // Merge until nothing more merges (a face refused early may join once its neighbours
    // have), composing the origins back to input faces.
    let mut planar = planar;
    let mut origin: Vec<Vec<usize>> = input_of.iter().map(|&f| vec![f]).collect();
    for _ in 0..MERGE_PASSES {
        let (next, m) = coplanar::merge_coplanar(&planar);
        if m.groups() == 0 {
            break;
        }
        origin = m
            .origin
            .iter()
            .map(|o| {
                let mut v: Vec<usize> = o.iter().flat_map(|&f| origin[f].iter().copied()).collect();
                v.sort_unstable();
                v.dedup();
                v
            })
            .collect();
        planar = next;
    }
    let merged = coplanar::Merged { origin };
    let (planar, dissolved) = dissolve_collinear(&planar);
    let prep = Prepared::new(&planar)?;
    let mut notes = Vec::new();
    if turned > 0 {
        notes.push(format!(
            "{turned} faces were wound against their neighbours and were turned (the net and \
             the written mesh use the turned faces)"
        ));
    }
    let mut timed_out = false;
    let layouts = tile_net::unfold_tile(&prep);
    let (mut net, tabs, strategy) = if layouts.is_empty() {
        let limit = opts
            .time_limit_s
            .unwrap_or_else(|| default_time_limit(planar.faces.len()));
        let deadline = start + std::time::Duration::from_secs_f64(limit.clamp(0.0, 1e9));
        let found = greedy::search(&prep, opts, deadline);
        if found.timed_out {
            timed_out = true;
            notes.push(format!(
                "the time limit ({limit} s) stopped the search: this is the best net found so \
                 far ({} pieces) and may differ on a faster or slower machine; raise \
                 --time-limit for a complete search",
                found.pieces
            ));
        }
        notes.extend(found.notes.iter().cloned());
        let mut net = prep.net(&found.fold);
        let tabs = tabs::add_tabs(&prep, &mut net, opts.tab_mm);
        (net, tabs, Strategy::General)
    } else {
        // The best-ranked layout on which every glue tab fits (else the one missing fewest).
        // Hinges may get shorter for the sake of the tabs, but not below the strong-hinge
        // length (or the best layout's hinge, when even that is shorter).
        let floor = layouts[0].min_hinge.min(tile_net::GOOD_HINGE_MM) - tile_net::HINGE_TIE_MM;
        let mut best: Option<(Net, tabs::TabReport)> = None;
        for l in layouts.iter().filter(|l| l.min_hinge >= floor) {
            let mut net = prep.net(&l.fold);
            let t = tabs::add_tabs(&prep, &mut net, opts.tab_mm);
            let done = t.missing == 0;
            if best.as_ref().is_none_or(|(_, b)| t.missing < b.missing) {
                best = Some((net, t));
            }
            if done {
                break;
            }
        }
        let (net, t) = best.expect("at least one layout");
        (net, t, Strategy::Tile)
    };
    arrange(&mut net, opts.max_piece_mm);
    net.number_seams();
    if let Some((w, h)) = opts.max_piece_mm {
        let over = (0..net.pieces.len())
            .filter(|&p| !compact::fits(&geom2::convex_hull(&net.piece_points(p)), w, h))
            .count();
        if over > 0 {
            notes.push(format!(
                "{over} pieces (with their tabs) do not fit the largest piece allowed ({w} x {h} \
                 mm): a single face or the tile's one-piece net is larger; split them or choose \
                 a larger sheet"
            ));
        }
    }
    let overlaps = prep.count_overlaps(&net);
    drop(prep);
    Ok(Unfolding {
        mesh: planar,
        net,
        split_faces,
        dissolved_vertices: dissolved,
        strategy,
        overlaps,
        tabs,
        merged,
        notes,
        timed_out,
    })
}

/// Largest extent (mm) of a mesh the unfolder accepts: 100 m. Net coordinates stay far inside
/// the net format's limit ([`crate::net::MAX_NET_COORD_MM`]), and no size that a grid
/// is derived from can overflow.
pub const MAX_EXTENT_MM: f64 = 1.0e5;

/// Refuses meshes the unfolder cannot size anything from: no faces, face kinds that do not
/// match the faces, non-finite or bad vertex references, or an extent that is zero or beyond
/// [`MAX_EXTENT_MM`].
fn check_input(mesh: &Mesh) -> Result<(), UnfoldError> {
    if mesh.faces.is_empty() {
        return Err(UnfoldError::Empty);
    }
    if mesh.kinds.len() != mesh.faces.len() {
        return Err(UnfoldError::Kinds {
            faces: mesh.faces.len(),
            kinds: mesh.kinds.len(),
        });
    }
    if let Some(v) = mesh.positions.iter().position(|p| !p.is_finite()) {
        return Err(UnfoldError::NonFinite { vertex: v });
    }
    let (lo, hi) = mesh.bounds().ok_or(UnfoldError::Empty)?;
    let extent = (hi - lo).max_element();
    if !(extent > 0.0 && extent <= MAX_EXTENT_MM) {
        return Err(UnfoldError::Extent { extent });
    }
    Ok(())
}

/// Turns every piece to the orientation of its smallest-area bounding box (landscape) and
/// places the pieces left to right, bottoms aligned at y = 0, [`PIECE_GAP_MM`] apart.
/// With `max_piece` (width, height in mm), orientations in which the piece fits that box
/// (either way round) come first.
pub fn arrange(net: &mut Net, max_piece: Option<(f64, f64)>) {
    let mut x = 0.0;
    for pid in 0..net.pieces.len() {
        let hull = geom2::convex_hull(&net.piece_points(pid));
        let mut best = (true, f64::INFINITY, 0.0);
        // Every hull edge's orientation (at most ARRANGE_ORIENTATIONS of them, evenly spread,
        // so that a hull of 300,000 corners costs O(n), not O(n^2)).
        let step = hull.len().div_ceil(ARRANGE_ORIENTATIONS).max(1);
        for i in (0..hull.len()).step_by(step) {
            let d = hull[(i + 1) % hull.len()] - hull[i];
            let ang = -d.y.atan2(d.x);
            let r = Rigid::rotation(ang);
            let (lo, hi) = geom2::bbox(hull.iter().map(|&p| r.apply(p)));
            let (w, h) = (hi.x - lo.x, hi.y - lo.y);
            let a = w * h;
            let misfit = max_piece.is_some_and(|(mw, mh)| !compact::box_fits(w, h, mw, mh));
            // Prefer landscape among equal areas.
            let ang = if h > w {
                ang + std::f64::consts::FRAC_PI_2
            } else {
                ang
            };
            if (misfit, a) < (best.0, best.1 - 1e-9) {
                best = (misfit, a, ang);
            }
        }
        let best = (best.1, best.2);
        let r = Rigid::rotation(best.1);
        let (lo, hi) = geom2::bbox(hull.iter().map(|&p| r.apply(p)));
        let t = Rigid {
            rot: r.rot,
            t: DVec2::new(x - lo.x, -lo.y),
        };
        net.transform_piece(pid, |p| t.apply(p));
        x += hi.x - lo.x + PIECE_GAP_MM;
    }
}

/// Removes vertices that only sit on a straight edge between two faces: vertices with exactly
/// two incident edges that are collinear (sine of the turn below
/// [`crate::tolerance::COLLINEAR_SIN`]). Such a vertex splits one hinge into two collinear
/// edges, so that folding one makes the other a slit with no room for a tab. Faces keep their
/// order; unused vertices are dropped and the rest renumbered. Returns the mesh and the number
/// of vertices removed.
pub fn dissolve_collinear(mesh: &Mesh) -> (Mesh, usize) {
    let topo = Topology::new(mesh);
    let mut degree = vec![0usize; mesh.positions.len()];
    let mut manifold = vec![true; mesh.positions.len()];
    for e in &topo.edges {
        for &v in &e.v {
            degree[v] += 1;
            manifold[v] &= e.is_manifold_consistent();
        }
    }
    let straight = |f: &[usize], c: usize| -> bool {
        let n = f.len();
        let p = mesh.positions[f[c]];
        let d0 = p - mesh.positions[f[(c + n - 1) % n]];
        let d1 = mesh.positions[f[(c + 1) % n]] - p;
        d0.dot(d1) > 0.0
            && d0.cross(d1).length() <= crate::tolerance::COLLINEAR_SIN * d0.length() * d1.length()
    };
    let mut remove = vec![false; mesh.positions.len()];
    for (f, loop_) in mesh.faces.iter().enumerate() {
        let _ = f;
        for c in 0..loop_.len() {
            let v = loop_[c];
            if degree[v] == 2 && manifold[v] && straight(loop_, c) {
                remove[v] = true;
            }
        }
    }
    // Both faces around the vertex must see it as straight, and no face may drop below 3.
    for loop_ in &mesh.faces {
        for c in 0..loop_.len() {
            if remove[loop_[c]] && !straight(loop_, c) {
                remove[loop_[c]] = false;
            }
        }
    }
    let mut faces: Vec<Vec<usize>> = mesh
        .faces
        .iter()
        .map(|l| l.iter().copied().filter(|&v| !remove[v]).collect())
        .collect();
    if faces.iter().any(|l| l.len() < 3) {
        return (mesh.clone(), 0);
    }
    let mut map = vec![usize::MAX; mesh.positions.len()];
    let mut positions = Vec::new();
    for l in &mut faces {
        for v in l.iter_mut() {
            if map[*v] == usize::MAX {
                map[*v] = positions.len();
                positions.push(mesh.positions[*v]);
            }
            *v = map[*v];
        }
    }
    let removed = remove.iter().filter(|&&r| r).count();
    (
        Mesh {
            positions,
            faces,
            kinds: mesh.kinds.clone(),
        },
        removed,
    )
}
