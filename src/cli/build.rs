//! `wovenfold build`: runs a job (the embedded default when no file is given).

use super::tile::{encode_mesh, mesh_header, stats_json};
use super::{CliError, CliResult};
use clap::Args;
use std::path::PathBuf;
use wovenfold::job::{DEFAULT_JOB, Job};
use wovenfold::mesh::obj;
use wovenfold::output::KitWriter;
use wovenfold::sheets::kit::SheetsError;
use wovenfold::sheets::material::MaterialError;
use wovenfold::{Part, Tile, unfold};

#[derive(Debug, Args)]
pub struct BuildCmd {
    /// The job file (TOML). Without it, the embedded default job runs.
    pub job: Option<PathBuf>,
    /// Output directory. It is replaced as a whole: a failed run leaves it as it was, a later
    /// run leaves none of an earlier run's files behind.
    #[arg(short = 'o', long, default_value = "wovenfold-out")]
    pub out: PathBuf,
    /// Print the embedded default job and exit.
    #[arg(long)]
    pub print_default: bool,
    /// Write into a non-empty folder that holds no wovenfold kit (its other files are kept), or
    /// replace a kit of another command (`sheets`) there.
    #[arg(long)]
    pub force: bool,
    /// Where the edge-match numbers go (overrides the job's [sheets] labels): faces, tabs or
    /// none.
    #[arg(long, value_parser = ["faces", "tabs", "none"])]
    pub labels: Option<String>,
}

/// A sheets error from a job, naming the job's key instead of a command-line flag.
fn job_sheets_error(e: SheetsError) -> String {
    match &e {
        SheetsError::Material(MaterialError::Unknown { kind, .. }) => {
            format!("sheets.{kind}: {e}")
        }
        SheetsError::Material(MaterialError::Invalid { file, .. }) if file.starts_with("--") => {
            let text = e.to_string();
            let rest = text.strip_prefix(file.as_str()).unwrap_or(&text);
            format!("sheets.{}{rest}", file.trim_start_matches('-'))
        }
        _ => e.to_string(),
    }
}

/// The name of a part with the tile's parameters, as printed on every part of the sheets:
/// `warp a0.8 b0.5 n0 50mm` (n: smoothing rounds).
pub fn part_name(part: Part, p: &wovenfold::TileParams) -> String {
    let f = wovenfold::sheets::compose::fmt_mm;
    format!(
        "{} a{} b{} n{} {}mm",
        part.name(),
        f(p.a),
        f(p.b),
        p.smoothing.rounds,
        f(p.size_mm)
    )
}

