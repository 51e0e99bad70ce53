//! Fitting nets to the sheet before anything is drawn: a net with a piece that fits the sheet
//! in no rotation is split along folds ([`crate::unfold::split`]) into pieces that do, each
//! new seam cut with a glue tab and numbered like every other seam.
//!
//! Pieces are first fitted to the usable area above the footer band (so that the reference
//! bar, legend and parameters stay on every sheet); only when some single face cannot fit
//! there either, to the whole usable area. The kerf is always the material's, on print
//! profiles too, so a laser job and its printed PDF split the same way.

use super::ComposeInput;
use crate::net::{Net, Piece, Seam, match_text};
use crate::sheets::kerf::piece_outline;
use crate::sheets::nest::{NestOptions, fits_sheet};
use crate::unfold::split::{SplitReport, SplitSeam, split_to_fit};

/// Slack (mm) taken off the usable size in the fit test, for rounding of the compensation.
const FIT_SLACK_MM: f64 = 0.01;

/// The fit test for the usable area `w` x `h` (mm, inside the margins) with kerf compensation.
fn fits(piece: &Piece, w: f64, h: f64, kerf_mm: f64, free_rotation: bool) -> bool {
    let Ok(outline) = piece_outline(piece) else {
        // Composition reports the broken piece itself.
        return true;
    };
    let grow = kerf_mm.max(0.0) + FIT_SLACK_MM;
    let opts = NestOptions {
        sheet_w_mm: w - grow,
        sheet_h_mm: h - grow,
        margin_mm: 0.0,
        spacing_mm: 0.0,
        free_rotation,
    };
    opts.sheet_w_mm > 0.0 && opts.sheet_h_mm > 0.0 && fits_sheet(&outline.outer, &opts)
}

/// The nets of the job with every piece fitted to the sheet, and notes saying what was split.
/// `band_mm` is the height kept free for the footer block.
pub(super) fn fit_nets(
    input: &ComposeInput,
    band_mm: f64,
) -> (Vec<(String, Net, usize)>, Vec<String>) {
    let s = &input.sheet;
    let kerf = input.material.kerf_mm;
    let free = input.options.free_rotation;
    let (w, h) = (
        s.width_mm - 2.0 * s.margin_mm,
        s.height_mm - 2.0 * s.margin_mm,
    );
    let mut notes = Vec::new();
    let nets = input
        .nets
        .iter()
        .map(|(tile, net, copies)| {
            let fits_in = |hh: f64| move |p: &Piece| fits(p, w, hh, kerf, free);
            if *copies == 0 || net.pieces.iter().all(fits_in(h - band_mm)) {
                return (tile.clone(), net.clone(), *copies);
            }
            let mut split = net.clone();
            let mut r = split_to_fit(&mut split, &fits_in(h - band_mm));
            let mut above = true;
            if !r.unfit.is_empty() && band_mm > 0.0 {
                split = net.clone();
                r = split_to_fit(&mut split, &fits_in(h));
                above = false;
            }
            register_seams(&mut split, &r.seams);
            notes.push(note(
                tile,
                net,
                &r,
                s.name.as_str(),
                w,
                if above { h - band_mm } else { h },
            ));
            (tile.clone(), split, *copies)
        })
        .collect();
    (nets, notes)
}

/// Adds the seams cut by a split to `net.seams`, so that the sheets number both of their sides
/// like every other seam (the labels are drawn from `net.seams`). A new seam is one cut edge:
/// its two sides are the two cuts of that edge carrying its label. A seam already listed (by
/// number) is left as it is; a net with no stored numbering is numbered on reading anyway.
fn register_seams(net: &mut Net, new: &[SplitSeam]) {
    if net.seams.is_empty() {
        return;
    }
    for s in new {
        if net.seams.iter().any(|m| m.number == s.label) {
            continue;
        }
        let sides: Vec<usize> = net
            .cuts
            .iter()
            .enumerate()
            .filter(|(_, c)| c.edge == s.edge && c.label == s.label)
            .map(|(i, _)| i)
            .collect();
        if let [a, b] = sides[..] {
            net.seams.push(Seam {
                number: s.label,
                text: match_text(s.label),
                edges: vec![s.edge],
                sides: [vec![a], vec![b]],
            });
        }
    }
    net.seams.sort_by_key(|m| m.number);
}

fn note(tile: &str, net: &Net, r: &SplitReport, sheet: &str, w: f64, h: f64) -> String {
    let size = net
        .bounds()
        .map(|(lo, hi)| format!("{:.0} x {:.0} mm", hi.x - lo.x, hi.y - lo.y))
        .unwrap_or_default();
    let seams: Vec<String> = r
        .seams
        .iter()
        .map(|s| match s.tab_mm {
            Some(t) => format!("{} ({:.1} mm, tab {:.1} mm)", s.label, s.length_mm, t),
            None => format!(
                "{} ({:.1} mm, no tab fitted: glue a strip)",
                s.label, s.length_mm
            ),
        })
        .collect();
    let mut n = format!(
        "tile {tile:?}: the net ({size}, {} piece(s)) does not fit sheet {sheet} ({w:.0} x {h:.0} \
         mm usable): split along {} fold(s) into {} pieces; new seams {}",
        r.pieces_before,
        r.seams.len(),
        r.pieces_before + r.seams.len(),
        seams.join(", ")
    );
    if !r.unfit.is_empty() {
        n.push_str(&format!("; piece(s) {:?} still do not fit", r.unfit));
    }
    n
}
