//! Sheets: nets of one or more tiles nested onto sheets and drawn as cut or print files.
//!
//! - [`drawing`]: the format-neutral drawing model (layers, paths, texts) every writer renders.
//! - [`material`]: materials, machines, sheet sizes and colour profiles (TOML data in
//!   `templates/`, overridable by user files).
//! - [`kerf`]: kerf compensation and part outlines (polygon offsetting and union).
//! - [`nest`]: packing part outlines onto as few sheets as possible.
//! - [`compose`]: nets + nesting + material + profile -> drawings (fold dashes, tabs, labels,
//!   reference bar, legend).
//! - [`svg`] and [`pdf`]: writers.
//! - [`kit`]: the whole stage, names in, rendered files out.

pub mod compose;
pub mod drawing;
pub mod kerf;
pub mod kit;
pub mod material;
pub mod nest;
pub mod pdf;
pub mod svg;
