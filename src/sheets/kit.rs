//! The sheets stage end to end: nets + names of material, sheet and profile -> SVG sheets and a
//! PDF, in memory. The `sheets` command and the `build` job both call [`make_sheets`].

use super::compose::marks::PocketMark;
use super::compose::{
    ComposeError, ComposeInput, ComposeOptions, ComposeReport, compose_with_pockets,
};
use super::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use super::material::{Catalogue, MaterialError};
use super::{pdf, svg};
use crate::net::Net;
use glam::DVec2;
use std::path::PathBuf;

/// The colour profile the PDF is drawn with when the job's profile is a laser profile.
pub const PRINT_PROFILE: &str = "print";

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
    /// With `valleys_from_back` or magnet pockets: the mirrored back of each sheet (valley
    /// folds with `valleys_from_back`, the pocket marks: the inside of the tiles).
    pub backs: Vec<String>,
    /// The PDF of all sheets, if requested.
    pub pdf: Option<Vec<u8>>,
    /// What composition did.
    pub report: ComposeReport,
    /// The nets as drawn (split where a piece did not fit the sheet), in request order.
    pub nets: Vec<Net>,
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
    make_sheets_with_pockets(req, &[])
}

/// True when the drawing holds magnet pocket marks (they go on the back of the sheet).
fn has_marks(d: &Drawing) -> bool {
    d.paths.iter().any(|p| p.op == Operation::PocketMark)
        || d.texts.iter().any(|t| t.op == Operation::PocketMark)
}

/// [`make_sheets`] with magnet pockets: `pockets[k]` are the marks of `req.nets[k]` (see
/// [`super::compose::compose_with_pockets`]). The marks go on the inside of the tiles, the
/// back of the sheet: laser jobs get a mirrored back sheet per sheet (with registration
/// holes, as for valleys scored from the back), printed jobs a mirrored back page after each
/// sheet (double-sided printing), in the SVGs and the PDF alike.
pub fn make_sheets_with_pockets(
    req: &SheetsRequest,
    pockets: &[Vec<PocketMark>],
) -> Result<SheetFiles, SheetsError> {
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
    let comp = compose_with_pockets(&input, pockets)?;
    let valleys = req.valleys_from_back && !profile.print;
    // Every sheet gets a back when any has one, so that back N belongs to sheet N.
    let split = valleys || comp.drawings.iter().any(has_marks);
    let mut svgs = Vec::new();
    let mut backs = Vec::new();
    for (i, d) in comp.drawings.iter().enumerate() {
        if split && profile.print {
            let (front, back) = print_back(d, i + 1, sheet.margin_mm);
            svgs.push(svg::write_svg(&front, &profile));
            backs.push(svg::write_svg(&back, &profile));
        } else if split {
            let (front, back) = split_back(d, i + 1, sheet.margin_mm, valleys);
            svgs.push(svg::write_svg(&front, &profile));
            backs.push(svg::write_svg(&back, &profile));
        } else {
            svgs.push(svg::write_svg(d, &profile));
        }
    }
    let pdf = if req.pdf {
        // The PDF is for printing whatever the laser profile: laser jobs are composed again
        // with the print profile (black lines, dashed and dash-dot folds, shaded tabs, the
        // legend, no kerf), printed jobs as they are.
        let (print, pcomp) = if profile.print {
            (profile.clone(), comp.clone())
        } else {
            let print = cat.profile(PRINT_PROFILE)?.clone();
            let pcomp = compose_with_pockets(
                &ComposeInput {
                    profile: print.clone(),
                    ..input.clone()
                },
                pockets,
            )?;
            (print, pcomp)
        };
        // Pocket marks: each sheet is followed by its back page (print double-sided).
        let pages: Vec<Drawing> = if pcomp.drawings.iter().any(has_marks) {
            let mut v = Vec::new();
            for (i, d) in pcomp.drawings.iter().enumerate() {
                let (front, back) = print_back(d, i + 1, sheet.margin_mm);
                v.push(front);
                v.push(back);
            }
            v
        } else {
            pcomp.drawings.clone()
        };
        let colours = |op: Operation| hex_rgb(print.colour(op));
        Some(pdf::write_pdf_with(
            &pages,
            &pdf::PdfOptions {
                colours: &colours,
                stroke_mm: print.stroke_mm,
                legend: false,
                footer: false,
            },
        ))
    } else {
        None
    };
    Ok(SheetFiles {
        svgs,
        backs,
        pdf,
        nets: comp.nets.clone(),
        report: comp.report,
        used: [material.name, sheet.name, profile.name],
    })
}

