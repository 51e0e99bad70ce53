//! The net: a flat layout of a mesh's faces in pieces, with folds, cuts and glue tabs.
//!
//! Coordinates are mm in the plane, y up; every face polygon is a congruent copy of its 3D face
//! seen from the outside of the solid, listing the face's vertices in the same cyclic order as
//! the mesh (so polygons are counter-clockwise). Within a piece, faces joined by a fold share
//! their edge's endpoints exactly. Every cut edge appears twice in `cuts` (once per side) with
//! the same `edge` id; a glue tab sits on exactly one of the two sides.
//!
//! The JSON form (schema `wovenfold-net`, version [`NET_SCHEMA_VERSION`]) is documented in
//! `docs/net-format.md`.

use glam::DVec2;
use serde::{Deserialize, Serialize};

pub mod seams;
mod validate;
pub use seams::{Seam, match_text, number_seams};
pub use validate::{MAX_NET_COORD_MM, NetError, validate};

/// Version of the net JSON schema.
pub const NET_SCHEMA_VERSION: u32 = 1;

/// One face placed in the plane.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NetFace {
    /// Index of the face in the mesh (and in the OBJ written beside the net).
    pub face: usize,
    /// The face's vertices in the plane, same cyclic order as the mesh face.
    pub polygon: Vec<DVec2>,
}

/// A glue tab on one side of a cut edge.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tab {
    /// The mesh edge id of the cut edge it is glued along.
    pub edge: usize,
    /// The face whose side of the cut carries the tab.
    pub face: usize,
    /// The tab outline (counter-clockwise), starting at the cut edge's endpoints.
    pub polygon: Vec<DVec2>,
}

/// A connected piece of the net.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Piece {
    /// Piece number (0-based, equal to its index).
    pub id: usize,
    /// The faces of the piece.
    pub faces: Vec<NetFace>,
    /// The glue tabs of the piece.
    pub tabs: Vec<Tab>,
}

/// Mountain or valley, seen from the printed (outside) face.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FoldKind {
    /// The crease points towards the viewer (a convex edge of the solid).
    Mountain,
    /// The crease points away from the viewer (a reflex edge of the solid).
    Valley,
}

/// A fold line inside a piece.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fold {
    /// The piece it is in.
    pub piece: usize,
    /// The mesh edge id.
    pub edge: usize,
    /// Endpoints in the plane.
    pub a: DVec2,
    /// Endpoints in the plane.
    pub b: DVec2,
    /// The two faces it joins.
    pub faces: [usize; 2],
    /// Fold angle in degrees (0 = flat, 90 = a cube edge), always >= 0.
    pub angle_deg: f64,
    /// Mountain or valley.
    pub kind: FoldKind,
}

/// One side of a cut edge on the outline of a piece.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cut {
    /// The mesh edge id (shared by both sides of the cut).
    pub edge: usize,
    /// The piece this side is in.
    pub piece: usize,
    /// The face this side belongs to.
    pub face: usize,
    /// Endpoints in the plane, in the face's loop order.
    pub a: DVec2,
    /// Endpoints in the plane, in the face's loop order.
    pub b: DVec2,
    /// Edge-match number printed on both sides of the seam (1-based, per net): the `number` of
    /// the [`Seam`] this side belongs to; 0 on an open-boundary edge (no partner, no number).
    pub label: usize,
}

/// A whole net.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Net {
    /// Always "wovenfold-net".
    pub schema: String,
    /// [`NET_SCHEMA_VERSION`].
    pub version: u32,
    /// Always "mm".
    pub units: String,
    /// Number of faces of the mesh.
    pub mesh_faces: usize,
    /// The pieces.
    pub pieces: Vec<Piece>,
    /// The folds.
    pub folds: Vec<Fold>,
    /// The cuts (every cut edge twice).
    pub cuts: Vec<Cut>,
    /// The glued seams and their numbers ([`seams`]); computed on reading when absent.
    #[serde(default)]
    pub seams: Vec<Seam>,
    /// The name of the part the net makes, with its parameters (`warp a0.8 b0.5 n0 50mm`);
    /// printed on every part of the sheets. Empty when unknown.
    #[serde(default)]
    pub name: String,
}

