//! PNG output: the renderer's SVG rasterised by resvg (usvg parses it, tiny-skia paints).
//! Texts use the machine's sans-serif system font (DejaVu Sans, Liberation Sans, ...), loaded
//! once per process; the same SVG gives the same PNG bytes on the same machine.

use super::RenderError;
use std::sync::OnceLock;

/// Largest side of a PNG (pixels): 16 384 px is 14 m at 300 dpi, more than any picture needs;
/// larger requests are refused rather than allocating gigabytes.
pub const MAX_PNG_PX: u32 = 16_384;

fn fonts() -> std::sync::Arc<usvg::fontdb::Database> {
    static DB: OnceLock<std::sync::Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_system_fonts();
        db.set_sans_serif_family("DejaVu Sans");
        std::sync::Arc::new(db)
    })
    .clone()
}

/// Rasterises SVG text at `px_per_mm` pixels per millimetre (the SVG must be sized in mm as
/// the renderer writes it) into PNG bytes.
pub fn svg_to_png(svg: &str, px_per_mm: f64) -> Result<Vec<u8>, RenderError> {
    if !(px_per_mm.is_finite() && px_per_mm > 0.0) {
        return Err(RenderError::Raster(format!(
            "pixels per mm = {px_per_mm} is out of range: allowed a positive number"
        )));
    }
    let opts = usvg::Options {
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &opts)
        .map_err(|e| RenderError::Raster(format!("cannot read the SVG: {e}")))?;
    // usvg sizes mm at 96 dpi: 96 / 25.4 user pixels per mm.
    let size = tree.size();
    let k = px_per_mm / (96.0 / 25.4);
    let w = (f64::from(size.width()) * k).ceil();
    let h = (f64::from(size.height()) * k).ceil();
    if !(w >= 1.0 && h >= 1.0 && w <= f64::from(MAX_PNG_PX) && h <= f64::from(MAX_PNG_PX)) {
        return Err(RenderError::Raster(format!(
            "picture of {w} x {h} pixels is out of range: allowed 1 to {MAX_PNG_PX} pixels a side"
        )));
    }
    let mut pix = tiny_skia::Pixmap::new(w as u32, h as u32)
        .ok_or_else(|| RenderError::Raster("cannot allocate the picture".into()))?;
    pix.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(k as f32, k as f32),
        &mut pix.as_mut(),
    );
    pix.encode_png()
        .map_err(|e| RenderError::Raster(format!("cannot encode the PNG: {e}")))
}
