//! The sheets stage end to end: nets + names of material, sheet and profile -> SVG sheets and a
//! PDF, in memory. The `sheets` command and the `build` job both call [`make_sheets`].

use super::compose::{ComposeError, ComposeInput, ComposeOptions, ComposeReport, compose};
use super::drawing::{Anchor, Drawing, Operation, TextItem};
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
    /// Laser profiles: move valley folds to a mirrored back sheet per sheet, so they are scored
    /// from the back (the operator turns the sheet over left to right).
    pub valleys_from_back: bool,
    /// Layout settings (label sizes, where the edge-match numbers go, ...).
    pub options: ComposeOptions,
}

/// The rendered sheets.
#[derive(Debug, Clone)]
pub struct SheetFiles {
    /// One SVG document per sheet, in order.
    pub svgs: Vec<String>,
    /// With `valleys_from_back`: the mirrored back of each sheet (valley folds only).
    pub backs: Vec<String>,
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
        options: req.options,
    };
    let comp = compose(&input)?;
    let split = req.valleys_from_back && !profile.print;
    let mut svgs = Vec::new();
    let mut backs = Vec::new();
    for (i, d) in comp.drawings.iter().enumerate() {
        if split {
            let (front, back) = valleys_to_back(d, i + 1);
            svgs.push(svg::write_svg(&front, &profile));
            backs.push(svg::write_svg(&back, &profile));
        } else {
            svgs.push(svg::write_svg(d, &profile));
        }
    }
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
        backs,
        pdf,
        report: comp.report,
        used: [material.name, sheet.name, profile.name],
    })
}

/// Splits a sheet into its front (without valley folds) and its back: the valley folds
/// mirrored left to right (x -> width - x), so that after the sheet is turned over about its
/// vertical centre line they fall on the folds, plus a note on the annotation layer.
pub fn valleys_to_back(d: &Drawing, number: usize) -> (Drawing, Drawing) {
    let mut front = d.clone();
    front.paths.retain(|p| p.op != Operation::FoldValley);
    let mut back = d.clone();
    back.title = format!("{} (back of sheet {number})", d.title);
    back.texts.clear();
    back.paths = d
        .paths
        .iter()
        .filter(|p| p.op == Operation::FoldValley)
        .map(|p| {
            let mut q = p.clone();
            for pt in &mut q.points {
                pt.x = d.width_mm - pt.x;
            }
            q
        })
        .collect();
    back.texts.push(TextItem::note(
        glam::DVec2::new(10.0, d.height_mm - 6.0),
        3.5,
        Anchor::Start,
        &format!(
            "BACK of sheet {number}: valley scores. Turn the cut sheet over left to right, \
             same corner at the origin."
        ),
    ));
    (front, back)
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
    fn valleys_move_to_a_mirrored_back() {
        use crate::sheets::drawing::{LineStyle, PathItem};
        let path = |op, x: f64| PathItem {
            op,
            points: vec![glam::DVec2::new(x, 5.0), glam::DVec2::new(x + 2.0, 5.0)],
            closed: false,
            filled: false,
            style: LineStyle::Solid,
            part: None,
        };
        let d = Drawing {
            width_mm: 100.0,
            height_mm: 50.0,
            title: "t".into(),
            profile: "boxes".into(),
            paths: vec![
                path(Operation::FoldValley, 10.0),
                path(Operation::OuterCut, 0.0),
            ],
            texts: Vec::new(),
        };
        let (front, back) = valleys_to_back(&d, 1);
        assert!(front.paths.iter().all(|p| p.op != Operation::FoldValley));
        assert_eq!(front.paths.len(), 1);
        assert_eq!(back.paths.len(), 1);
        assert_eq!(back.paths[0].points[0].x, 90.0);
        assert_eq!(back.paths[0].points[1].x, 88.0);
    }

    #[test]
    fn hex_colours() {
        assert_eq!(hex_rgb("#ff8000"), [255, 128, 0]);
        assert_eq!(hex_rgb("nonsense"), [0, 0, 0]);
    }
}
