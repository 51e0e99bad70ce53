//! `wovenfold sweep`: unfolds a grid of tiles in parallel and reports, per scheme and
//! smoothing level, success rate (one piece, no overlap, every tab that has room placed),
//! pieces, overlaps, missing tabs, edges too short for a tab, weakest hinge and time.

use super::{CliError, CliResult};
use clap::Args;
use rayon::prelude::*;
use std::path::PathBuf;
use std::time::Instant;
use wovenfold::output::write_atomic;
use wovenfold::params::MAX_SMOOTHING;
use wovenfold::unfold::{self, UnfoldOptions};
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

#[derive(Debug, Args)]
pub struct SweepCmd {
    /// Highest smoothing level swept (0..=6).
    #[arg(long, default_value_t = 4,
          value_parser = super::args::ranged::<u32>(0, MAX_SMOOTHING as i128))]
    pub max_smooth: u32,
    /// Step of a (from 0.5 to 1.0).
    #[arg(long, default_value_t = 0.05)]
    pub a_step: f64,
    /// Step of b (from 0 to 1).
    #[arg(long, default_value_t = 0.1)]
    pub b_step: f64,
    /// Cell edge in mm.
    #[arg(long, default_value_t = 50.0)]
    pub size: f64,
    /// Also write the per-tile results and the summary as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

#[derive(Debug, Clone, serde::Serialize)]
struct Row {
    a: f64,
    b: f64,
    scheme: &'static str,
    smooth: u32,
    pieces: usize,
    overlaps: usize,
    missing_tabs: usize,
    short_edges: usize,
    min_hinge_mm: f64,
    seconds: f64,
    ok: bool,
}

fn steps(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step + 1e-9).floor() as usize;
    (0..=n).map(|i| from + step * i as f64).collect()
}

pub fn run(c: SweepCmd) -> CliResult {
    if c.max_smooth > MAX_SMOOTHING {
        return Err(CliError::input(format!(
            "max-smooth = {} is out of range: allowed 0..={MAX_SMOOTHING}",
            c.max_smooth
        )));
    }
    for (name, v) in [("a-step", c.a_step), ("b-step", c.b_step)] {
        if !(v.is_finite() && (0.01..=1.0).contains(&v)) {
            return Err(CliError::input(format!(
                "{name} = {v} is out of range: allowed 0.01..=1"
            )));
        }
    }
    wovenfold::params::validate_size("size", c.size).map_err(CliError::input)?;
    let mut jobs = Vec::new();
    for n in 0..=c.max_smooth {
        for scheme in Scheme::ALL {
            if n == 0 && scheme != Scheme::Corner {
                continue; // unsmoothed: the scheme does not matter
            }
            for &a in &steps(0.5, 1.0, c.a_step) {
                for &b in &steps(0.0, 1.0, c.b_step) {
                    jobs.push((a, b.min(1.0), scheme, n));
                }
            }
        }
    }
    let opts = UnfoldOptions::default();
    let size = c.size;
    let rows: Vec<Row> = jobs
        .par_iter()
        .map(|&(a, b, scheme, n)| {
            let p = TileParams::new(a.min(1.0), b, Smoothing { scheme, rounds: n }, size)
                .map_err(CliError::input)?;
            let tile = Tile::new(&p).map_err(CliError::input)?;
            let mesh = tile.scaled();
            let t0 = Instant::now();
            let u = unfold::unfold(&mesh, &opts).map_err(CliError::failed)?;
            let seconds = t0.elapsed().as_secs_f64();
            let pieces = u.net.pieces.len();
            Ok(Row {
                a,
                b,
                scheme: scheme.name(),
                smooth: n,
                pieces,
                overlaps: u.overlaps,
                missing_tabs: u.tabs.missing,
                short_edges: u.tabs.short,
                min_hinge_mm: u.net.min_hinge().unwrap_or(0.0),
                seconds,
                ok: pieces == 1 && u.overlaps == 0 && u.tabs.missing == 0,
            })
        })
        .collect::<Result<_, CliError>>()?;
    let mut table = format!(
        "{:<7} {:>6} {:>6} {:>8} {:>10} {:>9} {:>13} {:>12} {:>13} {:>10} {:>10}",
        "scheme",
        "smooth",
        "tiles",
        "success",
        "max pieces",
        "overlaps",
        "missing tabs",
        "short edges",
        "min hinge mm",
        "mean ms",
        "max ms"
    );
    table.push('\n');
    let mut groups = Vec::new();
    for n in 0..=c.max_smooth {
        for scheme in Scheme::ALL {
            let g: Vec<&Row> = rows
                .iter()
                .filter(|r| r.smooth == n && r.scheme == scheme.name())
                .collect();
            if g.is_empty() {
                continue;
            }
            let ok = g.iter().filter(|r| r.ok).count();
            let maxp = g.iter().map(|r| r.pieces).max().unwrap_or(0);
            let ov: usize = g.iter().map(|r| r.overlaps).sum();
            let mt: usize = g.iter().map(|r| r.missing_tabs).sum();
            let short: usize = g.iter().map(|r| r.short_edges).sum();
            let hinge = g
                .iter()
                .map(|r| r.min_hinge_mm)
                .fold(f64::INFINITY, f64::min);
            let mean = g.iter().map(|r| r.seconds).sum::<f64>() / g.len() as f64 * 1e3;
            let max = g.iter().map(|r| r.seconds).fold(0.0, f64::max) * 1e3;
            table.push_str(&format!(
                "{:<7} {:>6} {:>6} {:>7.1}% {:>10} {:>9} {:>13} {:>12} {:>13.2} {:>10.2} {:>10.2}",
                scheme.name(),
                n,
                g.len(),
                100.0 * ok as f64 / g.len() as f64,
                maxp,
                ov,
                mt,
                short,
                hinge,
                mean,
                max
            ));
            table.push('\n');
            groups.push(serde_json::json!({
                "scheme": scheme.name(), "smooth": n, "tiles": g.len(), "success": ok,
                "max_pieces": maxp, "overlaps": ov, "missing_tabs": mt, "short_edges": short,
                "min_hinge_mm": hinge, "mean_ms": mean, "max_ms": max,
            }));
        }
    }
    let summary = serde_json::json!({ "size_mm": size, "groups": groups });
    // The file first: a closed standard output must not cost the results.
    if let Some(path) = &c.json {
        let all = serde_json::json!({ "summary": summary, "tiles": rows });
        write_atomic(
            path,
            serde_json::to_string_pretty(&all).expect("json").as_bytes(),
        )
        .map_err(CliError::write)?;
    }
    super::print::out(&format!("{table}{summary}\n"))?;
    Ok(0)
}
