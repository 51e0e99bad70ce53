//! `build`'s assembly instructions: gathers what `assembly.pdf` is made from (the weave, the
//! net and mesh of each type, the sheet numbers its parts were cut from) and adds the PDF to
//! the kit.

use std::path::Path;
use wovenfold::assembly::{Kit, KitType, MagnetInfo, Paper, assembly_pdf};
use wovenfold::job::Job;
use wovenfold::mesh::Mesh;
use wovenfold::net::Net;
use wovenfold::output::KitWriter;
use wovenfold::sheets::compose::ComposeReport;
use wovenfold::weave::Weave;

/// One type's net and mesh, with its label and count.
pub struct TypeNet {
    /// The label (the sheets' part label prefix).
    pub label: String,
    /// The net.
    pub net: Net,
    /// The mesh the net refers to.
    pub mesh: Mesh,
    /// Copies.
    pub count: usize,
    /// Mirror of another type.
    pub mirror_of: Option<String>,
}

/// The sheets (1-based) holding parts of the tile named `label` or `name` in the sheets'
/// report (a weave names its nets by type label, the one-tile job by the part name).
fn sheets_of(report: Option<&ComposeReport>, label: &str, name: &str) -> Vec<usize> {
    let mut v: Vec<usize> = report
        .map(|r| {
            r.parts
                .iter()
                .filter(|p| p.tile == label || p.tile == name.trim())
                .map(|p| p.sheet + 1)
                .collect()
        })
        .unwrap_or_default();
    v.sort_unstable();
    v.dedup();
    v
}

/// The job's name as printed: its file name, or "default job".
pub fn job_name(_job: &Job, source: Option<&Path>) -> String {
    match source {
        Some(p) => format!(
            "job {}",
            p.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| p.display().to_string())
        ),
        None => "default job (wovenfold build)".to_string(),
    }
}

/// Adds `assembly.pdf` to the kit in `dir`; `magnets` is the plan `magnets.json` is written
/// from (`None` when the kit has no magnets).
#[allow(clippy::too_many_arguments)]
pub fn add_assembly(
    out: &mut KitWriter,
    dir: &Path,
    job: &Job,
    job_name: &str,
    weave: Option<&Weave>,
    types: &[TypeNet],
    report: Option<&ComposeReport>,
    magnets: Option<&wovenfold::magnets::MagnetPlan>,
) -> String {
    let p = job
        .tile_params()
        .unwrap_or_else(|_| wovenfold::TileParams::default());
    let smooth = if p.smoothing.rounds == 0 {
        "unsmoothed".to_string()
    } else {
        format!("{} x{}", p.smoothing.scheme, p.smoothing.rounds)
    };
    let tile_line = format!("tile a={} b={} {smooth}, cell {} mm", p.a, p.b, p.size_mm);
    let mut lines = vec![tile_line.clone()];
    let mut params = tile_line;
    if let Some(w) = weave {
        let grid = format!(
            "{} layout, pattern {}, {} x {} cells (columns x rows), {} tiles",
            w.spec.layout.name(),
            w.spec.pattern.spec,
            w.spec.cols,
            w.spec.rows,
            w.tiles.len()
        );
        params = format!(
            "{params}; {} {} {}x{}",
            w.spec.layout.name(),
            w.spec.pattern.spec,
            w.spec.cols,
            w.spec.rows
        );
        lines.push(grid);
        params = match magnets {
            Some(m) => format!(
                "{params}; magnets {} x {} mm",
                m.spec.diameter_mm, m.spec.height_mm
            ),
            None => format!("{params}; no magnets"),
        };
        if let Some(r) = w.radius_mm {
            // To 0.01 mm: a builder measures with a ruler, not to 15 digits.
            let mm = |v: f64| {
                let t = format!("{v:.2}");
                t.trim_end_matches('0').trim_end_matches('.').to_string()
            };
            lines.push(format!(
                "radius {} mm (axis to cell centres), radial depth {} mm",
                mm(r),
                mm(w.thickness_mm)
            ));
        }
    }
    lines.push(format!(
        "material {}, sheets {}, profile {}",
        job.sheets.material, job.sheets.sheet, job.sheets.profile
    ));
    let kit = Kit {
        job: job_name.to_string(),
        params,
        params_lines: lines,
        paper: Paper::for_sheet(&job.sheets.sheet),
        material: job.sheets.material.clone(),
        weave,
        types: types
            .iter()
            .map(|t| KitType {
                label: t.label.clone(),
                mesh: &t.mesh,
                net: &t.net,
                count: t.count,
                sheets: sheets_of(report, &t.label, &t.net.name),
                mirror_of: t.mirror_of.clone(),
            })
            .collect(),
        magnets: magnets.map(MagnetInfo::from_plan),
    };
    out.add(dir.join("assembly.pdf"), assembly_pdf(&kit));
    "assembly.pdf".to_string()
}