/// Diameter of the registration holes cut by the back sheet (mm).
pub const REGISTRATION_HOLE_MM: f64 = 2.0;
/// Diameter of the registration rings drawn on the front sheet (mm).
pub const REGISTRATION_RING_MM: f64 = 3.0;
/// Font size of the back-sheet instructions (mm).
const STEP_TEXT_MM: f64 = 2.5;
/// Line pitch of the instructions (mm).
const STEP_LINE_MM: f64 = 3.4;

/// Centres of the three registration marks in front-sheet coordinates: top left, top right and
/// bottom left, in the middle of the margin. Three corners, not four, so that a sheet turned
/// over the wrong way (top to bottom) shows it: the holes then miss the rings. Empty when the
/// margin is narrower than a hole and a clear rim.
pub fn registration_marks(width_mm: f64, height_mm: f64, margin_mm: f64) -> Vec<DVec2> {
    if margin_mm < REGISTRATION_RING_MM + 1.0 {
        return Vec::new();
    }
    let c = 0.5 * margin_mm;
    vec![
        DVec2::new(c, c),
        DVec2::new(width_mm - c, c),
        DVec2::new(c, height_mm - c),
    ]
}

/// A circle as a closed polygon (48 sides, vertices on the circle).
fn circle(op: Operation, centre: DVec2, d: f64) -> PathItem {
    let pts = (0..48)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 48.0;
            centre + 0.5 * d * DVec2::new(a.cos(), a.sin())
        })
        .collect();
    PathItem::sheet(op, pts, true, false, LineStyle::Solid)
}

/// Lines wrapped at spaces to at most `max_w` mm at the steps' font size.
fn wrap(lines: &[String], max_w: f64) -> Vec<String> {
    let mut out = Vec::new();
    for l in lines {
        let mut cur = String::new();
        for word in l.split(' ') {
            let cand = if cur.is_empty() {
                word.to_string()
            } else {
                format!("{cur} {word}")
            };
            if !cur.is_empty() && pdf::text_width_mm(&cand, STEP_TEXT_MM) > max_w {
                out.push(std::mem::replace(&mut cur, word.to_string()));
            } else {
                cur = cand;
            }
        }
        out.push(cur);
    }
    out
}

/// Instruction lines placed in a free spot of the usable area of `d` (upright, wrapped
/// narrower until they fit), else at the top margin.
fn place_steps(d: &mut Drawing, lines: &[String], margin_mm: f64) {
    let lo = DVec2::splat(margin_mm);
    let hi = DVec2::new(d.width_mm - margin_mm, d.height_mm - margin_mm);
    let mut chosen = None;
    for max_w in [f64::INFINITY, 90.0, 70.0, 55.0, 45.0, 35.0] {
        let wrapped = wrap(lines, max_w);
        let w = wrapped
            .iter()
            .map(|l| pdf::text_width_mm(l, STEP_TEXT_MM))
            .fold(0.0, f64::max);
        let h = wrapped.len() as f64 * STEP_LINE_MM + 1.0;
        if let Some(p) = pdf::free_spot(d, DVec2::new(w + 2.0, h + 2.0), (lo, hi)) {
            chosen = Some((p + DVec2::splat(1.0), wrapped));
            break;
        }
    }
    let (corner, lines) = chosen.unwrap_or_else(|| (lo, lines.to_vec()));
    for (k, l) in lines.iter().enumerate() {
        let pos = corner + DVec2::new(0.0, (k as f64 + 0.8) * STEP_LINE_MM);
        d.texts
            .push(TextItem::note(pos, STEP_TEXT_MM, Anchor::Start, l));
    }
}

