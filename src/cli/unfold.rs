//! `wovenfold unfold`: a tile or an OBJ mesh to a net (JSON), its mesh (OBJ) and a preview.

use super::{CliError, CliResult, TileArgs};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;
use wovenfold::mesh::{Mesh, obj};
use wovenfold::output::OutputSet;
use wovenfold::params::validate_size;
use wovenfold::unfold::{self, UnfoldOptions, Unfolding};
use wovenfold::{Part, Tile};

#[derive(Debug, Args)]
pub struct UnfoldCmd {
    /// Unfold this OBJ mesh instead of a tile (units are taken as mm unless --size is given).
    #[arg(long)]
    pub mesh: Option<PathBuf>,
    #[command(flatten)]
    pub tile: TileArgs,
    /// Tile part: warp or weft (the same shape, turned; a cell is two of them).
    #[arg(long, default_value = "warp")]
    pub part: String,
    /// Glue-tab width in mm (0 = no tabs).
    #[arg(long, default_value_t = unfold::DEFAULT_TAB_MM, allow_negative_numbers = true)]
    pub tabs: f64,
    /// Seed of the randomised general search.
    #[arg(long, default_value_t = unfold::DEFAULT_SEED,
          value_parser = super::args::ranged::<u64>(0, u64::MAX as i128))]
    pub seed: u64,
    /// Restarts of the general search (its budget, 1..=10000).
    #[arg(long, default_value_t = unfold::DEFAULT_RESTARTS,
          value_parser = super::args::ranged::<usize>(1, 10_000))]
    pub restarts: usize,
    /// Time limit of the general search in seconds (default 5 s + 3 s per 1000 faces); when it
    /// is reached, the best net found so far is written, with a note.
    #[arg(long, allow_negative_numbers = true)]
    pub time_limit: Option<f64>,
    /// Largest piece, `WxH` in mm or a sheet name (`A4`, `bed-600x400`, ...; its printable
    /// area, inside the margins), or `none`. Default: the printable area of A4.
    #[arg(long, default_value = DEFAULT_MAX_PIECE)]
    pub max_piece: String,
    /// The net as JSON.
    #[arg(short = 'o', long)]
    pub output: PathBuf,
    /// The mesh the net's face indices refer to, as OBJ.
    #[arg(long)]
    pub obj: PathBuf,
    /// A preview SVG of the net.
    #[arg(long)]
    pub svg: Option<PathBuf>,
}

/// Default `--max-piece`: the default sheet of a job.
pub const DEFAULT_MAX_PIECE: &str = "A4";

/// Largest time limit (s): a day.
pub const MAX_TIME_LIMIT_S: f64 = 86_400.0;

/// Checks `--time-limit`.
pub fn time_limit(t: Option<f64>) -> Result<Option<f64>, CliError> {
    match t {
        Some(t) if !(t.is_finite() && t > 0.0 && t <= MAX_TIME_LIMIT_S) => {
            Err(CliError::input(format!(
                "time-limit = {t} is out of range: allowed 0 < time-limit <= {MAX_TIME_LIMIT_S} (s)"
            )))
        }
        t => Ok(t),
    }
}

/// Parses `--max-piece`: `none`, `WxH` (mm) or a sheet name of the built-in catalogue (its
/// printable area: the size less the margin on every side).
pub fn max_piece(text: &str) -> Result<Option<(f64, f64)>, CliError> {
    let t = text.trim();
    if t.eq_ignore_ascii_case("none") {
        return Ok(None);
    }
    let bad = |why: &str| {
        CliError::input(format!(
            "max-piece = {t:?} {why}: allowed `none`, `WxH` in mm (each 1..=10000) or a sheet \
             name (see `wovenfold sheets --list`)"
        ))
    };
    if let Some((w, h)) = t.split_once(['x', 'X'])
        && let (Ok(w), Ok(h)) = (w.trim().parse::<f64>(), h.trim().parse::<f64>())
    {
        let ok = |v: f64| v.is_finite() && (1.0..=10_000.0).contains(&v);
        if !(ok(w) && ok(h)) {
            return Err(bad("is out of range"));
        }
        return Ok(Some((w, h)));
    }
    let sheet = wovenfold::sheets::material::Catalogue::builtin()
        .sheet(t)
        .map_err(|_| bad("is not a size or a known sheet"))?;
    let (w, h) = (
        sheet.width_mm - 2.0 * sheet.margin_mm,
        sheet.height_mm - 2.0 * sheet.margin_mm,
    );
    if !(w > 0.0 && h > 0.0) {
        return Err(bad("has no printable area"));
    }
    Ok(Some((w, h)))
}

