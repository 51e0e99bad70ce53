//! `wovenfold figure`: the pictures the tool draws of its own geometry (strip view of the
//! boundary curve, axonometric view of the tiles), as SVG in mm.

use super::{CliError, CliResult, TileArgs};
use clap::Args;
use std::path::PathBuf;
use wovenfold::Tile;
use wovenfold::figures::{strip_view_params_svg, tile_views_svg};
use wovenfold::output::write_atomic;

#[derive(Debug, Args)]
pub struct FigureCmd {
    /// What to draw: `strip` (the side squares unrolled, with the curve and its control
    /// points) or `tile` (warp and weft tiles, axonometric).
    #[arg(long, default_value = "strip")]
    pub kind: String,
    #[command(flatten)]
    pub tile: TileArgs,
    /// Output SVG.
    #[arg(short = 'o', long)]
    pub output: PathBuf,
}

pub fn run(c: FigureCmd) -> CliResult {
    let params = c.tile.params()?;
    let svg = match c.kind.as_str() {
        "strip" => strip_view_params_svg(&[params]).map_err(CliError::input)?,
        "tile" => tile_views_svg(&Tile::new(&params).map_err(CliError::input)?),
        other => {
            return Err(CliError::input(format!(
                "kind = {other} is out of range: allowed strip, tile"
            )));
        }
    };
    write_atomic(&c.output, svg.as_bytes()).map_err(CliError::write)?;
    Ok(0)
}
