//! The face-adjacency (dual) graph of a mesh as a petgraph graph: faces are nodes, shared
//! edges are graph edges carrying the mesh edge id, its length, its fold angle and its kind.

use crate::mesh::{FaceKind, Mesh, Topology};
use glam::DVec3;
use petgraph::graph::{NodeIndex, UnGraph};
use serde::Serialize;

/// What a shared edge is, for tiles (imported meshes have only [`EdgeKind::Other`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EdgeKind {
    /// Between two cube-boundary regions on different cube faces.
    CubeEdge,
    /// Between a cube-boundary region and an interface face (an edge of the boundary curve).
    CurveEdge,
    /// Between two interface faces (a segment from the centre to a curve point).
    Spoke,
    /// Anything else.
    Other,
}

/// Data of a dual edge.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DualEdge {
    /// The mesh edge id (see [`Topology`]).
    pub edge: usize,
    /// Edge length (mesh units).
    pub length: f64,
    /// Fold angle in radians: 0 for coplanar faces, positive for a convex edge (a mountain fold
    /// seen from outside), negative for a reflex edge (a valley fold).
    pub fold_angle: f64,
    /// Interior dihedral angle in radians, in (0, 2 pi).
    pub dihedral: f64,
    /// The edge's kind.
    pub kind: EdgeKind,
}

/// The dual graph: node weight = face index, edge weight = [`DualEdge`].
#[derive(Debug, Clone)]
pub struct DualGraph {
    /// The petgraph graph. Node i is face i.
    pub graph: UnGraph<usize, DualEdge>,
    /// For every mesh edge, its dual edge index when it joins exactly two faces consistently.
    pub of_edge: Vec<Option<petgraph::graph::EdgeIndex>>,
}

impl DualGraph {
    /// Builds the dual graph. Boundary, non-manifold and inconsistently oriented edges get no
    /// dual edge (they can only be cut).
    pub fn new(mesh: &Mesh, topo: &Topology) -> Self {
        let mut graph = UnGraph::with_capacity(mesh.faces.len(), topo.edges.len());
        for f in 0..mesh.faces.len() {
            graph.add_node(f);
        }
        let normals: Vec<DVec3> = (0..mesh.faces.len())
            .map(|f| mesh.face_normal(f).unwrap_or(DVec3::Z))
            .collect();
        let mut of_edge = vec![None; topo.edges.len()];
        for (id, e) in topo.edges.iter().enumerate() {
            if !e.is_manifold_consistent() {
                continue;
            }
            let (f, g) = (e.uses[0].face, e.uses[1].face);
            if f == g {
                continue;
            }
            let (pa, pb) = (mesh.positions[e.v[0]], mesh.positions[e.v[1]]);
            let fold = fold_angle(mesh, &normals, f, g, pa);
            let kind = match (mesh.kinds[f], mesh.kinds[g]) {
                (FaceKind::Boundary(x), FaceKind::Boundary(y)) if x != y => EdgeKind::CubeEdge,
                (FaceKind::Boundary(_), FaceKind::Interface)
                | (FaceKind::Interface, FaceKind::Boundary(_)) => EdgeKind::CurveEdge,
                (FaceKind::Interface, FaceKind::Interface) => EdgeKind::Spoke,
                _ => EdgeKind::Other,
            };
            let idx = graph.add_edge(
                NodeIndex::new(f),
                NodeIndex::new(g),
                DualEdge {
                    edge: id,
                    length: pa.distance(pb),
                    fold_angle: fold,
                    dihedral: std::f64::consts::PI - fold,
                    kind,
                },
            );
            of_edge[id] = Some(idx);
        }
        Self { graph, of_edge }
    }

    /// The dual edge data of mesh edge `e`, if it is foldable.
    pub fn edge(&self, e: usize) -> Option<&DualEdge> {
        self.of_edge[e].map(|i| &self.graph[i])
    }
}

/// Signed fold angle across an edge between faces f and g (see [`DualEdge::fold_angle`]).
fn fold_angle(mesh: &Mesh, normals: &[DVec3], f: usize, g: usize, on_edge: DVec3) -> f64 {
    let (nf, ng) = (normals[f], normals[g]);
    let ang = nf.angle_between(ng);
    // Convex when g's far vertex lies behind f's plane.
    let far = mesh.faces[g]
        .iter()
        .map(|&v| (mesh.positions[v] - on_edge).dot(nf))
        .fold(0.0_f64, |acc, d| if d.abs() > acc.abs() { d } else { acc });
    if far <= 0.0 { ang } else { -ang }
}
