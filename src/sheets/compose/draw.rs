//! Drawing one placed part: outline, holes and slits, fold dashes (laser) or styled fold lines
//! (print), tab fills (print), edge-match numbers and the part label.

use super::dashes::valley_dash_intervals;
use super::piece::PieceGeom;
use super::{CAP_HEIGHT_EM, ComposeInput, PRINT_DASH_MM, PRINT_GAP_MM, dash_intervals};
use crate::net::FoldKind;
use crate::sheets::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use crate::sheets::nest::Placed;
use glam::DVec2;

/// A text centred at `centre` (net coordinates) with its baseline along `along` and its glyph
/// tops towards `up`, upright on the sheet (a baseline running right to left is turned half
/// round about the centre: the glyph box stays where it is).
pub fn oriented_text(
    pl: &Placed,
    centre: DVec2,
    along: DVec2,
    up: DVec2,
    size: f64,
    text: &str,
    part: &str,
) -> TextItem {
    let c = pl.to_sheet(centre);
    let mut al = (pl.to_sheet(centre + along) - c).normalize_or_zero();
    // The glyph tops of text rotated so that its baseline runs along `al` (y down).
    let tops = |al: DVec2| DVec2::new(al.y, -al.x);
    let up_s = (pl.to_sheet(centre + up) - c).normalize_or_zero();
    if tops(al).dot(up_s) < 0.0 {
        al = -al;
    }
    // Upright: the baseline runs left to right (within a quarter turn either way).
    let deg = al.y.atan2(al.x).to_degrees();
    if !(deg > -90.0 - 1e-9 && deg <= 90.0 + 1e-9) {
        al = -al;
    }
    let deg = al.y.atan2(al.x).to_degrees();
    TextItem {
        op: Operation::Etch,
        pos: c - tops(al) * (0.5 * CAP_HEIGHT_EM * size),
        size_mm: size,
        rotate_deg: deg,
        anchor: Anchor::Middle,
        text: text.to_string(),
        part: Some(part.to_string()),
    }
}

fn line(op: Operation, a: DVec2, b: DVec2, style: LineStyle, part: &str) -> PathItem {
    PathItem {
        op,
        points: vec![a, b],
        closed: false,
        filled: false,
        style,
        part: Some(part.to_string()),
    }
}

fn ring(op: Operation, pl: &Placed, r: &[DVec2], filled: bool, part: &str) -> PathItem {
    PathItem {
        op,
        points: r.iter().map(|&p| pl.to_sheet(p)).collect(),
        closed: true,
        filled,
        style: LineStyle::Solid,
        part: Some(part.to_string()),
    }
}

/// Draws one part onto `d`; returns the number of folds without dashes.
pub(super) fn draw_part(
    d: &mut Drawing,
    g: &PieceGeom,
    pl: &Placed,
    id: &str,
    label: &str,
    input: &ComposeInput,
) -> usize {
    let (m, print) = (&input.material, input.profile.print);
    if print {
        for t in &g.tabs {
            d.paths.push(ring(Operation::TabFill, pl, t, true, id));
        }
    }
    d.paths
        .push(ring(Operation::OuterCut, pl, &g.cut.outer, false, id));
    for h in &g.cut.holes {
        d.paths.push(ring(Operation::InnerCut, pl, h, false, id));
    }
    for &(a, b) in &g.slits {
        let (a, b) = (pl.to_sheet(a), pl.to_sheet(b));
        d.paths
            .push(line(Operation::InnerCut, a, b, LineStyle::Solid, id));
    }
    let mut undashed = 0;
    for f in &g.folds {
        let (a, b, kind) = (f.a, f.b, f.kind);
        let op = match (f.hinge, kind) {
            (true, _) => Operation::TabHinge,
            (false, FoldKind::Mountain) => Operation::FoldMountain,
            (false, FoldKind::Valley) => Operation::FoldValley,
        };
        let (sa, sb) = (pl.to_sheet(a), pl.to_sheet(b));
        if print {
            let (dash_mm, gap_mm) = (PRINT_DASH_MM, PRINT_GAP_MM);
            let style = match kind {
                FoldKind::Mountain => LineStyle::DashDot { dash_mm, gap_mm },
                FoldKind::Valley => LineStyle::Dashed { dash_mm, gap_mm },
            };
            d.paths.push(line(op, sa, sb, style, id));
            continue;
        }
        let len = sa.distance(sb);
        let dashes = if op == Operation::FoldValley {
            valley_dash_intervals(len, m.dash_mm, m.gap_mm, m.bridge_mm, f.web)
        } else {
            dash_intervals(len, m.dash_mm, m.gap_mm, m.bridge_mm, f.web)
        };
        if dashes.is_empty() {
            undashed += 1;
        }
        let u = (sb - sa) / len;
        for (s, e) in dashes {
            d.paths
                .push(line(op, sa + u * s, sa + u * e, LineStyle::Solid, id));
        }
    }
    for l in &g.labels {
        d.texts.push(oriented_text(
            pl, l.centre, l.along, l.up, l.size_mm, &l.text, id,
        ));
        if let Some([p, q]) = l.leader {
            let (p, q) = (pl.to_sheet(p), pl.to_sheet(q));
            d.paths
                .push(line(Operation::Etch, p, q, LineStyle::Solid, id));
        }
    }
    if let Some(pl_label) = &g.part_label {
        let p = pl_label;
        d.texts.push(oriented_text(
            pl,
            p.centre,
            p.along,
            p.along.perp(),
            p.size_mm,
            label,
            id,
        ));
    }
    undashed
}
