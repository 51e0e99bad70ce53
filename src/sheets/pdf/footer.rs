//! The page furniture drawn on every PDF page, all inside the [`super::PAGE_MARGIN_MM`] page
//! margins (printers cannot print the outer few millimetres): a footer line in the
//! [`super::FOOTER_MM`] band just above the bottom margin (the "print at 100 %" note, the
//! legend of line styles and "page i / n") and a 10 x 10 mm scale box with its label, put in a
//! free spot of the page (bottom-left first; just above the footer if the page has no free
//! spot). Also the
//! Helvetica advance widths used to centre and right-align texts.
//!
//! Everything is built as drawing items (sheet coordinates, mm, y down) and rendered by the
//! same code as the page content.

use super::spot::free_spot;
use crate::sheets::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use glam::DVec2;

/// Side of the printed scale box (mm).
pub const SCALE_BOX_MM: f64 = 10.0;
/// Distance of the footer's left and right ends from the page edges (mm).
const INSET_MM: f64 = 10.0;
/// Height of the footer's baseline above the page's bottom edge (mm): in the footer band,
/// above the bottom margin (common printers cannot print the outer 3 to 5 mm).
const BASELINE_MM: f64 = super::PAGE_MARGIN_MM + 3.0;
/// Footer font size (mm), about 7 pt.
const FONT_MM: f64 = 2.5;
/// Length of a legend's line sample (mm).
const SAMPLE_MM: f64 = 9.0;
/// Gap between footer entries (mm).
const GAP_MM: f64 = 5.0;
/// Clear space kept around the scale box and its label (mm).
const CLEAR_MM: f64 = 1.5;
/// Distance from the page edges within which the scale box is never put (mm).
const EDGE_MM: f64 = super::PAGE_MARGIN_MM;
/// Legend dash when no page uses the style (mm).
const LEGEND_DASH_MM: f64 = 3.0;
/// Legend gap when no page uses the style (mm).
const LEGEND_GAP_MM: f64 = 1.5;

/// The text printed on every page.
pub const PRINT_NOTE: &str = "Print at 100 % / actual size - do not scale";

/// Helvetica advance widths (1/1000 em) of ASCII 32..=126, from Adobe's AFM file.
const HELVETICA: [u16; 95] = [
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278, // ' '../
    556, 556, 556, 556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556, // 0..?
    1015, 667, 667, 722, 722, 667, 611, 778, 722, 278, 500, 667, 556, 833, 722, 778, // @..O
    667, 778, 722, 667, 611, 722, 667, 944, 667, 667, 611, 278, 278, 278, 469, 556, // P.._
    333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500, 222, 833, 556, 556, // `..o
    556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584, // p..~
];

/// Replaces every character the built-in fonts cannot show (outside printable ASCII) by '?'.
pub fn ascii(text: &str) -> String {
    text.chars()
        .map(|c| if (' '..='~').contains(&c) { c } else { '?' })
        .collect()
}

/// Width (mm) of an ASCII text in Helvetica at `size_mm` (other characters count as '?').
pub fn text_width_mm(text: &str, size_mm: f64) -> f64 {
    let units: u32 = ascii(text)
        .bytes()
        .map(|b| u32::from(HELVETICA[usize::from(b - b' ')]))
        .sum();
    f64::from(units) / 1000.0 * size_mm
}

/// The line style the pages use for `op` (the first path on that layer), or a default.
fn style_for(op: Operation, paths: &[&PathItem]) -> LineStyle {
    paths
        .iter()
        .find(|p| p.op == op && !p.filled)
        .map(|p| p.style)
        .unwrap_or(match op {
            Operation::FoldMountain => LineStyle::DashDot {
                dash_mm: LEGEND_DASH_MM,
                gap_mm: LEGEND_GAP_MM,
            },
            Operation::FoldValley => LineStyle::Dashed {
                dash_mm: LEGEND_DASH_MM,
                gap_mm: LEGEND_GAP_MM,
            },
            _ => LineStyle::Solid,
        })
}

fn label(pos: DVec2, s: &str) -> TextItem {
    TextItem::note(pos, FONT_MM, Anchor::Start, s)
}

