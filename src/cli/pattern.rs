//! `wovenfold pattern SPEC [--json]`: the period matrix, its notations and the hang-together
//! verdict with the liftable set.

use super::{CliError, CliResult};
use clap::Args;
use wovenfold::weave::Pattern;
use wovenfold::weave::hang::{Verdict, hang_together};
use wovenfold::weave::pattern::rows_text;

#[derive(Debug, Args)]
pub struct PatternCmd {
    /// The pattern: plain, twill-2/1, satin-5, basket-2, a/b/c (2/2/1), (N16,s) ((C,2)) or
    /// matrix:ROW/ROW (first row = row 0, 1 = warp over).
    pub spec: String,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The pattern report as JSON.
pub fn report_json(p: &Pattern, v: &Verdict) -> serde_json::Value {
    let m: Vec<Vec<u8>> = p
        .matrix
        .iter()
        .map(|r| r.iter().map(|&b| b as u8).collect())
        .collect();
    let (pr, pc) = p.period();
    serde_json::json!({
        "spec": p.spec,
        "matrix": m,
        "period": [pr, pc],
        "hangs_together": v.hangs_together,
        "liftable": v.liftable.as_ref().map(|l| serde_json::json!({"warps": l.warps, "wefts": l.wefts})),
        "notations": p.notations(),
    })
}

pub fn run(c: PatternCmd) -> CliResult {
    let p = Pattern::parse(&c.spec).map_err(CliError::input)?;
    let v = hang_together(&p.matrix);
    if c.json {
        super::print::outln(report_json(&p, &v))?;
        return Ok(0);
    }
    let (pr, pc) = p.period();
    let mut s = format!(
        "pattern {}: {} rows (wefts) x {} columns (warps), smallest period {pr} x {pc}\n",
        p.spec,
        p.rows(),
        p.cols()
    );
    s.push_str(&p.picture());
    s.push_str(&format!("matrix: {} (row 0 first)\n", rows_text(&p.matrix)));
    match &v.liftable {
        None => s.push_str("hangs together: yes\n"),
        Some(l) => s.push_str(&format!(
            "hangs together: NO, it falls apart: warps {:?} and wefts {:?} of each period can be \
             lifted off the top\n",
            l.warps, l.wefts
        )),
    }
    s.push_str(&format!("notations: {}\n", p.notations().join(", ")));
    super::print::out(&s)?;
    Ok(0)
}
