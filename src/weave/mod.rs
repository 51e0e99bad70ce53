//! Weave layouts: what builders make with the tiles.
//!
//! Data flow: a [`WeaveSpec`] (pattern, layout, grid, sizes) and a [`Tile`] go in, a [`Weave`]
//! comes out: every placed tile with its thread, over/under state, type and rigid transform,
//! and the distinct tile types. The modules:
//! - [`pattern`]: the period matrix and every notation users write;
//! - [`hang`]: the hang-together test and its liftable-set witness;
//! - [`hexa`]: the hexahedral mapping of the cube tile into a general cell;
//! - [`layout`]: the planar slab, the cylinder and the height field;
//! - [`types`]: recognising identical tiles up to a proper rigid motion;
//! - [`placements`]: the files (`assembly.obj`/`.mtl`, `types/*.obj`, `placements.json`,
//!   documented in `docs/layout-format.md`).
//!
//! The layer sits beside `sheets`, above `tile`, `mesh` and `unfold`; it never prints.

pub mod hang;
pub mod hexa;
pub mod layout;
pub mod pattern;
pub mod placements;
pub mod types;

pub use layout::{LayoutKind, Surface, WeaveSpec, build};
pub use pattern::{Pattern, PatternError};

use crate::mesh::Mesh;
use crate::params::ParamError;
use glam::DMat4;

/// Which thread a tile belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Thread {
    /// Runs along y (one per column).
    Warp,
    /// Runs along x (one per row).
    Weft,
}

impl Thread {
    /// "warp" or "weft".
    pub fn name(self) -> &'static str {
        match self {
            Thread::Warp => "warp",
            Thread::Weft => "weft",
        }
    }
}

/// A distinct tile shape.
#[derive(Debug, Clone, PartialEq)]
pub struct TileType {
    /// A, B, ..., Z, AA, ...
    pub label: String,
    /// The shape in its own frame (mm; see docs/layout-format.md).
    pub mesh: Mesh,
    /// Number of placed tiles of this type.
    pub count: usize,
    /// Volume in mm^3.
    pub volume_mm3: f64,
    /// The label of an earlier type whose mirror image this one is (not properly congruent).
    pub mirror_of: Option<String>,
}

/// One placed tile.
#[derive(Debug, Clone, PartialEq)]
pub struct Placed {
    /// Grid row (weft index).
    pub row: usize,
    /// Grid column (warp index).
    pub col: usize,
    /// Its thread.
    pub thread: Thread,
    /// True when its thread is over at this cell (upper side of the slab, outer side of a
    /// cylinder).
    pub over: bool,
    /// Index into [`Weave::types`].
    pub type_index: usize,
    /// The proper rigid motion mapping the type's mesh onto this tile (column vectors).
    pub transform: DMat4,
    /// The tile in place (mm), with the type's vertex numbering and faces.
    pub mesh: Mesh,
}

impl Placed {
    /// The OBJ object name `tile-R-C-warp` / `tile-R-C-weft`.
    pub fn object(&self) -> String {
        format!("tile-{}-{}-{}", self.row, self.col, self.thread.name())
    }
}

/// A built weave.
#[derive(Debug, Clone, PartialEq)]
pub struct Weave {
    /// What was asked for.
    pub spec: WeaveSpec,
    /// Cell edge in mm (along x; the tile's size).
    pub cell_mm: f64,
    /// Slab thickness (height field: 2T) or radial depth (cylinder), mm.
    pub thickness_mm: f64,
    /// Cylinder: distance from the axis to the cell centres, mm.
    pub radius_mm: Option<f64>,
    /// The hang-together verdict of the pattern.
    pub verdict: hang::Verdict,
    /// The distinct tile types.
    pub types: Vec<TileType>,
    /// Every placed tile, row by row, column by column, warp before weft.
    pub tiles: Vec<Placed>,
}

/// Why a weave could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WeaveError {
    /// A value out of range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The pattern spec is malformed.
    #[error(transparent)]
    Pattern(#[from] PatternError),
    /// The design falls apart and the user did not allow it.
    #[error(
        "pattern = {spec:?} falls apart (warps {warps:?} and wefts {wefts:?} of each period can be \
         lifted off); allowed: a design that hangs together, or --allow-falling-apart / \
         allow_falling_apart = true"
    )]
    FallsApart {
        /// The spec.
        spec: String,
        /// Liftable warps.
        warps: Vec<usize>,
        /// Liftable wefts.
        wefts: Vec<usize>,
    },
    /// A cell of the layout is invalid.
    #[error(
        "cell (row {row}, column {col}): {source}; allowed: a gentler surface or a thicker slab"
    )]
    Cell {
        /// Grid row.
        row: usize,
        /// Grid column.
        col: usize,
        /// What is wrong.
        source: hexa::HexaError,
    },
    /// The tile could not be built.
    #[error(transparent)]
    Tile(#[from] crate::tile::TileError),
    /// The height-field surface could not be read.
    #[error("{0}")]
    Surface(String),
}

/// Progress of long work, reported by the library (which never prints) to whoever listens.
pub trait Progress: Sync {
    /// A stage with `total` steps begins.
    fn start(&self, stage: &str, total: u64);
    /// `n` more steps are done.
    fn advance(&self, n: u64);
    /// The stage is finished.
    fn finish(&self);
}

/// A [`Progress`] that ignores everything.
pub struct NoProgress;

impl Progress for NoProgress {
    fn start(&self, _: &str, _: u64) {}
    fn advance(&self, _: u64) {}
    fn finish(&self) {}
}
