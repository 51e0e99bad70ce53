//! `layers.json`: every layer's polygons of every control line, in mm, in the thesis frame.
//!
//! ```text
//! {"layers": [{"y": Y, "lines": [{"line": N, "polygons": [{"outer": [[x, z], ...],
//!   "holes": [[[x, z], ...], ...]}]}]}]}
//! ```
//!
//! One entry per layer from the top (y = +size/2) to the bottom (y = -size/2); `line` counts
//! from 1 (the tile numbers of the meshes and the kit); the polygons are the line's part of
//! the domain square (periodic pieces included), so a layer's polygons partition the domain.
//! Rings are not closed (the first point is not repeated); outer rings run counter-clockwise
//! seen from above (+y), holes clockwise. (In a plot with x to the right and z up they look
//! mirrored: seen from above, z points down the page.) `docs/loft.md` documents the file.

use super::Loft;
use glam::DVec2;
use serde_json::{Value, json};

fn xz(p: DVec2, mm: f64) -> Value {
    // The plane's (u, v) = (x, -z).
    json!([p.x * mm, -p.y * mm + 0.0])
}

/// The JSON document.
pub fn layers_json(loft: &Loft) -> Value {
    let mm = loft.params.mm();
    let ring = |r: &Vec<DVec2>| Value::Array(r.iter().map(|&p| xz(p, mm)).collect());
    let layers: Vec<Value> = loft
        .layers
        .iter()
        .map(|layer| {
            let lines: Vec<Value> = layer
                .domain
                .iter()
                .enumerate()
                .map(|(i, polys)| {
                    json!({
                        "line": i + 1,
                        "polygons": polys.iter().map(|p| json!({
                            "outer": ring(&p.outer),
                            "holes": p.holes.iter().map(ring).collect::<Vec<_>>(),
                        })).collect::<Vec<_>>(),
                    })
                })
                .collect();
            json!({"y": layer.y * mm, "lines": lines})
        })
        .collect();
    json!({ "layers": layers })
}

/// The document as text (compact, one trailing newline).
pub fn layers_text(loft: &Loft) -> String {
    serde_json::to_string(&layers_json(loft)).expect("layers serialise") + "\n"
}
