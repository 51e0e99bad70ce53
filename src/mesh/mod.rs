//! The polygon mesh: f64 positions and faces as vertex-index loops, with a kind per face.
//!
//! Invariants of a valid mesh (checked by [`check`], not enforced by the type, so that
//! imported meshes can be inspected): every index is in range; faces have at least three
//! distinct vertices, listed counter-clockwise seen from outside (outward normal by the
//! right-hand rule). Topology (shared edges with stable ids) lives in [`topology`], apart from
//! the geometry.

pub mod check;
pub mod metrics;
pub mod obj;
pub mod planar;
pub mod stl;
pub mod topology;

use glam::{DMat3, DVec3};
use serde::{Deserialize, Serialize};

pub use check::{CheckOptions, MeshReport};
pub use topology::{EdgeId, Topology};

/// A face of the cell (the cube, or a hexahedral cell mapped from it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum CellFace {
    /// x = +1
    PosX,
    /// x = -1
    NegX,
    /// y = +1
    PosY,
    /// y = -1
    NegY,
    /// z = +1 (top)
    PosZ,
    /// z = -1 (bottom)
    NegZ,
}

impl CellFace {
    /// All six, in a fixed order.
    pub const ALL: [CellFace; 6] = [
        CellFace::PosX,
        CellFace::NegX,
        CellFace::PosY,
        CellFace::NegY,
        CellFace::PosZ,
        CellFace::NegZ,
    ];

    /// Outward unit normal of the cube face.
    pub fn normal(self) -> DVec3 {
        match self {
            CellFace::PosX => DVec3::X,
            CellFace::NegX => DVec3::NEG_X,
            CellFace::PosY => DVec3::Y,
            CellFace::NegY => DVec3::NEG_Y,
            CellFace::PosZ => DVec3::Z,
            CellFace::NegZ => DVec3::NEG_Z,
        }
    }

    /// The cube face whose outward normal is `n` (an axis direction), if any.
    pub fn from_normal(n: DVec3) -> Option<CellFace> {
        CellFace::ALL.into_iter().find(|f| f.normal() == n)
    }

    /// Short name: "+x", "-z", ...
    pub fn name(self) -> &'static str {
        match self {
            CellFace::PosX => "+x",
            CellFace::NegX => "-x",
            CellFace::PosY => "+y",
            CellFace::NegY => "-y",
            CellFace::PosZ => "+z",
            CellFace::NegZ => "-z",
        }
    }
}

/// What a face is part of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum FaceKind {
    /// Part of the cell's boundary (a region of one cube face).
    Boundary(CellFace),
    /// Part of the saddle interface between the two tiles of a cell (a fan face at the centre).
    Interface,
    /// Anything else (imported meshes).
    Other,
}

/// A polygon mesh with f64 positions.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Faces as loops of vertex indices, counter-clockwise seen from outside.
    pub faces: Vec<Vec<usize>>,
    /// The kind of each face (same length as `faces`).
    pub kinds: Vec<FaceKind>,
}

impl Mesh {
    /// A mesh from positions and faces; every face gets [`FaceKind::Other`].
    pub fn new(positions: Vec<DVec3>, faces: Vec<Vec<usize>>) -> Self {
        let kinds = vec![FaceKind::Other; faces.len()];
        Self {
            positions,
            faces,
            kinds,
        }
    }

    /// The axis-aligned cube `[0, edge]^3`: 8 vertices, 6 quads, outward-oriented.
    pub fn cube(edge: f64) -> Self {
        let positions = (0..8)
            .map(|i| {
                let (x, y) = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)][i % 4];
                DVec3::new(x, y, (i / 4) as f64) * edge
            })
            .collect();
        let faces = vec![
            vec![0, 3, 2, 1],
            vec![4, 5, 6, 7],
            vec![0, 1, 5, 4],
            vec![1, 2, 6, 5],
            vec![2, 3, 7, 6],
            vec![3, 0, 4, 7],
        ];
        Self::new(positions, faces)
    }

    /// Number of faces.
    pub fn face_count(&self) -> usize {
        self.faces.len()
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// The positions of a face's vertices, in loop order.
    pub fn face_points(&self, f: usize) -> Vec<DVec3> {
        self.faces[f].iter().map(|&v| self.positions[v]).collect()
    }

    /// Applies a linear map to every position. A map with negative determinant reverses every
    /// face loop so that faces stay outward-oriented.
    pub fn transformed(&self, m: DMat3) -> Mesh {
        let mut out = self.clone();
        for p in &mut out.positions {
            *p = m * *p;
        }
        if m.determinant() < 0.0 {
            for f in &mut out.faces {
                f.reverse();
            }
        }
        out
    }

    /// Scales every position by `s` (> 0) about the origin.
    pub fn scaled(&self, s: f64) -> Mesh {
        self.transformed(DMat3::from_diagonal(DVec3::splat(s)))
    }

    /// Translates every position by `t`.
    pub fn translated(&self, t: DVec3) -> Mesh {
        let mut out = self.clone();
        for p in &mut out.positions {
            *p += t;
        }
        out
    }

    /// The axis-aligned bounding box (min, max); `None` for a mesh without vertices.
    pub fn bounds(&self) -> Option<(DVec3, DVec3)> {
        let first = *self.positions.first()?;
        Some(
            self.positions
                .iter()
                .fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p))),
        )
    }
}