pub fn run(c: BuildCmd) -> CliResult {
    if c.print_default {
        super::print::out(DEFAULT_JOB)?;
        return Ok(0);
    }
    let (mut job, source) = match &c.job {
        Some(p) => (
            Job::load(p).map_err(|e| CliError::input(format!("{}: {e}", p.display())))?,
            p.display().to_string(),
        ),
        None => (Job::default_job(), "embedded default job".to_string()),
    };
    if let Some(l) = &c.labels {
        job.sheets.labels = l.clone();
    }
    if let Some(section) = &job.loft {
        return super::loft::build_job(&job, section, &c.out, c.force, &source);
    }
    // From here on every error is about the job: name its file.
    let in_job = |e: &dyn std::fmt::Display| CliError::input(format!("{source}: {e}"));
    let params = job.tile_params().map_err(|e| in_job(&e))?;
    let tile = Tile::new(&params).map_err(|e| in_job(&e))?;
    let mut out = KitWriter::new(&c.out).kind("build").force(c.force);
    let mut files: Vec<String> = Vec::new();
    let mut add = |out: &mut KitWriter, name: String, bytes: Vec<u8>| {
        files.push(name.clone());
        out.add(&name, bytes);
    };
    let mut parts_json = Vec::new();
    for part in job.parts().map_err(|e| in_job(&e))? {
        let meshes = tile.part_mm(part);
        for fmt in &job.output.formats {
            let name = format!("{}.{fmt}", part.name());
            for (path, objects) in super::tile::mesh_files(std::path::Path::new(&name), &meshes) {
                let bytes = encode_mesh(&path, &objects, &mesh_header(&tile, part))?;
                add(&mut out, path.display().to_string(), bytes);
            }
        }
        parts_json.push(stats_json(&tile, part, &meshes));
    }
    let mut net_json = serde_json::Value::Null;
    let mut sheets_json = serde_json::Value::Null;
    let mut files_made: Vec<String> = Vec::new();
    let mut weave_json = serde_json::Value::Null;
    if let Some(section) = &job.weave {
        let name = super::assembly::job_name(&job, c.job.as_deref());
        let r = super::weave::build_job(&job, section, &tile, &c.out, &mut out, &name).map_err(
            |e| CliError {
                code: e.code,
                message: format!("{source}: {}", e.message),
            },
        )?;
        weave_json = r.summary;
        net_json = r.nets;
        sheets_json = r.sheets;
        files_made.extend(r.files);
    } else if job.net.enabled {
        let mut report = None;
        let mut drawn = None;
        let mesh = tile.part_mm(Part::Warp).remove(0).1;
        let mut u = unfold::unfold(&mesh, &job.unfold_options()).map_err(|e| in_job(&e))?;
        u.net.name = part_name(Part::Warp, &params);
        if u.overlaps > 0 {
            return Err(CliError::failed(format!(
                "the net has {} overlapping pairs; nothing was written",
                u.overlaps
            )));
        }
        let title = format!("net of the tile a={} b={}", params.a, params.b);
        add(&mut out, "net.json".into(), u.net.to_json().into_bytes());
        add(
            &mut out,
            "net.obj".into(),
            obj::write_obj(&[("net_mesh", &u.mesh)], &title).into_bytes(),
        );
        add(
            &mut out,
            "net-preview.svg".into(),
            wovenfold::preview::net_svg(&u.net, &title).into_bytes(),
        );
        net_json = super::unfold::summary_json(&u, None);
        if job.sheets.enabled {
            let p = &params;
            let req = wovenfold::sheets::kit::SheetsRequest {
                nets: vec![(u.net.name.clone(), u.net.clone(), job.sheets.copies)],
                material: job.material_arg(),
                sheet: job.sheets.sheet.clone(),
                profile: job.sheets.profile.clone(),
                catalogues: job.catalogue_paths(),
                title: format!("wovenfold tile a={} b={}", p.a, p.b),
                params_text: vec![
                    format!(
                        "a={} b={} {} x{} cell {} mm",
                        p.a, p.b, p.smoothing.scheme, p.smoothing.rounds, p.size_mm
                    ),
                    format!("copies {} ({})", job.sheets.copies, job.sheets.material),
                ],
                pdf: job.sheets.pdf,
                valleys_from_back: job.sheets.valleys_back,
                options: job.sheets.compose_options(),
            };
            let files = wovenfold::sheets::kit::make_sheets(&req)
                .map_err(|e| in_job(&job_sheets_error(e)))?;
            files_made.extend(super::sheets::add_files(&mut out, &c.out, &files));
            sheets_json = wovenfold::sheets::kit::report_json(&files);
            drawn = files.nets.first().cloned();
            report = Some(files.report);
        }
        // The folding guide of the one tile, with the net as drawn on the sheets (split into
        // pieces where it did not fit).
        let guide = super::assembly::TypeNet {
            label: "tile".into(),
            net: drawn.map_or_else(
                || u.net.clone(),
                |d| wovenfold::assembly::fold::rejoin_pieces(&d, &u.net),
            ),
            mesh: u.mesh.clone(),
            count: if job.sheets.enabled {
                job.sheets.copies
            } else {
                1
            },
            mirror_of: None,
        };
        let name = super::assembly::job_name(&job, c.job.as_deref());
        files_made.push(super::assembly::add_assembly(
            &mut out,
            std::path::Path::new(""),
            &job,
            &name,
            None,
            &[guide],
            report.as_ref(),
            None,
        ));
    }
    let mut summary = serde_json::json!({
        "job": source,
        "tile": {
            "a": params.a, "b": params.b,
            "smooth": params.smoothing.rounds, "scheme": params.smoothing.scheme.name(),
            "size_mm": params.size_mm,
        },
        "parts": parts_json,
        "net": net_json,
        "sheets": sheets_json,
        "files": files.iter().chain(files_made.iter()).collect::<Vec<_>>(),
    });
    if !weave_json.is_null() {
        summary["weave"] = weave_json;
    }
    let text = serde_json::to_string_pretty(&summary).expect("summary serialises") + "\n";
    out.add("summary.json", text);
    let written = out.commit().map_err(CliError::write)?;
    super::print::outln(format!(
        "wrote {} files to {}",
        written.files.len(),
        c.out.display()
    ))?;
    Ok(0)
}
