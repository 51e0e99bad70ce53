//! Every picture the tool draws: placed tiles seen from a chosen direction with hidden
//! surfaces removed, the documentation figures, the pictures of the assembly sheets, the net
//! previews and the loft's layer preview.
//!
//! Data flow:
//!
//! ```text
//! placements.json + types/*.obj | OBJ | Mesh  ->  Scene (3D polygons, a paint each)
//!   -> Render (a View, a BSP tree: fragments in back-to-front order)
//!   -> Canvas (2D fills, strokes, texts in mm, y down)  ->  SVG | PNG | PDF operations
//! ```
//!
//! - [`scene`]: the [`Scene`] of planar polygons, built from a mesh, an OBJ file or a weave's
//!   `placements.json` with its type meshes; [`paint`]: colours (warp and weft share the
//!   constants of `assembly.mtl`), shading, highlighting.
//! - [`view`]: the orthographic [`View`] (isometric, top, or any direction).
//! - [`bsp`]: hidden-surface removal by a binary space partitioning tree: polygons are split
//!   where they cross a partitioning plane (so cyclic overlaps are resolved) and drawn back
//!   to front. Side tests use exact orientation predicates (`robust::orient3d`) on the input
//!   points; [`triangulate`] cuts faces into triangles by ear clipping (`robust::orient2d`).
//! - [`canvas`]: the 2D [`Canvas`] every writer renders; [`shapes`]: circles, arcs and
//!   arrows built as lyon paths and flattened with [`shapes::TOLERANCE_MM`].
//! - [`svg`], [`png`], [`pdf`]: the writers (svg crate; resvg; printpdf operations).
//! - [`figures`]: the documentation figures (strip view, tile views).
//! - [`net`]: the quick-look SVG of a net (`net-preview.svg`, `nets/*-preview.svg`), laid out
//!   by the sheets' nester; [`loft`]: the loft's layer preview (`layers-preview.svg`).
//!
//! Layering: `render` imports the stages it draws (mesh, tile, weave, net, unfold, sheets,
//! loft); none of them imports `render`. Its consumers are `assembly` (the assembly sheets)
//! and the CLI.
//!
//! Units: mm on the canvas, y pointing down (the SVG convention); the PDF writer flips y and
//! converts to points (1 pt = 25.4/72 mm). Every writer is deterministic: fixed decimals, a
//! fixed order of elements, no clock.

pub mod bsp;
pub mod canvas;
pub mod figures;
pub mod load;
pub mod loft;
pub mod net;
pub mod paint;
pub mod pdf;
pub mod picture;
pub mod png;
pub mod scene;
pub mod shapes;
pub mod svg;
pub mod triangulate;
pub mod view;

pub use bsp::Render;
pub use canvas::Canvas;
pub use paint::{Paint, Rgb};
pub use scene::Scene;
pub use view::View;

/// Why a picture could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// A value out of range (a view, a highlight, a size).
    #[error(transparent)]
    Param(#[from] crate::params::ParamError),
    /// An input file could not be read or is malformed.
    #[error("{0}")]
    Input(String),
    /// The picture could not be rasterised.
    #[error("{0}")]
    Raster(String),
}
