//! `wovenfold loft`: Delaunay-loft woven tiles (the thesis) to a kit folder: `layers.json`,
//! `layers-preview.svg`, one mesh per tile (`tiles/tile-NN.obj|stl`), the stacked-slice cut
//! sheets (`sheet-NN.svg`, `sheets.pdf`), the stacking guide (`stacking-guide.svg` and
//! `stacking-guide.pdf`) and `summary.json`. The same runs for a job's `[loft]` section.

use super::{CliError, CliResult};
use clap::Args;
use std::path::{Path, PathBuf};
use std::time::Instant;
use wovenfold::loft::kit::{KitOptions, make_kit};
use wovenfold::loft::{self, Loft, LoftParams, Pattern, Ramp, Rate, Sense};
use wovenfold::mesh::{CheckOptions, check::check, obj, stl};
use wovenfold::output::KitWriter;

#[derive(Debug, Args)]
pub struct LoftCmd {
    /// Top-layer pattern: plain or twill.
    #[arg(long, default_value = "plain")]
    pub pattern: String,
    /// Grid side N (N x N cells): even for plain, a multiple of 4 for twill.
    #[arg(long, default_value_t = loft::params::DEFAULT_CELLS)]
    pub cells: usize,
    /// Voronoi sites per control line.
    #[arg(long, default_value_t = loft::params::DEFAULT_SITES)]
    pub sites: usize,
    /// Layers from the top (y = 1) to the bottom (y = -1).
    #[arg(long, default_value_t = loft::params::DEFAULT_LAYERS)]
    pub layers: usize,
    /// Control-line length in cell sides L (case 1 below sqrt(2) = 1.4142, case 2 from it).
    #[arg(long, default_value_t = loft::params::DEFAULT_LENGTH, allow_negative_numbers = true)]
    pub length: f64,
    /// Push the sites away from each line's centre: 0 uniform, up to < 1.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub offset: f64,
    /// Scaling ramp over the layers: scales top to bottom (1,0.6,1), bell or bell:MID.
    #[arg(long, default_value = "1", allow_hyphen_values = true)]
    pub ramp: String,
    /// Total rotation from the top to the bottom layer (degrees).
    #[arg(long, default_value_t = 90.0, allow_negative_numbers = true)]
    pub rotation: f64,
    /// Rotation rate: uniform or ease.
    #[arg(long, default_value = "uniform")]
    pub rate: String,
    /// Rotation sense seen from above: ccw, cw or opposite (horizontal ccw, vertical cw).
    #[arg(long, default_value = "ccw")]
    pub sense: String,
    /// Extrusion depth in layer spacings (1: the slices touch).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub depth: f64,
    /// Domain edge in mm (the whole N x N grid).
    #[arg(long, default_value_t = loft::params::DEFAULT_SIZE_MM, allow_negative_numbers = true)]
    pub size: f64,
    /// Mesh formats, comma-separated: obj, stl.
    #[arg(long, default_value = "obj,stl")]
    pub formats: String,
    /// Write no cut sheets (layers and meshes only).
    #[arg(long)]
    pub no_sheets: bool,
    /// Board material (kerf; thickness unless --thickness): a name or a material TOML file.
    #[arg(long, default_value = "greyboard-1mm")]
    pub material: String,
    /// Board thickness in mm (default: the material's).
    #[arg(long, allow_negative_numbers = true)]
    pub thickness: Option<f64>,
    /// Sheet name (A4, bed-600x400, ...) or WxH in mm.
    #[arg(long, default_value = "bed-600x400")]
    pub sheet: String,
    /// Colour profile.
    #[arg(long, default_value = "bureau")]
    pub profile: String,
    /// Catalogue files (materials, sheets, profiles) merged over the built-in ones.
    #[arg(long = "catalogue")]
    pub catalogues: Vec<PathBuf>,
    /// Rod diameter in mm (two registration holes per slice).
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true)]
    pub rod: f64,
    /// Smallest wall between a hole and a slice's edge, in mm.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub margin: f64,
    /// No PDF (SVG sheets and guide only).
    #[arg(long)]
    pub no_pdf: bool,
    /// Output directory (replaced as a whole, like a build's kit folder).
    #[arg(short = 'o', long)]
    pub out: PathBuf,
    /// Write into a non-empty folder that holds no wovenfold kit, or replace another kind.
    #[arg(long)]
    pub force: bool,
}

