//! `wovenfold weave`: a weave layout (planar slab, cylinder, height field) to `assembly.obj`,
//! `assembly.mtl`, `types/*.obj` and `placements.json`, with a JSON summary on stdout.
//! Also the indicatif progress bars shared with `build`.

use super::{CliError, CliResult, TileArgs};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};
use wovenfold::Tile;
use wovenfold::output::KitWriter;
use wovenfold::weave::layout::WeaveRequest;
use wovenfold::weave::{Progress, Weave, WeaveError, WeaveSpec, placements};

#[derive(Debug, Args)]
pub struct WeaveCmd {
    /// The pattern (see `wovenfold pattern --help`).
    #[arg(long)]
    pub pattern: String,
    /// Grid: W columns (warps, along x) by H rows (wefts, along y; around a cylinder's axis).
    #[arg(long)]
    pub cells: String,
    /// Layout: planar, cylinder or height-field.
    #[arg(long, default_value = "planar")]
    pub layout: String,
    /// Cylinder: distance from the axis to the cell centres in mm (default: square cells).
    #[arg(long, allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Height field: saddle, dome, wave or a CSV of (W+1) x (H+1) heights in mm.
    #[arg(long)]
    pub surface: Option<String>,
    /// Height field: amplitude of a built-in surface in mm (default: the cell size).
    #[arg(long, allow_negative_numbers = true)]
    pub amplitude: Option<f64>,
    /// Cylinder radial depth or height-field slab thickness in mm (default: the cell size).
    #[arg(long, allow_negative_numbers = true)]
    pub thickness: Option<f64>,
    /// Build a design that falls apart (normally refused).
    #[arg(long)]
    pub allow_falling_apart: bool,
    /// Leave the magnets out (no `magnets.json`).
    #[arg(long)]
    pub no_magnets: bool,
    /// Magnet disc diameter in mm.
    #[arg(long, default_value_t = wovenfold::magnets::DEFAULT_DIAMETER_MM, allow_negative_numbers = true)]
    pub magnet_diameter: f64,
    /// Magnet disc height in mm.
    #[arg(long, default_value_t = wovenfold::magnets::DEFAULT_HEIGHT_MM, allow_negative_numbers = true)]
    pub magnet_height: f64,
    /// Clearance from a pocket to the edge of the shared region, and between the two pockets
    /// of a pair, in mm.
    #[arg(long, default_value_t = wovenfold::magnets::DEFAULT_MARGIN_MM, allow_negative_numbers = true)]
    pub magnet_margin: f64,
    /// Depth of the magnet's outer face behind the tile face in mm (0 to 0.25: a cover layer).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub magnet_recess: f64,
    #[command(flatten)]
    pub tile: TileArgs,
    /// Output directory (replaced as a whole, like a build's kit folder).
    #[arg(short = 'o', long)]
    pub out: PathBuf,
    /// Write into a non-empty folder that holds no wovenfold kit (its other files are kept).
    #[arg(long)]
    pub force: bool,
}

/// Progress bars on stderr, shown only when stderr is a terminal and a stage runs longer than a
/// second.
pub struct Bars {
    enabled: bool,
    current: Mutex<Option<(ProgressBar, Instant, bool)>>,
}

impl Bars {
    /// Bars if stderr is a terminal, else silence.
    pub fn new() -> Self {
        Self {
            enabled: std::io::stderr().is_terminal(),
            current: Mutex::new(None),
        }
    }
}

impl Progress for Bars {
    fn start(&self, stage: &str, total: u64) {
        if !self.enabled {
            return;
        }
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template("{msg:>24} [{bar:40}] {pos}/{len} {eta}")
                .expect("valid template")
                .progress_chars("=> "),
        );
        bar.set_message(stage.to_string());
        *self.current.lock().expect("not poisoned") = Some((bar, Instant::now(), false));
    }

    fn advance(&self, n: u64) {
        let mut g = self.current.lock().expect("not poisoned");
        if let Some((bar, t0, shown)) = g.as_mut() {
            bar.inc(n);
            if !*shown && t0.elapsed() > Duration::from_secs(1) {
                bar.set_draw_target(ProgressDrawTarget::stderr());
                *shown = true;
            }
        }
    }

    fn finish(&self) {
        if let Some((bar, _, _)) = self.current.lock().expect("not poisoned").take() {
            bar.finish_and_clear();
        }
    }
}

