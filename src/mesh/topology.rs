//! Edge adjacency of a polygon mesh: every undirected edge once, with a stable id, and the
//! face corners that use it.
//!
//! Edge ids are assigned in order of first use (faces in order, corners in loop order), so
//! they are deterministic for a given mesh. A closed 2-manifold has exactly two uses per edge,
//! in opposite directions when the orientation is consistent.

use super::Mesh;
use std::collections::HashMap;

/// Index of an undirected edge in [`Topology::edges`].
pub type EdgeId = usize;

/// One use of an edge by a face: the face and the corner whose loop edge goes from
/// `faces[face][corner]` to `faces[face][corner + 1]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EdgeUse {
    /// The face.
    pub face: usize,
    /// The corner at which the loop edge starts.
    pub corner: usize,
    /// True when the face traverses the edge from `v[0]` to `v[1]`.
    pub forward: bool,
}

/// An undirected edge.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Edge {
    /// Endpoints, in the direction of the first face that uses the edge.
    pub v: [usize; 2],
    /// The face corners that use the edge.
    pub uses: Vec<EdgeUse>,
}

impl Edge {
    /// True when exactly two faces use the edge in opposite directions.
    pub fn is_manifold_consistent(&self) -> bool {
        self.uses.len() == 2 && self.uses[0].forward != self.uses[1].forward
    }
}

/// The edges of a mesh and, for every face corner, the edge it starts.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Topology {
    /// All undirected edges.
    pub edges: Vec<Edge>,
    /// `face_edges[f][c]` is the edge from corner c to corner c + 1 of face f.
    pub face_edges: Vec<Vec<EdgeId>>,
}

impl Topology {
    /// Builds the adjacency. Degenerate loop edges (a vertex repeated consecutively) still get
    /// an edge record, so that nothing is lost silently; [`super::check`] reports them.
    pub fn new(mesh: &Mesh) -> Self {
        let mut index: HashMap<(usize, usize), EdgeId> = HashMap::new();
        let mut edges: Vec<Edge> = Vec::new();
        let mut face_edges = Vec::with_capacity(mesh.faces.len());
        for (f, loop_) in mesh.faces.iter().enumerate() {
            let n = loop_.len();
            let mut fe = Vec::with_capacity(n);
            for c in 0..n {
                let (a, b) = (loop_[c], loop_[(c + 1) % n]);
                let key = (a.min(b), a.max(b));
                let id = *index.entry(key).or_insert_with(|| {
                    edges.push(Edge {
                        v: [a, b],
                        uses: Vec::new(),
                    });
                    edges.len() - 1
                });
                let forward = edges[id].v[0] == a;
                edges[id].uses.push(EdgeUse {
                    face: f,
                    corner: c,
                    forward,
                });
                fe.push(id);
            }
            face_edges.push(fe);
        }
        Self { edges, face_edges }
    }

    /// The other face across edge `e` from face `f`, when the edge has exactly two uses.
    pub fn opposite(&self, e: EdgeId, f: usize) -> Option<usize> {
        let u = &self.edges[e].uses;
        match u.as_slice() {
            [x, y] if x.face == f => Some(y.face),
            [x, y] if y.face == f => Some(x.face),
            _ => None,
        }
    }

    /// True when every edge has two uses in opposite directions (closed, oriented manifold
    /// along edges).
    pub fn is_closed_oriented(&self) -> bool {
        self.edges.iter().all(Edge::is_manifold_consistent)
    }
}