/// Splits a sheet into its front (without valley folds) and its back: the valley folds
/// mirrored left to right (x -> width - x), so that after the sheet is turned over about its
/// vertical centre line they fall on the folds.
///
/// Order that works: the BACK is run first on the uncut sheet (it cuts three small
/// registration holes in the margin, see [`registration_marks`], and scores the valleys);
/// the sheet is then turned over left to right and put back against the same corner, and the
/// FRONT is run: its rings (annotation, never cut) sit where the holes must be, so the
/// operator checks the placement with the laser's pointer before etching, scoring and cutting
/// (outer cuts last, so no part comes loose before the end). Both sheets say so in a note.
pub fn valleys_to_back(d: &Drawing, number: usize, margin_mm: f64) -> (Drawing, Drawing) {
    split_back(d, number, margin_mm, true)
}

/// The layers that go on the back of a sheet: pocket marks always, valley folds with
/// `valleys`.
fn on_back(op: Operation, valleys: bool) -> bool {
    op == Operation::PocketMark || (valleys && op == Operation::FoldValley)
}

/// The mirrored copy (x -> width - x) of the items of `d` on the back layers: upright texts
/// stay upright (their anchor moves, the glyphs are not mirrored: the back is read as is).
fn mirrored_back(d: &Drawing, valleys: bool) -> (Vec<PathItem>, Vec<TextItem>) {
    let mirror = |p: DVec2| DVec2::new(d.width_mm - p.x, p.y);
    let paths = d
        .paths
        .iter()
        .filter(|p| on_back(p.op, valleys))
        .map(|p| {
            let mut q = p.clone();
            for pt in &mut q.points {
                *pt = mirror(*pt);
            }
            q
        })
        .collect();
    let texts = d
        .texts
        .iter()
        .filter(|t| on_back(t.op, valleys))
        .map(|t| {
            let mut u = t.clone();
            u.pos = mirror(t.pos);
            u.rotate_deg = -t.rotate_deg;
            u
        })
        .collect();
    (paths, texts)
}

/// A printed sheet with pocket marks split into its front and the back page, mirrored left
/// to right, to print on the reverse of the sheet (double-sided, turning about the sheet's
/// vertical edge: "flip on long edge" for portrait pages, "short edge" for landscape). Both
/// pages say so in a note. Duplex printers register front and back within about 1-2 mm.
pub fn print_back(d: &Drawing, number: usize, margin_mm: f64) -> (Drawing, Drawing) {
    let edge = if d.height_mm >= d.width_mm {
        "long"
    } else {
        "short"
    };
    let mut front = d.clone();
    front.paths.retain(|p| !on_back(p.op, false));
    front.texts.retain(|t| !on_back(t.op, false));
    let mut back = d.clone();
    back.title = format!("{} (back of sheet {number})", d.title);
    (back.paths, back.texts) = mirrored_back(d, false);
    if !back.paths.is_empty() || !back.texts.is_empty() {
        place_steps(
            &mut front,
            &[format!(
                "Magnet pocket marks are on the next page: print it on the back of this sheet                  (double-sided, flip on {edge} edge)."
            )],
            margin_mm,
        );
    }
    place_steps(
        &mut back,
        &[
            format!(
                "BACK of sheet {number}: print on the reverse of sheet {number} (double-sided,                  flip on {edge} edge)."
            ),
            "The circles mark the magnet pockets on the inside of the tiles: glue each magnet              on its circle, the pole printed in it against the card."
                .to_string(),
        ],
        margin_mm,
    );
    (front, back)
}