/// The furniture of page `page` (1-based) of `pages` for drawing `d`, with the legend when
/// `legend`. `all_paths` are the document's paths (the legend copies their styles). Texts and the scale box are on the
/// annotation layer; the writer prints them black.
pub fn furniture(
    d: &Drawing,
    page: usize,
    pages: usize,
    all_paths: &[&PathItem],
    legend: bool,
) -> (Vec<PathItem>, Vec<TextItem>) {
    let (w, h) = (d.width_mm, d.height_mm);
    let (mut paths, mut texts) = (Vec::new(), Vec::new());
    // Scale box with its label on the right, in a free spot.
    let (top, bottom) = ("scale box", "10 x 10 mm");
    let label_w = text_width_mm(top, FONT_MM).max(text_width_mm(bottom, FONT_MM));
    let b = SCALE_BOX_MM;
    let block = DVec2::new(b + 1.5 + label_w, b) + DVec2::splat(2.0 * CLEAR_MM);
    let area = (
        DVec2::splat(EDGE_MM),
        DVec2::new(w - EDGE_MM, h - super::PAGE_MARGIN_MM - super::FOOTER_MM),
    );
    let corner = free_spot(d, block, area)
        .map(|p| p + DVec2::splat(CLEAR_MM))
        .unwrap_or(DVec2::new(
            INSET_MM,
            h - super::PAGE_MARGIN_MM - super::FOOTER_MM - b - CLEAR_MM,
        ));
    let (x0, y0) = (corner.x, corner.y);
    paths.push(PathItem::sheet(
        Operation::Annotation,
        vec![
            DVec2::new(x0, y0),
            DVec2::new(x0 + b, y0),
            DVec2::new(x0 + b, y0 + b),
            DVec2::new(x0, y0 + b),
        ],
        true,
        false,
        LineStyle::Solid,
    ));
    texts.push(label(DVec2::new(x0 + b + 1.5, y0 + b * 0.4), top));
    texts.push(label(
        DVec2::new(x0 + b + 1.5, y0 + b * 0.4 + FONT_MM * 1.4),
        bottom,
    ));
    // Footer line: note, legend, page number.
    let yb = h - BASELINE_MM;
    texts.push(label(DVec2::new(INSET_MM, yb), PRINT_NOTE));
    let mut x = INSET_MM + text_width_mm(PRINT_NOTE, FONT_MM) + GAP_MM;
    let y = yb - FONT_MM * 0.35;
    let entries = [
        (Operation::OuterCut, "cut"),
        (Operation::FoldMountain, "mountain"),
        (Operation::FoldValley, "valley"),
        (Operation::TabFill, "tab"),
    ];
    for (op, name) in entries.into_iter().filter(|_| legend) {
        if op == Operation::TabFill {
            let r = [
                DVec2::new(x, y + 1.0),
                DVec2::new(x + SAMPLE_MM, y + 1.0),
                DVec2::new(x + SAMPLE_MM - 1.0, y - 1.0),
                DVec2::new(x + 1.0, y - 1.0),
            ];
            paths.push(PathItem::sheet(
                op,
                r.to_vec(),
                true,
                true,
                LineStyle::Solid,
            ));
            paths.push(PathItem::sheet(
                Operation::OuterCut,
                r.to_vec(),
                true,
                false,
                LineStyle::Solid,
            ));
        } else {
            let pts = vec![DVec2::new(x, y), DVec2::new(x + SAMPLE_MM, y)];
            paths.push(PathItem::sheet(
                op,
                pts,
                false,
                false,
                style_for(op, all_paths),
            ));
        }
        texts.push(label(DVec2::new(x + SAMPLE_MM + 1.5, yb), name));
        x += SAMPLE_MM + 1.5 + text_width_mm(name, FONT_MM) + GAP_MM;
    }
    let number = format!("page {page} / {pages}");
    let nw = text_width_mm(&number, FONT_MM);
    texts.push(label(DVec2::new((w - INSET_MM - nw).max(x), yb), &number));
    (paths, texts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widths_and_ascii() {
        // "Hello" = 722 + 556 + 222 + 222 + 556 = 2278 units.
        assert!((text_width_mm("Hello", 10.0) - 22.78).abs() < 1e-9);
        assert_eq!(ascii("6\u{2013}9 \u{e9}"), "6?9 ?");
        assert_eq!(text_width_mm("\u{e9}", 1.0), text_width_mm("?", 1.0));
    }

    #[test]
    fn furniture_fits_a4_and_avoids_content() {
        let mut d = Drawing {
            width_mm: 210.0,
            height_mm: 297.0,
            title: String::new(),
            profile: String::new(),
            paths: vec![],
            texts: vec![],
        };
        // A part covering the lower left quarter: the box must go elsewhere.
        d.paths.push(PathItem::sheet(
            Operation::OuterCut,
            vec![
                DVec2::new(0.0, 150.0),
                DVec2::new(105.0, 150.0),
                DVec2::new(105.0, 290.0),
                DVec2::new(0.0, 290.0),
            ],
            true,
            false,
            LineStyle::Solid,
        ));
        let (paths, texts) = furniture(&d, 1, 2, &[], true);
        let sbox = &paths[0].points;
        assert!(sbox.iter().all(|q| q.x > 105.0 || q.y < 150.0), "{sbox:?}");
        for q in paths.iter().skip(1).flat_map(|p| p.points.iter()) {
            let band = 297.0 - super::super::PAGE_MARGIN_MM;
            assert!(q.y >= band - super::super::FOOTER_MM && q.y <= band);
        }
        let right = texts
            .iter()
            .map(|t| t.pos.x + text_width_mm(&t.text, t.size_mm))
            .fold(0.0, f64::max);
        assert!(right <= 200.0 + 1e-9, "{right}");
    }
}
