//! Command definitions (clap derive) and dispatch.

pub mod args;
mod assembly;
mod build;
mod figure;
mod loft;
mod pattern;
pub mod print;
mod render;
mod sheets;
mod sweep;
mod tile;
mod unfold;
mod weave;

use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};
use wovenfold::params::{self, Part, Scheme, Smoothing, TileParams};

/// An error with its exit code (2 for bad input, 1 for a failure of the work itself).
#[derive(Debug)]
pub struct CliError {
    pub code: i32,
    pub message: String,
}

impl CliError {
    /// Bad input: exit code 2.
    pub fn input(e: impl std::fmt::Display) -> Self {
        Self {
            code: 2,
            message: e.to_string(),
        }
    }

    /// The work failed: exit code 1.
    pub fn failed(e: impl std::fmt::Display) -> Self {
        Self {
            code: 1,
            message: e.to_string(),
        }
    }

    /// A file or folder could not be written (a full disk, a folder in the way): exit code 2,
    /// like any other problem on the user's side.
    pub fn write(e: impl std::fmt::Display) -> Self {
        Self::input(e)
    }
}

/// Parses the command line. Help and version go to standard output; a usage error is one line
/// on standard error. `Err` carries the exit code.
pub fn parse(argv: &[String]) -> Result<Cli, i32> {
    use clap::error::ErrorKind;
    let cmd = args::harden(Cli::command());
    let e = match cmd.clone().try_get_matches_from(argv) {
        Ok(m) => match Cli::from_arg_matches(&m) {
            Ok(cli) => return Ok(cli),
            Err(e) => e,
        },
        Err(e) => e,
    };
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            match print::out(&e.render().to_string()) {
                Ok(()) => Err(0),
                Err(w) => {
                    print::err_line(&format!("wovenfold: {}", w.message));
                    Err(w.code)
                }
            }
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            print::err_line(&e.render().to_string());
            Err(2)
        }
        _ => {
            print::err_line(&format!("wovenfold: {}", args::one_line(&e, &cmd, argv)));
            Err(2)
        }
    }
}

pub type CliResult = Result<i32, CliError>;

/// wovenfold: build kits for foldable congruent woven tiles (meshes, nets, cut sheets).
#[derive(Debug, Parser)]
#[command(name = "wovenfold", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Build a tile mesh (OBJ or binary STL, in mm).
    Tile(tile::TileCmd),
    /// Run a job (TOML; the embedded default when no file is given).
    Build(build::BuildCmd),
    /// Check a mesh: open, non-manifold, inconsistent edges, degenerate and non-planar faces.
    Check(tile::CheckCmd),
    /// Unfold a tile or an OBJ mesh into an overlap-free net with glue tabs.
    Unfold(unfold::UnfoldCmd),
    /// Unfold a grid of tiles and report success, pieces, overlaps, hinges and time.
    Sweep(sweep::SweepCmd),
    /// Lay a net out on laser-cut SVG sheets and a true-scale PDF.
    Sheets(sheets::SheetsCmd),
    /// Draw the boundary curve (strip view) or the tiles as SVG.
    Figure(figure::FigureCmd),
    /// Show a weave pattern: period matrix, notations, hang-together verdict.
    Pattern(pattern::PatternCmd),
    /// Lay out a weave (planar slab, cylinder, height field): assembly.obj, types, placements.
    Weave(weave::WeaveCmd),
    /// Delaunay-loft woven tiles (the thesis): layers.json, tile meshes, stacked-slice kit.
    Loft(loft::LoftCmd),
    /// Draw placed tiles (placements.json or an OBJ) with hidden surfaces removed: SVG or PNG.
    Render(render::RenderCmd),
}

/// Tile parameters shared by the commands that build a tile.
#[derive(Debug, Clone, Args)]
pub struct TileArgs {
    /// Height parameter a, 0 < a <= 1.
    #[arg(long, default_value_t = params::DEFAULT_A, allow_negative_numbers = true)]
    pub a: f64,
    /// Width parameter b, 0 <= b <= 1.
    #[arg(long, default_value_t = params::DEFAULT_B, allow_negative_numbers = true)]
    pub b: f64,
    /// Smoothing rounds (0..=6; each round doubles the curve's point count).
    #[arg(long, default_value_t = 0,
          value_parser = args::ranged::<u32>(0, params::MAX_SMOOTHING as i128))]
    pub smooth: u32,
    /// Smoothing scheme: corner, vertex or limit (the authors' generator).
    #[arg(long, default_value = "limit")]
    pub scheme: String,
    /// Cell edge in mm (default 50). With `unfold --mesh`: scale the mesh so that the largest
    /// side of its bounding box is this many mm.
    #[arg(long, allow_negative_numbers = true)]
    pub size: Option<f64>,
}

impl TileArgs {
    /// Validated parameters.
    pub fn params(&self) -> Result<TileParams, CliError> {
        let scheme = Scheme::parse(&self.scheme).map_err(CliError::input)?;
        let smoothing = Smoothing::new(scheme, self.smooth).map_err(CliError::input)?;
        let size = self.size.unwrap_or(params::DEFAULT_SIZE_MM);
        TileParams::new(self.a, self.b, smoothing, size).map_err(CliError::input)
    }
}

/// Parses a part name.
pub fn parse_part(s: &str) -> Result<Part, CliError> {
    Part::parse(s).map_err(CliError::input)
}

/// Output path helper: the extension in lower case.
pub fn extension(p: &std::path::Path) -> String {
    p.extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default()
}

/// Reads a text file, as a one-line input error on failure.
pub fn read_text(path: &std::path::Path) -> Result<String, CliError> {
    std::fs::read_to_string(path)
        .map_err(|e| CliError::input(format!("cannot read {}: {e}", path.display())))
}

pub fn run(cli: Cli) -> CliResult {
    match cli.command {
        Command::Tile(c) => tile::run(c),
        Command::Build(c) => build::run(c),
        Command::Check(c) => tile::run_check(c),
        Command::Unfold(c) => unfold::run(c),
        Command::Sweep(c) => sweep::run(c),
        Command::Sheets(c) => sheets::run(c),
        Command::Figure(c) => figure::run(c),
        Command::Pattern(c) => pattern::run(c),
        Command::Weave(c) => weave::run(c),
        Command::Loft(c) => loft::run(c),
        Command::Render(c) => render::run(c),
    }
}