/// Validated unfolder options.
pub fn options(tabs: f64, seed: u64, restarts: usize) -> Result<UnfoldOptions, CliError> {
    if !(tabs.is_finite() && (0.0..=100.0).contains(&tabs)) {
        return Err(CliError::input(format!(
            "tabs = {tabs} is out of range: allowed 0..=100 (mm)"
        )));
    }
    if restarts == 0 || restarts > 10_000 {
        return Err(CliError::input(format!(
            "restarts = {restarts} is out of range: allowed 1..=10000"
        )));
    }
    Ok(UnfoldOptions {
        seed,
        restarts,
        tab_mm: tabs,
        ..UnfoldOptions::default()
    })
}

/// The summary object printed after an unfolding.
pub fn summary_json(u: &Unfolding, seconds: Option<f64>) -> serde_json::Value {
    let (lo, hi) = u.net.bounds().unwrap_or_default();
    let mut v = serde_json::json!({
        "pieces": u.net.pieces.len(),
        "overlaps": u.overlaps,
        "cut_length_mm": u.net.cut_length(),
        "min_hinge_mm": u.net.min_hinge(),
        "width_mm": hi.x - lo.x,
        "height_mm": hi.y - lo.y,
        "faces": u.mesh.faces.len(),
        "split_faces": u.split_faces.len(),
        "strategy": u.strategy,
        "merged": {
            "groups": u.merged.groups(),
            "faces": u.merged.faces(),
        },
        "timed_out": u.timed_out,
        "notes": u.notes,
        "tabs": {
            "full": u.tabs.full,
            "shrunk": u.tabs.shrunk,
            "missing": u.tabs.missing,
            "too_short": u.tabs.short,
            "open_edges": u.tabs.open,
            "non_manifold_edges": u.tabs.non_manifold,
        },
    });
    if let Some(s) = seconds {
        v["seconds"] = serde_json::json!(s);
    }
    v
}

/// Reads an OBJ mesh and scales it so that its largest side is `size` mm (if given). Without
/// `--size` the file's units are taken as mm, and its largest side must be a size a net can
/// have (the same range as `--size`).
pub fn load_mesh(path: &std::path::Path, size: Option<f64>) -> Result<Mesh, CliError> {
    if let Some(size) = size {
        validate_size("size", size).map_err(CliError::input)?;
    }
    let mesh = obj::read_obj(path).map_err(CliError::input)?;
    let (lo, hi) = mesh
        .bounds()
        .ok_or_else(|| CliError::input("the mesh has no vertices"))?;
    let extent = (hi - lo).max_element();
    if !(extent.is_finite() && extent > 0.0) {
        return Err(CliError::input(format!(
            "{}: the mesh has zero extent and cannot be unfolded",
            path.display()
        )));
    }
    let Some(size) = size else {
        validate_size("mesh size", extent).map_err(|e| {
            CliError::input(format!(
                "{}: {e}; the file's units are taken as mm: give --size MM to scale it",
                path.display()
            ))
        })?;
        return Ok(mesh);
    };
    Ok(mesh.scaled(size / extent))
}

pub fn run(c: UnfoldCmd) -> CliResult {
    let mut opts = options(c.tabs, c.seed, c.restarts)?;
    opts.time_limit_s = time_limit(c.time_limit)?;
    opts.max_piece_mm = max_piece(&c.max_piece)?;
    let (mesh, title, name) = match &c.mesh {
        Some(path) => (
            load_mesh(path, c.tile.size)?,
            format!("net of {}", path.display()),
            path.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
        ),
        None => {
            let params = c.tile.params()?;
            let part = super::parse_part(&c.part)?;
            if part == Part::Cell {
                return Err(CliError::input(
                    "part = cell is not one solid: allowed warp, weft (the same part)",
                ));
            }
            let tile = Tile::new(&params).map_err(CliError::input)?;
            let mesh = tile.part_mm(part).remove(0).1;
            (
                mesh,
                format!(
                    "net of the {} tile a={} b={}",
                    part.name(),
                    params.a,
                    params.b
                ),
                super::build::part_name(part, &params),
            )
        }
    };
    let t0 = Instant::now();
    let mut u = unfold::unfold(&mesh, &opts).map_err(CliError::input)?;
    u.net.name = name;
    let seconds = t0.elapsed().as_secs_f64();
    let mut out = OutputSet::new();
    out.add(&c.output, u.net.to_json());
    out.add(&c.obj, obj::write_obj(&[("net_mesh", &u.mesh)], &title));
    if let Some(svg) = &c.svg {
        out.add(svg, wovenfold::preview::net_svg(&u.net, &title));
    }
    out.commit().map_err(CliError::write)?;
    super::print::outln(summary_json(&u, Some(seconds)))?;
    Ok(if u.overlaps == 0 { 0 } else { 1 })
}