/// Splits a laser sheet into its front and its mirrored back: the pocket marks, and the valley
/// folds with `valleys` (see [`valleys_to_back`] for the order of work).
pub fn split_back(d: &Drawing, number: usize, margin_mm: f64, valleys: bool) -> (Drawing, Drawing) {
    let marks = registration_marks(d.width_mm, d.height_mm, margin_mm);
    let mirror = |p: DVec2| DVec2::new(d.width_mm - p.x, p.y);
    let mut front = d.clone();
    front.paths.retain(|p| !on_back(p.op, valleys));
    front.texts.retain(|t| !on_back(t.op, valleys));
    for &m in &marks {
        front
            .paths
            .push(circle(Operation::Annotation, m, REGISTRATION_RING_MM));
        let r = 0.5 * REGISTRATION_RING_MM + 1.0;
        for (a, b) in [
            (DVec2::new(-r, 0.0), DVec2::new(r, 0.0)),
            (DVec2::new(0.0, -r), DVec2::new(0.0, r)),
        ] {
            front.paths.push(PathItem::sheet(
                Operation::Annotation,
                vec![m + a, m + b],
                false,
                false,
                LineStyle::Solid,
            ));
        }
    }
    let back_name = format!("sheet-{number:02}-back.svg");
    let mut front_steps = vec![format!(
        "STEP 2 of 2, FRONT of sheet {number}: run {back_name} first, then turn the sheet over \
         left to right."
    )];
    if !marks.is_empty() {
        front_steps.push(
            "Check with the pointer that the 3 holes sit in the 3 rings, then etch, score and \
             cut (outer cuts last)."
                .into(),
        );
    } else {
        front_steps.push(
            "Put it against the same corner, then etch, score and cut (outer cuts last).".into(),
        );
    }
    place_steps(&mut front, &front_steps, margin_mm);
    let mut back = d.clone();
    back.title = format!("{} (back of sheet {number})", d.title);
    let has_valleys = valleys && d.paths.iter().any(|p| p.op == Operation::FoldValley);
    let has_pockets = has_marks(d);
    (back.paths, back.texts) = mirrored_back(d, valleys);
    for &m in &marks {
        back.paths
            .push(circle(Operation::InnerCut, mirror(m), REGISTRATION_HOLE_MM));
    }
    let front_name = format!("sheet-{number:02}.svg");
    let back_steps = vec![
        format!(
            "STEP 1 of 2, BACK of sheet {number}: run this file FIRST on the uncut sheet, its corner at the origin."
        ),
        {
            let what = match (has_valleys, has_pockets) {
                (true, true) => {
                    "scores the valley folds and etches the magnet pocket marks (inside of the                      tiles)"
                }
                (false, true) => "etches the magnet pocket marks (inside of the tiles)",
                _ => "scores the valley folds",
            };
            if marks.is_empty() {
                format!("It {what}, from the back.")
            } else {
                format!("It cuts 3 registration holes in the margin and {what}.")
            }
        },
        format!(
            "Then turn the sheet over left to right (top stays top), same corner, and run {front_name}."
        ),
    ];
    place_steps(&mut back, &back_steps, margin_mm);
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
        "pocket_marks": r.pocket_marks,
        "pocket_holes": r.pocket_holes,
        "backs": files.backs.len(),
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
        let (front, back) = valleys_to_back(&d, 1, 10.0);
        assert!(front.paths.iter().all(|p| p.op != Operation::FoldValley));
        let cuts = |d: &Drawing, op| d.paths.iter().filter(|p| p.op == op).count();
        assert_eq!(cuts(&front, Operation::OuterCut), 1);
        assert_eq!(cuts(&back, Operation::FoldValley), 1);
        assert_eq!(back.paths[0].points[0].x, 90.0);
        assert_eq!(back.paths[0].points[1].x, 88.0);
        // Three holes on the back land on the three rings of the front after the turn.
        let centre =
            |p: &PathItem| p.points.iter().copied().sum::<glam::DVec2>() / p.points.len() as f64;
        let holes: Vec<_> = back
            .paths
            .iter()
            .filter(|p| p.op == Operation::InnerCut)
            .map(centre)
            .collect();
        let rings: Vec<_> = front
            .paths
            .iter()
            .filter(|p| p.op == Operation::Annotation && p.closed)
            .map(centre)
            .collect();
        assert_eq!((holes.len(), rings.len()), (3, 3));
        for (h, r) in holes.iter().zip(&rings) {
            assert!((100.0 - h.x - r.x).abs() < 1e-9 && (h.y - r.y).abs() < 1e-9);
        }
        // The order: back first, then turn, then the front (outer cuts last).
        let text = |d: &Drawing| {
            d.texts
                .iter()
                .map(|t| t.text.clone())
                .collect::<Vec<_>>()
                .join(" ")
        };
        assert!(text(&back).contains("STEP 1 of 2") && text(&back).contains("FIRST"));
        assert!(text(&front).contains("STEP 2 of 2") && text(&front).contains("first"));
    }

    #[test]
    fn hex_colours() {
        assert_eq!(hex_rgb("#ff8000"), [255, 128, 0]);
        assert_eq!(hex_rgb("nonsense"), [0, 0, 0]);
    }
}