/// Everything a loft run needs, from flags or a job.
pub struct LoftRequest {
    /// The loft.
    pub params: LoftParams,
    /// Mesh formats.
    pub formats: Vec<String>,
    /// The kit, if sheets are wanted.
    pub kit: Option<KitOptions>,
    /// How settings are named in errors (`--` or `loft.`).
    pub prefix: String,
}

/// Parses a comma-separated format list.
pub fn parse_formats(s: &[String], name: &str) -> Result<Vec<String>, CliError> {
    let mut out = Vec::new();
    for f in s {
        let f = f.trim().to_ascii_lowercase();
        if f != "obj" && f != "stl" {
            return Err(CliError::input(format!(
                "{name} = {f:?} is not supported: allowed obj, stl"
            )));
        }
        if !out.contains(&f) {
            out.push(f);
        }
    }
    Ok(out)
}

impl LoftCmd {
    fn request(&self) -> Result<LoftRequest, CliError> {
        let input = CliError::input;
        let params = LoftParams {
            pattern: Pattern::parse(&self.pattern, "--pattern").map_err(input)?,
            cells: self.cells,
            sites: self.sites,
            layers: self.layers,
            length: self.length,
            offset: self.offset,
            ramp: Ramp::parse(&self.ramp, "--ramp").map_err(input)?,
            rotation_deg: self.rotation,
            rate: Rate::parse(&self.rate, "--rate").map_err(input)?,
            sense: Sense::parse(&self.sense, "--sense").map_err(input)?,
            depth: self.depth,
            size_mm: self.size,
        };
        let list: Vec<String> = self.formats.split(',').map(str::to_string).collect();
        let formats = parse_formats(&list, "--formats")?;
        let kit = (!self.no_sheets).then(|| KitOptions {
            material: self.material.clone(),
            sheet: self.sheet.clone(),
            profile: self.profile.clone(),
            catalogues: self.catalogues.clone(),
            thickness_mm: self.thickness,
            rod_mm: self.rod,
            margin_mm: self.margin,
            pdf: !self.no_pdf,
        });
        Ok(LoftRequest {
            params,
            formats,
            kit,
            prefix: "--".into(),
        })
    }
}

/// A kit-option error named as the caller spells it.
fn kit_error(e: wovenfold::loft::kit::LoftKitError, prefix: &str) -> CliError {
    let text = e.to_string();
    let flag = |k: &str| {
        if prefix == "--" {
            format!("--{}", k.trim_end_matches("_mm"))
        } else {
            format!("{prefix}{k}")
        }
    };
    for k in ["rod_mm", "margin_mm", "thickness_mm"] {
        if let Some(rest) = text.strip_prefix(k) {
            return CliError::input(format!("{}{rest}", flag(k)));
        }
    }
    CliError::input(text)
}

