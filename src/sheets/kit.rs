//! The sheets stage end to end: nets + names of material, sheet and profile -> SVG sheets and a
//! PDF, in memory. The `sheets` command and the `build` job both call [`make_sheets`].

use super::compose::{ComposeError, ComposeInput, ComposeOptions, ComposeReport, compose};
use super::drawing::Operation;
use super::material::{Catalogue, MaterialError};
use super::{pdf, svg};
use crate::net::Net;
use std::path::PathBuf;

/// What to make.
#[derive(Debug, Clone)]
pub struct SheetsRequest {
    /// (tile name, net, copies).
    pub nets: Vec<(String, Net, usize)>,
    /// Material name, or a path to a material TOML file.
    pub material: String,
    /// Sheet name (A4, Letter, A3, bed-600x400, ...) or "WxH" in mm.
    pub sheet: String,
    /// Colour profile name.
    pub profile: String,
    /// User catalogue files (materials, sheets, profiles) merged over the built-in templates.
    pub catalogues: Vec<PathBuf>,
    /// Title shown on every sheet.
    pub title: String,
    /// The job's key parameters, one line each, shown on every sheet.
    pub params_text: Vec<String>,
    /// Also render the PDF.
    pub pdf: bool,
}

/// The rendered sheets.
#[derive(Debug, Clone)]
pub struct SheetFiles {
    /// One SVG document per sheet, in order.
    pub svgs: Vec<String>,
    /// The PDF of all sheets, if requested.
    pub pdf: Option<Vec<u8>>,
    /// What composition did.
    pub report: ComposeReport,
    /// The names actually used: material, sheet, profile.
    pub used: [String; 3],
}

/// Why sheets could not be made.
#[derive(Debug, thiserror::Error)]
pub enum SheetsError {
    /// A material, sheet or profile is unknown or malformed.
    #[error(transparent)]
    Material(#[from] MaterialError),
    /// Composition failed (a part larger than the sheet, kerf too large, ...).
    #[error(transparent)]
    Compose(#[from] ComposeError),
}

/// `#rrggbb` to RGB bytes (black for anything else; profiles are validated on load).
pub fn hex_rgb(s: &str) -> [u8; 3] {
    let h = s.trim_start_matches('#');
    let byte = |i: usize| {
        h.get(i..i + 2)
            .and_then(|x| u8::from_str_radix(x, 16).ok())
            .unwrap_or(0)
    };
    if h.len() == 6 {
        [byte(0), byte(2), byte(4)]
    } else {
        [0, 0, 0]
    }
}

/// Composes and renders the sheets.
pub fn make_sheets(req: &SheetsRequest) -> Result<SheetFiles, SheetsError> {
    let mut cat = Catalogue::builtin();
    for f in &req.catalogues {
        cat.merge_file(f)?;
    }
    let material = cat.material_arg(&req.material)?;
    let sheet = cat.sheet(&req.sheet)?;
    let profile = cat.profile(&req.profile)?.clone();
    let input = ComposeInput {
        nets: req.nets.clone(),
        material: material.clone(),
        sheet: sheet.clone(),
        profile: profile.clone(),
        title: req.title.clone(),
        params_text: req.params_text.clone(),
        options: ComposeOptions::default(),
    };
    let comp = compose(&input)?;
    let svgs = comp
        .drawings
        .iter()
        .map(|d| svg::write_svg(d, &profile))
        .collect();
    let pdf = req.pdf.then(|| {
        let colours = |op: Operation| hex_rgb(profile.colour(op));
        pdf::write_pdf_with(
            &comp.drawings,
            &pdf::PdfOptions {
                colours: &colours,
                stroke_mm: profile.stroke_mm,
                legend: !profile.print,
            },
        )
    });
    Ok(SheetFiles {
        svgs,
        pdf,
        report: comp.report,
        used: [material.name, sheet.name, profile.name],
    })
}

/// The report as JSON (per-sheet utilisation, parts per sheet, notes).
pub fn report_json(files: &SheetFiles) -> serde_json::Value {
    let r = &files.report;
    let per_sheet: Vec<usize> = (0..r.sheets)
        .map(|s| r.parts.iter().filter(|p| p.sheet == s).count())
        .collect();
    serde_json::json!({
        "material": files.used[0],
        "sheet": files.used[1],
        "profile": files.used[2],
        "sheets": r.sheets,
        "parts": r.parts.len(),
        "parts_per_sheet": per_sheet,
        "utilisation": r.utilisation,
        "kerf_mm": r.kerf_mm,
        "folds_without_dashes": r.folds_without_dashes,
        "slits": r.slits,
        "notes": r.notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_colours() {
        assert_eq!(hex_rgb("#ff8000"), [255, 128, 0]);
        assert_eq!(hex_rgb("nonsense"), [0, 0, 0]);
    }
}