/// Reads a surface CSV given on the command line.
pub fn csv_reader(name: &str) -> Result<String, String> {
    std::fs::read_to_string(name).map_err(|e| format!("surface = {name}: cannot read it: {e}"))
}

/// The error of a weave as a CLI error: bad input (2) for everything the user can fix.
pub fn weave_error(e: WeaveError) -> CliError {
    CliError::input(e)
}

/// The JSON summary of a weave.
pub fn summary_json(w: &Weave, files: &[String], seconds: Option<f64>) -> serde_json::Value {
    let mut v = serde_json::json!({
        "layout": w.spec.layout.name(),
        "pattern": placements::pattern_json(w),
        "cells": [w.spec.cols, w.spec.rows],
        "cell_mm": w.cell_mm,
        "tiles": w.tiles.len(),
        "types": placements::bill_json(w),
        "hangs_together": w.verdict.hangs_together,
        "files": files,
    });
    if let Some(s) = seconds {
        v["seconds"] = serde_json::json!(s);
    }
    v
}

/// `preview.svg` and `preview.png`: the assembled weave in the iso view.
pub fn preview_files(w: &Weave, job_name: &str) -> Result<Vec<(String, Vec<u8>)>, CliError> {
    use wovenfold::render::picture::{Highlight, picture};
    use wovenfold::render::{View, png, svg};
    let caption = format!(
        "{job_name}: {} {} weave, {} x {} cells of {} mm, {} tiles",
        w.spec.layout.name(),
        w.spec.pattern.spec,
        w.spec.cols,
        w.spec.rows,
        wovenfold::sheets::compose::fmt_mm(w.cell_mm),
        w.tiles.len()
    );
    let scene = wovenfold::render::load::weave_scene(w);
    let canvas = picture(&scene, View::iso(), &Highlight::All, &caption);
    let text = svg::canvas_svg(&canvas);
    let png = png::svg_to_png(&text, super::render::PNG_PX_PER_MM).map_err(CliError::failed)?;
    Ok(vec![
        ("preview.svg".into(), text.into_bytes()),
        ("preview.png".into(), png),
    ])
}

pub fn run(c: WeaveCmd) -> CliResult {
    let t0 = Instant::now();
    let params = c.tile.params()?;
    let req = WeaveRequest {
        pattern: c.pattern.clone(),
        layout: c.layout.clone(),
        cells: c.cells.clone(),
        radius_mm: c.radius,
        thickness_mm: c.thickness,
        surface: c.surface.clone(),
        amplitude_mm: c.amplitude,
        allow_falling_apart: c.allow_falling_apart,
    };
    let spec =
        WeaveSpec::from_request(&req, "", params.size_mm, &csv_reader).map_err(weave_error)?;
    let tile = Tile::new(&params).map_err(CliError::input)?;
    let mspec = wovenfold::magnets::MagnetSpec {
        diameter_mm: c.magnet_diameter,
        height_mm: c.magnet_height,
        margin_mm: c.magnet_margin,
        recess_mm: c.magnet_recess,
    };
    if !c.no_magnets {
        mspec
            .validate([
                "--magnet-diameter",
                "--magnet-height",
                "--magnet-margin",
                "--magnet-recess",
            ])
            .map_err(CliError::input)?;
    }
    let w = wovenfold::weave::build(&spec, &tile, &Bars::new()).map_err(weave_error)?;
    let magnets = if c.no_magnets {
        None
    } else {
        Some(magnet_plan(&w, &mspec)?)
    };
    let mut out = KitWriter::new(&c.out).force(c.force);
    let mut names = Vec::new();
    for (name, bytes) in placements::files(&w) {
        out.add(&name, bytes);
        names.push(name);
    }
    if let Some(p) = &magnets {
        out.add("magnets.json", wovenfold::magnets::json::to_json(p, &w));
        names.push("magnets.json".into());
    }
    out.commit().map_err(CliError::write)?;
    let mut summary = summary_json(&w, &names, Some(t0.elapsed().as_secs_f64()));
    if let Some(p) = &magnets {
        summary["magnets"] = p.summary_json();
    }
    super::print::outln(summary)?;
    Ok(0)
}

