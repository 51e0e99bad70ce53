//! A quick-look SVG of a net (not a cut file): faces outlined, folds dashed (mountain red,
//! valley blue), tabs grey, the edge-match numbers of the net's own seam numbering
//! (`net.seams`, the same as on the sheets), placed by the sheets' label placement.
//!
//! The pieces are packed into a near-square layout by the sheets' nester
//! ([`crate::sheets::nest::nest`], quarter turns, on a square "sheet" grown until everything
//! fits on one), not in one row; a net the nester cannot take (a degenerate piece) keeps its
//! own arrangement. mm units, y down. Deterministic (fixed 3 decimals).

use crate::net::{FoldKind, Net};
use crate::sheets::compose::{
    DEFAULT_LABEL_MM, LabelMode, oriented_text, place_labels, seam_labels,
};
use crate::sheets::nest::{self, NestOptions, Part, Placed};
use crate::unfold::geom2::convex_hull;
use glam::DVec2;
use std::fmt::Write;

/// Margin around the net in the preview (mm).
pub const PREVIEW_MARGIN_MM: f64 = 5.0;
/// Gap between pieces in the preview (mm).
pub const PREVIEW_GAP_MM: f64 = 5.0;
/// Growth of the square layout's side between attempts.
pub const PREVIEW_GROW: f64 = 1.15;
/// Attempts at a square layout before keeping the net's own arrangement.
pub const PREVIEW_TRIES: usize = 8;

fn path(points: &[DVec2], closed: bool, to: &dyn Fn(DVec2) -> DVec2) -> String {
    let mut d = String::new();
    for (i, p) in points.iter().enumerate() {
        let q = to(*p);
        let _ = write!(
            d,
            "{}{:.3},{:.3}",
            if i == 0 { "M" } else { " L" },
            q.x,
            q.y
        );
    }
    if closed {
        d.push_str(" Z");
    }
    d
}

/// One placement per piece: the nester's near-square layout, or the net's own arrangement
/// (y flipped) when the nester cannot take the pieces.
pub fn preview_layout(net: &Net) -> Vec<Placed> {
    let own = || -> Vec<Placed> {
        (0..net.pieces.len())
            .map(|k| Placed {
                part: k,
                sheet: 0,
                rotation_rad: 0.0,
                offset: DVec2::ZERO,
            })
            .collect()
    };
    let parts: Vec<Part> = (0..net.pieces.len())
        .map(|k| Part {
            id: format!("piece-{k}"),
            outline: convex_hull(&net.piece_points(k)),
        })
        .collect();
    if parts.iter().any(|p| p.outline.len() < 3) {
        return own();
    }
    let (mut area, mut longest) = (0.0, 0.0f64);
    for p in &parts {
        let (lo, hi) = crate::unfold::geom2::bbox(p.outline.iter().copied());
        let d = hi - lo;
        area += (d.x + PREVIEW_GAP_MM) * (d.y + PREVIEW_GAP_MM);
        longest = longest.max(d.x.max(d.y));
    }
    let mut side = (1.1 * area.sqrt()).max(longest + PREVIEW_GAP_MM);
    for _ in 0..PREVIEW_TRIES {
        let s = side + 2.0 * PREVIEW_MARGIN_MM;
        if s > nest::MAX_SHEET_MM {
            break;
        }
        let opts = NestOptions {
            sheet_w_mm: s,
            sheet_h_mm: s,
            margin_mm: PREVIEW_MARGIN_MM,
            spacing_mm: PREVIEW_GAP_MM,
            free_rotation: false,
        };
        match nest::nest(&parts, &opts) {
            Ok(n) if n.sheets == 1 => return n.placed,
            Ok(_) | Err(nest::NestError::PartTooLarge { .. }) => side *= PREVIEW_GROW,
            Err(_) => break,
        }
    }
    own()
}

