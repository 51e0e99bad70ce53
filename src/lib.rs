//! # wovenfold
//!
//! A fabrication toolchain for foldable congruent woven tiles: parameters in, a build kit out.
//!
//! The pipeline is a data flow, one module per stage:
//!
//! ```text
//! TileParams -> BoundaryCurve -> Tile (Mesh) -> Net -> Sheets -> files
//! ```
//!
//! - [`params`]: validated tile parameters (a, b, smoothing, size).
//! - [`curve`]: the control polygon, its subdivision, the ray projection onto the cube and the
//!   edge points: the boundary curve between the two tiles on the cube surface.
//! - [`tile`]: the warp tile, the weft tile (M applied to the warp tile) and the cell, as
//!   closed, outward-oriented polygon meshes.
//! - [`mesh`]: the polygon mesh type, its adjacency, measurements, validity checks, OBJ and STL.
//! - [`job`]: the TOML job that drives `wovenfold build`.
//! - [`output`]: atomic, deterministic file writing (single files and whole kit folders).
//! - [`text`]: text input normalisation (byte order mark, line endings) for the parsers.
//! - [`weave`]: weave patterns, the hang-together test and the planar, cylinder and
//!   height-field layouts (consumers of tiles).
//! - [`assembly`]: the assembly instructions (`assembly.pdf`: cover, folding, pattern map,
//!   steps, magnets), a consumer of weave layouts, nets and sheets, drawn with [`render`].
//! - [`render`]: every picture the tool draws (placed tiles with hidden surfaces removed,
//!   the documentation figures, net previews, the loft's layer preview), as SVG, PNG and
//!   PDF. It consumes the stages above it and none of them imports it.
//!
//! ## Conventions (units, orientation, tolerances)
//!
//! - **Units.** Geometry is constructed on the unit cell `[-1, 1]^3` (one cell edge = 2 units)
//!   and scaled to millimetres once, by [`tile::Tile::scaled`]. Everything written to a file is
//!   in mm (OBJ, STL, net JSON, SVG); PDF output uses points computed from mm (1 pt = 25.4/72 mm).
//! - **Axes.** Warp threads run along y, weft threads along x, z is up.
//! - **Orientation.** Mesh faces list their vertices counter-clockwise seen from outside the
//!   solid (right-hand rule gives the outward normal). Every tile mesh is closed and
//!   consistently oriented.
//! - **Tolerances** are named constants in [`tolerance`], each with its unit and the reason for
//!   its value. Exact predicates (the `robust` crate) are used where a sign decides topology.
#![forbid(unsafe_code)]

pub mod assembly;
pub mod curve;
pub mod job;
pub mod loft;
pub mod magnets;
pub mod mesh;
pub mod net;
pub mod output;
pub mod params;
pub mod render;
pub mod sheets;
pub mod text;
pub mod tile;
pub mod tolerance;
pub mod unfold;
pub mod weave;

/// The documentation figures live in [`render::figures`]; this is their earlier path.
pub use render::figures;
/// The net preview lives in [`render::net`]; this is its earlier path.
pub use render::net as preview;

pub use curve::BoundaryCurve;
pub use mesh::Mesh;
pub use params::{Part, Scheme, Smoothing, TileParams};
pub use tile::Tile;
