//! Drawing one placed part: outline, holes and slits, fold dashes (laser) or styled fold lines
//! (print), tab fills (print), edge-match numbers and the part label.

use super::piece::PieceGeom;
use super::{
    CAP_HEIGHT_EM, ComposeInput, LABEL_GAP_EM, MIN_LABEL_MM, PRINT_DASH_MM, PRINT_GAP_MM,
    PlacedLabel, TEXT_ADVANCE_EM, dash_intervals,
};
use crate::net::FoldKind;
use crate::sheets::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use crate::sheets::nest::Placed;
use crate::unfold::geom2::centroid;
use glam::DVec2;

/// An edge label standing on `a -> b` at `m` (net coordinates, face on the left), upright on
/// the sheet.
fn edge_label(pl: &Placed, l: &PlacedLabel, part: &str) -> TextItem {
    let (a, b, m, size) = (l.label.a, l.label.b, l.at, l.size_mm);
    let (sa, sb) = (pl.to_sheet(a), pl.to_sheet(b));
    let n_net = (b - a).perp().normalize_or_zero();
    let inward = (pl.to_sheet(m + n_net) - pl.to_sheet(m)).normalize_or_zero();
    let d = sb - sa;
    let mut deg = d.y.atan2(d.x).to_degrees();
    // Upright: the baseline runs left to right (within a quarter turn either way); turned
    // text has its glyph tops towards the edge, so its baseline sits a cap height deeper.
    let flipped = !(deg > -90.0 && deg <= 90.0);
    if flipped {
        deg = if deg > 0.0 { deg - 180.0 } else { deg + 180.0 };
    }
    let depth = if flipped {
        LABEL_GAP_EM + CAP_HEIGHT_EM
    } else {
        LABEL_GAP_EM
    };
    TextItem {
        op: Operation::Etch,
        pos: pl.to_sheet(m) + inward * depth * size,
        size_mm: size,
        rotate_deg: deg,
        anchor: Anchor::Middle,
        text: l.label.text.clone(),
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
        let op = match kind {
            FoldKind::Mountain => Operation::FoldMountain,
            FoldKind::Valley => Operation::FoldValley,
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
        let dashes = dash_intervals(len, m.dash_mm, m.gap_mm, m.bridge_mm, f.web);
        if dashes.is_empty() {
            undashed += 1;
        }
        let u = (sb - sa) / len;
        for (s, e) in dashes {
            d.paths
                .push(line(op, sa + u * s, sa + u * e, LineStyle::Solid, id));
        }
    }
    let o = &input.options;
    for l in &g.labels {
        d.texts.push(edge_label(pl, l, id));
    }
    if !g.big_face.is_empty() {
        let pts: Vec<DVec2> = g.big_face.iter().map(|&p| pl.to_sheet(p)).collect();
        let lo = pts
            .iter()
            .fold(DVec2::splat(f64::INFINITY), |a, p| a.min(*p));
        let hi = pts
            .iter()
            .fold(DVec2::splat(f64::NEG_INFINITY), |a, p| a.max(*p));
        let fit = 0.6 * (hi.x - lo.x) / (label.chars().count() as f64 * TEXT_ADVANCE_EM);
        let size = fit
            .min(0.3 * (hi.y - lo.y))
            .clamp(MIN_LABEL_MM, o.part_label_mm);
        let c = pl.to_sheet(centroid(&g.big_face));
        d.texts.push(TextItem {
            op: Operation::Etch,
            pos: c + DVec2::new(0.0, 0.5 * CAP_HEIGHT_EM * size),
            size_mm: size,
            rotate_deg: 0.0,
            anchor: Anchor::Middle,
            text: label.to_string(),
            part: Some(id.to_string()),
        });
    }
    undashed
}
