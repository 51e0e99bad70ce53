//! A quick-look SVG of a net (not a cut file): faces outlined, folds dashed (mountain red,
//! valley blue), tabs grey, edge-match numbers. mm units, y flipped so the net reads as in its
//! own y-up coordinates. Deterministic (fixed 3 decimals).

use crate::net::{FoldKind, Net};
use glam::DVec2;
use std::fmt::Write;

/// Margin around the net in the preview (mm).
pub const PREVIEW_MARGIN_MM: f64 = 5.0;

fn pt(p: DVec2, lo: DVec2, h: f64) -> (f64, f64) {
    (
        p.x - lo.x + PREVIEW_MARGIN_MM,
        h - (p.y - lo.y) - PREVIEW_MARGIN_MM,
    )
}

fn path(points: &[DVec2], closed: bool, lo: DVec2, h: f64) -> String {
    let mut d = String::new();
    for (i, p) in points.iter().enumerate() {
        let (x, y) = pt(*p, lo, h);
        let _ = write!(d, "{}{x:.3},{y:.3}", if i == 0 { "M" } else { " L" });
    }
    if closed {
        d.push_str(" Z");
    }
    d
}

/// The preview SVG of a net.
pub fn net_svg(net: &Net, title: &str) -> String {
    let (lo, hi) = net.bounds().unwrap_or((DVec2::ZERO, DVec2::ZERO));
    let w = hi.x - lo.x + 2.0 * PREVIEW_MARGIN_MM;
    let h = hi.y - lo.y + 2.0 * PREVIEW_MARGIN_MM;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.3}mm" height="{h:.3}mm" viewBox="0 0 {w:.3} {h:.3}">"#
    );
    let _ = writeln!(s, "<title>{}</title>", xml_escape(title));
    let _ = writeln!(
        s,
        r##"<g id="tabs" fill="#dddddd" stroke="#000000" stroke-width="0.2">"##
    );
    for p in &net.pieces {
        for t in &p.tabs {
            let _ = writeln!(s, r#"<path d="{}"/>"#, path(&t.polygon, true, lo, h));
        }
    }
    let _ = writeln!(s, "</g>");
    let _ = writeln!(s, r##"<g id="faces" fill="#f4f0e6" stroke="none">"##);
    for p in &net.pieces {
        for f in &p.faces {
            let _ = writeln!(s, r#"<path d="{}"/>"#, path(&f.polygon, true, lo, h));
        }
    }
    let _ = writeln!(s, "</g>");
    let _ = writeln!(
        s,
        r##"<g id="cuts" stroke="#000000" stroke-width="0.25" fill="none">"##
    );
    for c in &net.cuts {
        let _ = writeln!(s, r#"<path d="{}"/>"#, path(&[c.a, c.b], false, lo, h));
    }
    let _ = writeln!(s, "</g>");
    for (kind, colour) in [
        (FoldKind::Mountain, "#d00000"),
        (FoldKind::Valley, "#0040d0"),
    ] {
        let _ = writeln!(
            s,
            r#"<g id="folds-{kind:?}" stroke="{colour}" stroke-width="0.25" stroke-dasharray="2,1" fill="none">"#
        );
        for f in net.folds.iter().filter(|f| f.kind == kind) {
            let _ = writeln!(s, r#"<path d="{}"/>"#, path(&[f.a, f.b], false, lo, h));
        }
        let _ = writeln!(s, "</g>");
    }
    let _ = writeln!(
        s,
        r##"<g id="labels" font-family="Helvetica, Arial, sans-serif" font-size="2.5" fill="#505050" text-anchor="middle">"##
    );
    for c in &net.cuts {
        let d = c.b - c.a;
        let Some(t) = d.try_normalize() else { continue };
        // Inside the face: left of a -> b.
        let m = 0.5 * (c.a + c.b) + 2.2 * t.perp();
        let (x, y) = pt(m, lo, h);
        let ang = -d.y.atan2(d.x).to_degrees();
        let label = match c.label {
            6 | 9 => format!("{}.", c.label),
            n => n.to_string(),
        };
        let _ = writeln!(
            s,
            r#"<text x="{x:.3}" y="{y:.3}" transform="rotate({ang:.2} {x:.3} {y:.3})" dominant-baseline="middle">{label}</text>"#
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