/// The preview SVG of a net.
pub fn net_svg(net: &Net, title: &str) -> String {
    let placed = preview_layout(net);
    let map = |k: usize, p: DVec2| placed[k].to_sheet(p);
    // Bounds of everything placed, so the picture starts at the margin.
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    for k in 0..net.pieces.len() {
        for p in net.piece_points(k) {
            let q = map(k, p);
            lo = lo.min(q);
            hi = hi.max(q);
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (DVec2::ZERO, DVec2::ZERO);
    }
    let shift = DVec2::splat(PREVIEW_MARGIN_MM) - lo;
    let w = hi.x - lo.x + 2.0 * PREVIEW_MARGIN_MM;
    let h = hi.y - lo.y + 2.0 * PREVIEW_MARGIN_MM;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.3}mm" height="{h:.3}mm" viewBox="0 0 {w:.3} {h:.3}">"#
    );
    let _ = writeln!(s, "<title>{}</title>", xml_escape(title));
    let group = |s: &mut String, head: &str, items: &mut dyn Iterator<Item = String>| {
        let _ = writeln!(s, "{head}");
        for d in items {
            let _ = writeln!(s, r#"<path d="{d}"/>"#);
        }
        let _ = writeln!(s, "</g>");
    };
    let to = |k: usize| move |p: DVec2| map(k, p) + shift;
    group(
        &mut s,
        r##"<g id="tabs" fill="#dddddd" stroke="#000000" stroke-width="0.2">"##,
        &mut net
            .pieces
            .iter()
            .enumerate()
            .flat_map(|(k, p)| p.tabs.iter().map(move |t| path(&t.polygon, true, &to(k)))),
    );
    group(
        &mut s,
        r##"<g id="faces" fill="#f4f0e6" stroke="none">"##,
        &mut net
            .pieces
            .iter()
            .enumerate()
            .flat_map(|(k, p)| p.faces.iter().map(move |f| path(&f.polygon, true, &to(k)))),
    );
    group(
        &mut s,
        r##"<g id="cuts" stroke="#000000" stroke-width="0.25" fill="none">"##,
        &mut net
            .cuts
            .iter()
            .map(|c| path(&[c.a, c.b], false, &to(c.piece))),
    );
    for (kind, colour) in [
        (FoldKind::Mountain, "#d00000"),
        (FoldKind::Valley, "#0040d0"),
    ] {
        let dash = if kind == FoldKind::Valley {
            "2,1"
        } else {
            "3,1,0.5,1"
        };
        group(
            &mut s,
            &format!(
                r#"<g id="folds-{kind:?}" stroke="{colour}" stroke-width="0.25" stroke-dasharray="{dash}" fill="none">"#
            ),
            &mut net
                .folds
                .iter()
                .filter(|f| f.kind == kind)
                .map(|f| path(&[f.a, f.b], false, &to(f.piece))),
        );
    }
    let placement = place_labels(
        net,
        seam_labels(net),
        DEFAULT_LABEL_MM,
        LabelMode::Faces,
        &[],
    );
    group(
        &mut s,
        r##"<g id="leaders" stroke="#505050" stroke-width="0.15" fill="none">"##,
        &mut placement
            .labels
            .iter()
            .filter_map(|l| l.leader.map(|[p, q]| path(&[p, q], false, &to(l.piece)))),
    );
    let _ = writeln!(
        s,
        r##"<g id="labels" font-family="Helvetica, Arial, sans-serif" fill="#505050" text-anchor="middle" stroke="none">"##
    );
    for l in &placement.labels {
        let mut pl = placed[l.piece];
        pl.offset += shift;
        let t = oriented_text(&pl, l.centre, l.along, l.up, l.size_mm, &l.text, "");
        let (x, y) = (t.pos.x, t.pos.y);
        let _ = writeln!(
            s,
            r#"<text x="{x:.3}" y="{y:.3}" font-size="{:.3}" transform="rotate({:.2} {x:.3} {y:.3})">{}</text>"#,
            t.size_mm,
            t.rotate_deg,
            xml_escape(&t.text)
        );
    }
    let _ = writeln!(s, "</g>\n</svg>");
    s
}

/// Escapes the XML special characters of a text.
pub fn xml_escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
