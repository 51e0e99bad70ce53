//! `wovenfold render`: a picture of placed tiles (a weave's `placements.json` with its type
//! meshes, or an OBJ) seen from a view, hidden surfaces removed, as SVG or PNG.

use super::{CliError, CliResult, extension};
use clap::Args;
use std::path::PathBuf;
use wovenfold::output::write_atomic;
use wovenfold::params::ParamError;
use wovenfold::render::load::{obj_scene, placements_scene};
use wovenfold::render::picture::{Highlight, picture};
use wovenfold::render::{View, png, svg};

/// Pixels per mm of a PNG (about 200 dpi).
pub const PNG_PX_PER_MM: f64 = 8.0;

#[derive(Debug, Args)]
pub struct RenderCmd {
    /// A weave's placements.json (its types/*.obj beside it), or an OBJ mesh.
    pub input: PathBuf,
    /// View: iso, top, front, side, or a direction x,y,z towards the viewer.
    #[arg(long, default_value = "iso")]
    pub view: String,
    /// Draw only these in colour, the rest grey: rows:0,2-3, cols:1 or tiles:tile-0-1-warp.
    #[arg(long)]
    pub highlight: Option<String>,
    /// Output picture: .svg or .png.
    #[arg(short = 'o', long)]
    pub output: PathBuf,
}

pub fn run(c: RenderCmd) -> CliResult {
    let view = View::parse(&c.view).map_err(CliError::input)?;
    let highlight = match &c.highlight {
        Some(h) => Highlight::parse(h).map_err(CliError::input)?,
        None => Highlight::All,
    };
    let kind = extension(&c.output);
    if kind != "svg" && kind != "png" {
        return Err(CliError::input(ParamError::new(
            "output",
            c.output.display(),
            "a file name ending in .svg or .png",
        )));
    }
    let name = c.input.display().to_string();
    let (scene, caption) = if extension(&c.input) == "obj" {
        (obj_scene(&c.input).map_err(CliError::input)?, name.clone())
    } else {
        let (scene, p) = placements_scene(&c.input).map_err(CliError::input)?;
        let caption = format!(
            "{name}: {} layout, {} x {} cells of {} mm",
            p.layout, p.cells[0], p.cells[1], p.cell_mm
        );
        (scene, caption)
    };
    if scene.faces.is_empty() {
        return Err(CliError::input(format!("{name} has no faces to draw")));
    }
    if let Some(h) = &c.highlight {
        highlight.check(&scene, h).map_err(CliError::input)?;
    }
    let caption = format!("{caption}; view {}", c.view.trim());
    let canvas = picture(&scene, view, &highlight, &caption);
    let text = svg::canvas_svg(&canvas);
    let bytes = if kind == "png" {
        png::svg_to_png(&text, PNG_PX_PER_MM).map_err(CliError::failed)?
    } else {
        text.into_bytes()
    };
    write_atomic(&c.output, &bytes).map_err(CliError::write)?;
    Ok(0)
}