/// Builds the loft and adds every file to `out`; returns the summary (without timings).
pub fn make(req: &LoftRequest, out: &mut KitWriter) -> Result<serde_json::Value, CliError> {
    let loft = loft::build(&req.params, &req.prefix).map_err(CliError::input)?;
    let mut files: Vec<String> = Vec::new();
    let mut add = |out: &mut KitWriter, name: String, bytes: Vec<u8>| {
        out.add(&name, bytes);
        files.push(name);
    };
    add(
        out,
        "layers.json".into(),
        loft::json::layers_text(&loft).into_bytes(),
    );
    add(
        out,
        "layers-preview.svg".into(),
        wovenfold::render::loft::preview_svg(&loft).into_bytes(),
    );
    let tiles = tile_files(&loft, &req.formats)?;
    let mut tiles_json = Vec::new();
    for (name_json, named) in tiles {
        tiles_json.push(name_json);
        for (name, bytes) in named {
            add(out, name, bytes);
        }
    }
    let mut kit_json = serde_json::Value::Null;
    if let Some(opts) = &req.kit {
        let kit = make_kit(&loft, opts).map_err(|e| kit_error(e, &req.prefix))?;
        for (i, s) in kit.svgs.iter().enumerate() {
            add(
                out,
                format!("sheet-{:02}.svg", i + 1),
                s.clone().into_bytes(),
            );
        }
        add(
            out,
            "stacking-guide.svg".into(),
            kit.guide_svg.clone().into_bytes(),
        );
        if let Some(pdf) = &kit.pdf {
            add(out, "sheets.pdf".into(), pdf.clone());
        }
        if let Some(pdf) = &kit.guide_pdf {
            add(out, "stacking-guide.pdf".into(), pdf.clone());
        }
        kit_json = kit.report;
    }
    let mut summary = summary_json(&loft, tiles_json, kit_json);
    summary["files"] = serde_json::json!(files);
    let text = serde_json::to_string_pretty(&summary).expect("summary serialises") + "\n";
    out.add("summary.json", text);
    Ok(summary)
}

type TileFiles = (serde_json::Value, Vec<(String, Vec<u8>)>);

/// Each tile's mesh files and its check.
fn tile_files(loft: &Loft, formats: &[String]) -> Result<Vec<TileFiles>, CliError> {
    use rayon::prelude::*;
    (0..loft.lines.len())
        .into_par_iter()
        .map(|t| {
            let mesh = loft.tile_mesh(t).map_err(CliError::failed)?;
            let report = check(&mesh, &CheckOptions::default());
            let expected = loft.tile_volume_mm3(t);
            if !report.is_closed() {
                return Err(CliError::failed(format!(
                    "tile {} mesh is not closed: {}",
                    t + 1,
                    report.summary().lines().next().unwrap_or_default()
                )));
            }
            let name = format!("tile-{:02}", t + 1);
            let header = format!(
                "wovenfold loft tile {} of {} ({} {}x{}): {} slices, mm, z up (X = x, Y = -z, \
                 Z = y of the thesis frame)",
                t + 1,
                loft.lines.len(),
                loft.params.pattern.name(),
                loft.params.cells,
                loft.params.cells,
                loft.layers.iter().map(|l| l.tiles[t].len()).sum::<usize>()
            );
            let mut named = Vec::new();
            for f in formats {
                let bytes = match f.as_str() {
                    "obj" => obj::write_obj(&[(name.as_str(), &mesh)], &header).into_bytes(),
                    _ => stl::write_stl(&[&mesh]),
                };
                named.push((format!("tiles/{name}.{f}"), bytes));
            }
            let line = &loft.lines[t];
            let mm = loft.params.mm();
            let json = serde_json::json!({
                "tile": t + 1,
                "direction": if line.horizontal { "horizontal" } else { "vertical" },
                "centre_xz_mm": [line.centre.x * mm, -line.centre.y * mm + 0.0],
                "slices": loft.layers.iter().map(|l| l.tiles[t].len()).sum::<usize>(),
                "closed": report.is_closed(),
                "shells": report.components,
                "volume_mm3": report.volume,
                "expected_volume_mm3": expected,
            });
            Ok((json, named))
        })
        .collect()
}

