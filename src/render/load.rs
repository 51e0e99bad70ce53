//! Scenes from files: a weave's `placements.json` with its `types/*.obj` (the format of
//! `docs/layout-format.md`), an OBJ file, or a built [`Weave`] in memory.
//!
//! Placed tiles are painted in their thread's colour and keep their grid cell, so that rows
//! and tiles can be highlighted.

use super::RenderError;
use super::paint::{MESH_RGB, Paint};
use super::scene::Scene;
use crate::mesh::{Mesh, obj};
use crate::weave::Weave;
use glam::DMat4;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// The part of `placements.json` a picture needs.
#[derive(Debug, Clone, Deserialize)]
pub struct Placements {
    /// "planar", "cylinder" or "height-field".
    pub layout: String,
    /// `[columns, rows]`.
    pub cells: [usize; 2],
    /// Cell edge (mm).
    pub cell_mm: f64,
    /// The distinct types.
    pub types: Vec<PlacedType>,
    /// Every placed tile.
    pub tiles: Vec<PlacedTile>,
}

/// A type entry of `placements.json`.
#[derive(Debug, Clone, Deserialize)]
pub struct PlacedType {
    /// Its label.
    pub label: String,
    /// Its mesh path, relative to the placements file.
    pub mesh: String,
}

/// A tile entry of `placements.json`.
#[derive(Debug, Clone, Deserialize)]
pub struct PlacedTile {
    /// OBJ object name.
    pub object: String,
    /// `[row, column]`.
    pub cell: [usize; 2],
    /// "warp" or "weft".
    pub thread: String,
    /// Type label.
    pub r#type: String,
    /// Row-major 4 x 4 transform.
    pub transform: [[f64; 4]; 4],
}

fn input(e: impl std::fmt::Display) -> RenderError {
    RenderError::Input(e.to_string())
}

/// Reads `placements.json` and the type meshes it names (relative to its folder) into a
/// scene. Errors name the file and what is wrong (unreadable, not the placements schema, a
/// tile of an unknown type, a transform that is not finite, a type mesh that cannot be read).
pub fn placements_scene(path: &Path) -> Result<(Scene, Placements), RenderError> {
    let shown = path.display();
    let text =
        std::fs::read_to_string(path).map_err(|e| input(format!("cannot read {shown}: {e}")))?;
    let p: Placements = serde_json::from_str(&crate::text::normalize(&text))
        .map_err(|e| input(format!("{shown} is not a placements file ({e})")))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut meshes: BTreeMap<&str, Mesh> = BTreeMap::new();
    for t in &p.types {
        let mesh = obj::read_obj(&dir.join(&t.mesh)).map_err(input)?;
        meshes.insert(t.label.as_str(), mesh);
    }
    let mut scene = Scene::new();
    for t in &p.tiles {
        let mesh = meshes.get(t.r#type.as_str()).ok_or_else(|| {
            input(format!(
                "{shown}: tile {} has type {:?}, which is not in \"types\"",
                t.object, t.r#type
            ))
        })?;
        let m = t.transform;
        if m.iter().flatten().any(|v| !v.is_finite()) {
            return Err(input(format!(
                "{shown}: tile {} has a non-finite transform",
                t.object
            )));
        }
        // Row-major rows -> glam's column-major.
        let cols =
            DMat4::from_cols_array_2d(&std::array::from_fn(|c| std::array::from_fn(|r| m[r][c])));
        scene.add_mesh(
            mesh,
            cols,
            &t.object,
            Paint::thread(&t.thread),
            Some((t.cell[0], t.cell[1])),
        );
    }
    Ok((scene, p))
}

/// Reads an OBJ file as one object in [`MESH_RGB`].
pub fn obj_scene(path: &Path) -> Result<Scene, RenderError> {
    let mesh = obj::read_obj(path).map_err(input)?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "mesh".into());
    Ok(Scene::from_mesh(&mesh, &name, Paint::solid(MESH_RGB)))
}

/// The scene of a built weave: every placed tile in its thread's colour.
pub fn weave_scene(w: &Weave) -> Scene {
    let mut scene = Scene::new();
    for t in &w.tiles {
        scene.add_mesh(
            &t.mesh,
            DMat4::IDENTITY,
            &t.object(),
            Paint::thread(t.thread.name()),
            Some((t.row, t.col)),
        );
    }
    scene
}