impl Net {
    /// An empty net for a mesh with `mesh_faces` faces.
    pub fn empty(mesh_faces: usize) -> Self {
        Self {
            schema: "wovenfold-net".into(),
            version: NET_SCHEMA_VERSION,
            units: "mm".into(),
            mesh_faces,
            pieces: Vec::new(),
            folds: Vec::new(),
            cuts: Vec::new(),
            seams: Vec::new(),
            name: String::new(),
        }
    }

    /// Numbers the seams ([`number_seams`]) and writes each side's number into its `label`.
    pub fn number_seams(&mut self) {
        self.seams = number_seams(self);
        let labels = seams::labels_of(&self.seams, self.cuts.len());
        for (c, l) in self.cuts.iter_mut().zip(labels) {
            c.label = l;
        }
    }

    /// The seams: the stored ones, or (for a net built by hand and not numbered yet) a fresh
    /// numbering.
    pub fn seams_or_numbered(&self) -> std::borrow::Cow<'_, [Seam]> {
        if self.seams.is_empty() && !self.cuts.is_empty() {
            std::borrow::Cow::Owned(number_seams(self))
        } else {
            std::borrow::Cow::Borrowed(&self.seams)
        }
    }

    /// Pretty JSON text (deterministic: field order fixed, floats in shortest round-trip form).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a net always serialises")
    }

    /// Parses a net from JSON and validates it ([`validate`]: schema, units, references,
    /// coordinates, simple polygons) before anything is drawn from it.
    pub fn from_json(text: &str) -> Result<Self, NetError> {
        let text = crate::text::normalize(text);
        let mut net: Net =
            serde_json::from_str(&text).map_err(|e| NetError::Json(e.to_string()))?;
        validate(&net)?;
        if net.seams.is_empty() && !net.cuts.is_empty() {
            // Written before `seams` existed: number it the same way the unfolder does.
            net.number_seams();
        }
        Ok(net)
    }

    /// Bounding box of everything (faces and tabs): (min, max). `None` for an empty net.
    pub fn bounds(&self) -> Option<(DVec2, DVec2)> {
        let pts = self.pieces.iter().flat_map(|p| {
            p.faces
                .iter()
                .flat_map(|f| f.polygon.iter())
                .chain(p.tabs.iter().flat_map(|t| t.polygon.iter()))
        });
        let mut it = pts.peekable();
        it.peek()?;
        Some(it.fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        ))
    }

    /// Length of the shortest fold (mm); `None` without folds.
    pub fn min_hinge(&self) -> Option<f64> {
        self.folds
            .iter()
            .map(|f| f.a.distance(f.b))
            .min_by(f64::total_cmp)
    }

    /// Total length of cut outline (mm): every cut side counted once.
    pub fn cut_length(&self) -> f64 {
        self.cuts.iter().map(|c| c.a.distance(c.b)).sum()
    }
}

impl Net {
    /// Applies a rigid motion to everything of piece `pid` (faces, tabs, folds, cuts).
    pub fn transform_piece(&mut self, pid: usize, f: impl Fn(DVec2) -> DVec2) {
        let p = &mut self.pieces[pid];
        for face in &mut p.faces {
            face.polygon.iter_mut().for_each(|q| *q = f(*q));
        }
        for tab in &mut p.tabs {
            tab.polygon.iter_mut().for_each(|q| *q = f(*q));
        }
        for fold in self.folds.iter_mut().filter(|x| x.piece == pid) {
            fold.a = f(fold.a);
            fold.b = f(fold.b);
        }
        for cut in self.cuts.iter_mut().filter(|x| x.piece == pid) {
            cut.a = f(cut.a);
            cut.b = f(cut.b);
        }
    }

    /// All points of piece `pid` (faces and tabs).
    pub fn piece_points(&self, pid: usize) -> Vec<DVec2> {
        let p = &self.pieces[pid];
        p.faces
            .iter()
            .flat_map(|f| f.polygon.iter().copied())
            .chain(p.tabs.iter().flat_map(|t| t.polygon.iter().copied()))
            .collect()
    }
}
