//! The files of a weave (formats in `docs/layout-format.md`):
//! - `assembly.obj` + `assembly.mtl`: every placed tile as its own object `tile-R-C-warp` /
//!   `tile-R-C-weft` with `usemtl warp` / `usemtl weft`, mm, 9 decimals;
//! - `types/A.obj`, ...: each distinct shape once, in its own frame;
//! - `placements.json`: layout, pattern, grid, types and, per tile, thread, over, type and the
//!   row-major 4 x 4 transform mapping the type's mesh onto the placed tile.
//!
//! Every placed tile's object lists its vertices in the numbering of its type's OBJ and the
//! same faces, so vertex k of the object is the transform of vertex k of the type.

use super::{Weave, hang};
use crate::mesh::{Mesh, obj};
use glam::DMat4;
use serde_json::{Value, json};
use std::fmt::Write as _;

/// Version of the placements schema.
pub const PLACEMENTS_VERSION: u32 = 1;

/// Warp and weft colours (sRGB 0..1) in `assembly.mtl`.
pub const WARP_RGB: [f64; 3] = [0.85, 0.45, 0.15];
/// See [`WARP_RGB`].
pub const WEFT_RGB: [f64; 3] = [0.20, 0.45, 0.80];

fn fixed9(x: f64) -> String {
    let s = format!("{x:.9}");
    if s == "-0.000000000" {
        "0.000000000".into()
    } else {
        s
    }
}

/// The transform as four rows of four numbers (row-major; column-vector convention).
pub fn rows(m: &DMat4) -> [[f64; 4]; 4] {
    let c = m.to_cols_array_2d();
    std::array::from_fn(|r| std::array::from_fn(|k| c[k][r] + 0.0))
}

/// The type mesh path of a label.
pub fn type_path(label: &str) -> String {
    format!("types/{label}.obj")
}

fn header(w: &Weave) -> String {
    let s = &w.spec;
    format!(
        "wovenfold weave: layout {}, pattern {}, {} x {} cells (columns x rows), cell {} mm, \
         units mm",
        s.layout.name(),
        s.pattern.spec,
        s.cols,
        s.rows,
        w.cell_mm
    )
}

/// `assembly.obj`.
pub fn assembly_obj(w: &Weave) -> String {
    let mut s = String::with_capacity(w.tiles.len() * 2000);
    let _ = writeln!(s, "# {}", header(w));
    s.push_str("mtllib assembly.mtl\n");
    let mut offset = 1usize;
    for t in &w.tiles {
        let _ = writeln!(s, "o {}", t.object());
        let _ = writeln!(s, "usemtl {}", t.thread.name());
        for p in &t.mesh.positions {
            let _ = writeln!(s, "v {} {} {}", fixed9(p.x), fixed9(p.y), fixed9(p.z));
        }
        for f in &t.mesh.faces {
            s.push('f');
            for &v in f {
                let _ = write!(s, " {}", v + offset);
            }
            s.push('\n');
        }
        offset += t.mesh.positions.len();
    }
    s
}

/// `assembly.mtl`: two materials, warp and weft.
pub fn assembly_mtl() -> String {
    let mut s = String::from("# wovenfold weave materials\n");
    for (name, c) in [("warp", WARP_RGB), ("weft", WEFT_RGB)] {
        let _ = writeln!(
            s,
            "newmtl {name}\nKa 0 0 0\nKd {:.3} {:.3} {:.3}\nKs 0 0 0\nd 1\nillum 1\n",
            c[0], c[1], c[2]
        );
    }
    s
}

/// `types/X.obj` for one type.
pub fn type_obj(w: &Weave, k: usize) -> String {
    let t = &w.types[k];
    let mut head = format!(
        "wovenfold tile type {} of a weave ({}), {} placed, volume {:.6} mm^3, units mm",
        t.label,
        w.spec.layout.name(),
        t.count,
        t.volume_mm3
    );
    if let Some(m) = &t.mirror_of {
        let _ = write!(head, "; mirror image of type {m}");
    }
    obj::write_obj_convex(&[(&format!("type-{}", t.label), &t.mesh as &Mesh)], &head)
}

/// The `pattern` object shared by placements.json and the summaries.
pub fn pattern_json(w: &Weave) -> Value {
    let m: Vec<Vec<u8>> = w
        .spec
        .pattern
        .matrix
        .iter()
        .map(|r| r.iter().map(|&b| b as u8).collect())
        .collect();
    json!({"spec": w.spec.pattern.spec, "matrix": m})
}

fn liftable_json(v: &hang::Verdict) -> Value {
    match &v.liftable {
        Some(l) => json!({"warps": l.warps, "wefts": l.wefts}),
        None => Value::Null,
    }
}

/// `placements.json`.
pub fn placements_json(w: &Weave) -> Value {
    let s = &w.spec;
    let types: Vec<Value> = w
        .types
        .iter()
        .map(|t| {
            json!({
                "label": t.label,
                "mesh": type_path(&t.label),
                "count": t.count,
                "volume_mm3": t.volume_mm3,
                "mirror_of": t.mirror_of,
            })
        })
        .collect();
    let tiles: Vec<Value> = w
        .tiles
        .iter()
        .map(|t| {
            json!({
                "object": t.object(),
                "cell": [t.row, t.col],
                "thread": t.thread.name(),
                "over": t.over,
                "type": w.types[t.type_index].label,
                "transform": rows(&t.transform),
            })
        })
        .collect();
    let surface = s
        .surface
        .as_ref()
        .map(|x| json!({"name": x.name(), "amplitude_mm": x.amplitude_mm()}));
    json!({
        "schema": "wovenfold-placements",
        "version": PLACEMENTS_VERSION,
        "units": "mm",
        "layout": s.layout.name(),
        "pattern": pattern_json(w),
        "hangs_together": w.verdict.hangs_together,
        "liftable": liftable_json(&w.verdict),
        "cells": [s.cols, s.rows],
        "cell_mm": w.cell_mm,
        "thickness_mm": w.thickness_mm,
        "radius_mm": w.radius_mm,
        "surface": surface,
        "types": types,
        "tiles": tiles,
    })
}

/// The bill of tiles: per type its label, count, volume and mirror.
pub fn bill_json(w: &Weave) -> Value {
    Value::Array(
        w.types
            .iter()
            .map(|t| {
                json!({
                    "label": t.label,
                    "count": t.count,
                    "volume_mm3": t.volume_mm3,
                    "mirror_of": t.mirror_of,
                    "mesh": type_path(&t.label),
                })
            })
            .collect(),
    )
}

/// Every file of a weave: (path relative to the output folder, bytes).
pub fn files(w: &Weave) -> Vec<(String, Vec<u8>)> {
    let mut out = vec![
        ("assembly.obj".to_string(), assembly_obj(w).into_bytes()),
        ("assembly.mtl".to_string(), assembly_mtl().into_bytes()),
    ];
    for (k, t) in w.types.iter().enumerate() {
        out.push((type_path(&t.label), type_obj(w, k).into_bytes()));
    }
    let text = serde_json::to_string_pretty(&placements_json(w)).expect("serialises") + "\n";
    out.push(("placements.json".to_string(), text.into_bytes()));
    out
}