/// Places and proves the magnets of a weave; every failure is bad input (exit 2).
pub fn magnet_plan(
    w: &Weave,
    spec: &wovenfold::magnets::MagnetSpec,
) -> Result<wovenfold::magnets::MagnetPlan, CliError> {
    wovenfold::magnets::plan(w, spec).map_err(CliError::input)
}

/// What the `[weave]` section of a build produced.
pub struct JobWeave {
    /// The `weave` object of summary.json (with the bill of tiles).
    pub summary: serde_json::Value,
    /// The `nets` object of summary.json (per type).
    pub nets: serde_json::Value,
    /// The `sheets` object of summary.json.
    pub sheets: serde_json::Value,
    /// Files added, relative to the output folder.
    pub files: Vec<String>,
}

/// Runs a job's `[weave]` section: the layout files, a net per type, and the sheets with
/// `count` copies of each type labelled by its type (`A #3`).
pub fn build_job(
    job: &wovenfold::job::Job,
    section: &wovenfold::job::WeaveSection,
    tile: &Tile,
    dir: &Path,
    out: &mut KitWriter,
    job_name: &str,
) -> Result<JobWeave, CliError> {
    use rayon::prelude::*;
    // A CSV surface is relative to the job file.
    let read = |name: &str| {
        let p = job.resolve(name);
        std::fs::read_to_string(&p)
            .map_err(|e| format!("weave.surface = {}: cannot read it: {e}", p.display()))
    };
    let spec = WeaveSpec::from_request(&section.request(), "weave.", tile.params.size_mm, &read)
        .map_err(weave_error)?;
    let mspec = if section.magnets {
        Some(job.magnets.spec().map_err(CliError::input)?)
    } else {
        None
    };
    let bars = Bars::new();
    let w = wovenfold::weave::build(&spec, tile, &bars).map_err(weave_error)?;
    let magnets = match &mspec {
        Some(m) => Some(magnet_plan(&w, m)?),
        None => None,
    };
    let mut files = Vec::new();
    for (name, bytes) in placements::files(&w) {
        out.add(dir.join(&name), bytes);
        files.push(name);
    }
    if let Some(p) = &magnets {
        out.add(
            dir.join("magnets.json"),
            wovenfold::magnets::json::to_json(p, &w),
        );
        files.push("magnets.json".into());
    }
    // The finished object, pictured (iso view, hidden surfaces removed, warp and weft coloured).
    for (name, bytes) in preview_files(&w, job_name)? {
        out.add(dir.join(&name), bytes);
        files.push(name);
    }
    let mut bill = placements::bill_json(&w);
    let mut nets_json = serde_json::Value::Null;
    let mut sheets_json = serde_json::Value::Null;
    let mut report = None;
    if job.net.enabled {
        let opts = job.unfold_options();
        bars.start("unfolding tile types", w.types.len() as u64);
        let unfolded: Vec<_> = w
            .types
            .par_iter()
            .map(|t| {
                let r = wovenfold::unfold::unfold(&t.mesh, &opts);
                bars.advance(1);
                r
            })
            .collect();
        bars.finish();
        let mut nets = Vec::new();
        // Magnet pocket marks per type net (drawn on the back of the sheets).
        let mut pockets = Vec::new();
        let mut type_nets = Vec::new();
        let mut per_type = Vec::new();
        for (k, (t, u)) in w.types.iter().zip(unfolded).enumerate() {
            let mut u = u.map_err(|e| CliError::failed(format!("type {}: {e}", t.label)))?;
            u.net.name = format!(
                "{} a{} b{} n{} {}mm",
                t.label,
                wovenfold::sheets::compose::fmt_mm(tile.params.a),
                wovenfold::sheets::compose::fmt_mm(tile.params.b),
                tile.params.smoothing.rounds,
                wovenfold::sheets::compose::fmt_mm(tile.params.size_mm)
            );
            if u.overlaps > 0 {
                return Err(CliError::failed(format!(
                    "the net of type {} has {} overlapping pairs; nothing was written",
                    t.label, u.overlaps
                )));
            }
            let title = format!("net of tile type {} ({} placed)", t.label, t.count);
            for (name, bytes) in [
                (
                    format!("nets/{}.json", t.label),
                    u.net.to_json().into_bytes(),
                ),
                (
                    format!("nets/{}.obj", t.label),
                    wovenfold::mesh::obj::write_obj(&[("net_mesh", &u.mesh)], &title).into_bytes(),
                ),
                (
                    format!("nets/{}-preview.svg", t.label),
                    wovenfold::preview::net_svg(&u.net, &title).into_bytes(),
                ),
            ] {
                out.add(dir.join(&name), bytes);
                files.push(name);
            }
            bill[k]["net"] = serde_json::json!(format!("nets/{}.json", t.label));
            bill[k]["pieces"] = serde_json::json!(u.net.pieces.len());
            per_type.push(serde_json::json!({
                "type": t.label,
                "summary": super::unfold::summary_json(&u, None),
            }));
            if let Some(p) = &magnets {
                let mine: Vec<_> = p
                    .pockets
                    .iter()
                    .filter(|pk| pk.type_index == k)
                    .cloned()
                    .collect();
                let r = 0.5 * p.spec.diameter_mm;
                pockets.push(wovenfold::sheets::compose::marks::pocket_marks(
                    &u.net, &u.mesh, &mine, r,
                ));
            }
            type_nets.push(super::assembly::TypeNet {
                label: t.label.clone(),
                net: u.net.clone(),
                mesh: u.mesh,
                count: t.count,
                mirror_of: t.mirror_of.clone(),
            });
            nets.push((t.label.clone(), u.net, t.count));
        }
        nets_json = serde_json::Value::Array(per_type);
        if job.sheets.enabled {
            let p = &tile.params;
            let req = wovenfold::sheets::kit::SheetsRequest {
                nets,
                material: job.material_arg(),
                sheet: job.sheets.sheet.clone(),
                profile: job.sheets.profile.clone(),
                catalogues: job.catalogue_paths(),
                title: format!(
                    "wovenfold weave {} {} {}x{}",
                    spec.layout.name(),
                    spec.pattern.spec,
                    spec.cols,
                    spec.rows
                ),
                params_text: vec![
                    format!(
                        "a={} b={} {} x{} cell {} mm",
                        p.a, p.b, p.smoothing.scheme, p.smoothing.rounds, p.size_mm
                    ),
                    format!(
                        "{} tiles of {} types ({})",
                        w.tiles.len(),
                        w.types.len(),
                        job.sheets.material
                    ),
                ],
                pdf: job.sheets.pdf,
                valleys_from_back: job.sheets.valleys_back,
                options: job.sheets.compose_options(),
            };
            let sf = wovenfold::sheets::kit::make_sheets_with_pockets(&req, &pockets)
                .map_err(CliError::input)?;
            files.extend(super::sheets::add_files(out, dir, &sf));
            sheets_json = wovenfold::sheets::kit::report_json(&sf);
            // The folding pages show the nets as drawn (split where they did not fit), their
            // pieces in their places in the unfolded net.
            for (t, n) in type_nets.iter_mut().zip(&sf.nets) {
                t.net = wovenfold::assembly::fold::rejoin_pieces(n, &t.net);
            }
            report = Some(sf.report);
        }
        files.push(super::assembly::add_assembly(
            out,
            dir,
            job,
            job_name,
            Some(&w),
            &type_nets,
            report.as_ref(),
            magnets.as_ref(),
        ));
    }
    let mut summary = summary_json(&w, &[], None);
    summary["types"] = bill;
    if let Some(p) = &magnets {
        summary["magnets"] = p.summary_json();
    }
    summary.as_object_mut().expect("an object").remove("files");
    Ok(JobWeave {
        summary,
        nets: nets_json,
        sheets: sheets_json,
        files,
    })
}