/// The summary of a loft.
pub fn summary_json(
    loft: &Loft,
    tiles: Vec<serde_json::Value>,
    kit: serde_json::Value,
) -> serde_json::Value {
    let p = &loft.params;
    let mut warnings = Vec::new();
    if let Some(c) = loft.crossing_without_scaling {
        warnings.push(format!(
            "without scaling the lines would cross (lines {} and {} on layer {}): the ramp {} \
             keeps them apart",
            c.lines.0 + 1,
            c.lines.1 + 1,
            c.layer + 1,
            p.ramp.text()
        ));
    }
    let bad: Vec<usize> = loft
        .layers
        .iter()
        .enumerate()
        .filter(|(_, l)| !l.report.partition)
        .map(|(i, _)| i + 1)
        .collect();
    if !bad.is_empty() {
        warnings.push(format!("layers {bad:?} do not partition the domain"));
    }
    let curve: usize = loft.layers.iter().map(|l| l.report.curve_violations).sum();
    if curve > 0 {
        warnings.push(format!(
            "the curve condition fails at {curve} corners (three cells of one line meet)"
        ));
    }
    serde_json::json!({
        "pattern": p.pattern.name(),
        "cells": p.cells,
        "lines": loft.lines.len(),
        "sites": p.sites,
        "layers": p.layers,
        "length": p.length,
        "threshold": std::f64::consts::SQRT_2,
        "case": loft.case.number(),
        "offset": p.offset,
        "ramp": p.ramp.text(),
        "bell_mid": loft.bell_mid,
        "rotation_deg": p.rotation_deg,
        "rate": p.rate.name(),
        "sense": p.sense.name(),
        "depth": p.depth,
        "depth_case": loft::depth_case(p.depth),
        "depth_mm": loft.depth_mm(),
        "size_mm": p.size_mm,
        "cross_without_scaling": loft.crossing_without_scaling.is_some(),
        "warnings": warnings,
        "layer_checks": loft.layers.iter().enumerate().map(|(i, l)| {
            let mut v = serde_json::to_value(&l.report).expect("report serialises");
            v["layer"] = serde_json::json!(i + 1);
            v["angle_deg"] = serde_json::json!(l.state.angle.to_degrees());
            v["scale"] = serde_json::json!(l.state.scale);
            v
        }).collect::<Vec<_>>(),
        "tiles": tiles,
        "kit": kit,
    })
}

fn print_warnings(summary: &serde_json::Value) {
    if let Some(ws) = summary["warnings"].as_array() {
        for w in ws {
            super::print::err_line(&format!("warning: {}", w.as_str().unwrap_or_default()));
        }
    }
}

pub fn run(c: LoftCmd) -> CliResult {
    let t0 = Instant::now();
    let req = c.request()?;
    let mut out = KitWriter::new(&c.out).kind("loft").force(c.force);
    let mut summary = make(&req, &mut out)?;
    out.commit().map_err(CliError::write)?;
    print_warnings(&summary);
    summary["seconds"] = serde_json::json!(t0.elapsed().as_secs_f64());
    super::print::outln(serde_json::to_string_pretty(&summary).expect("serialises"))?;
    Ok(0)
}

/// Runs a job's `[loft]` section into `dir` (a `build` kit); `source` names the job in errors.
pub fn build_job(
    job: &wovenfold::job::Job,
    section: &wovenfold::job::LoftSection,
    dir: &Path,
    force: bool,
    source: &str,
) -> CliResult {
    let in_job = |e: CliError| CliError {
        code: e.code,
        message: format!("{source}: {}", e.message),
    };
    let params = section.params().map_err(|e| in_job(CliError::input(e)))?;
    let formats = parse_formats(&section.formats, "loft.formats").map_err(in_job)?;
    let kit = section.sheets.then(|| KitOptions {
        material: {
            let p = job.resolve(&section.material);
            if job.base_dir.is_some() && p.is_file() {
                p.to_string_lossy().into_owned()
            } else {
                section.material.clone()
            }
        },
        sheet: section.sheet.clone(),
        profile: section.profile.clone(),
        catalogues: section.catalogues.iter().map(|c| job.resolve(c)).collect(),
        thickness_mm: section.thickness_mm,
        rod_mm: section.rod_mm,
        margin_mm: section.margin_mm,
        pdf: section.pdf,
    });
    let req = LoftRequest {
        params,
        formats,
        kit,
        prefix: "loft.".into(),
    };
    let mut out = KitWriter::new(dir).kind("build").force(force);
    let summary = make(&req, &mut out).map_err(in_job)?;
    let written = out.commit().map_err(CliError::write)?;
    print_warnings(&summary);
    super::print::outln(format!(
        "wrote {} files to {}",
        written.files.len(),
        dir.display()
    ))?;
    Ok(0)
}
