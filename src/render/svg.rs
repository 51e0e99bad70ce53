//! A [`Canvas`] as SVG (the `svg` crate's element tree; path data written here with
//! [`DECIMALS`] fixed decimals, never "-0"). One user unit is one millimetre: the root has
//! `width`/`height` in mm and a `viewBox` in mm. Deterministic for the same canvas.

use super::canvas::{Anchor, Canvas, Item, Pen, Shape, Text};
use super::paint::hex;
use glam::DVec2;
use std::fmt::Write as _;
use svg::Document;
use svg::node::element::{Path, Rectangle, Title};

/// Decimals of every coordinate (mm: 1 um, far below any printer's dot).
pub const DECIMALS: usize = 3;

/// A number with [`DECIMALS`] decimals, never "-0.000".
pub fn num(x: f64) -> String {
    let s = format!("{x:.DECIMALS$}");
    if s.starts_with('-') && s[1..].bytes().all(|c| c == b'0' || c == b'.') {
        s[1..].to_string()
    } else {
        s
    }
}

fn data(s: &Shape) -> String {
    let mut d = String::new();
    for sub in &s.subpaths {
        for (i, p) in sub.iter().enumerate() {
            let _ = write!(
                d,
                "{}{} {}",
                if i == 0 { "M" } else { "L" },
                num(p.x),
                num(p.y)
            );
        }
        if s.closed && !sub.is_empty() {
            d.push('Z');
        }
    }
    d
}

fn pen_attrs(mut e: Path, pen: Option<&Pen>) -> Path {
    match pen {
        None => e.set("stroke", "none"),
        Some(p) => {
            e = e
                .set("stroke", hex(p.colour))
                .set("stroke-width", num(p.width_mm))
                .set("stroke-linejoin", "round")
                .set("stroke-linecap", "round");
            let pattern = p.pattern_mm();
            if !pattern.is_empty() {
                let text: Vec<String> = pattern.iter().map(|&v| num(v)).collect();
                e = e
                    .set("stroke-dasharray", text.join(" "))
                    .set("stroke-linecap", "butt");
            }
            e
        }
    }
}

fn text_node(t: &Text) -> svg::node::element::Text {
    let anchor = match t.anchor {
        Anchor::Start => "start",
        Anchor::Middle => "middle",
        Anchor::End => "end",
    };
    let mut e = svg::node::element::Text::new(t.text.clone())
        .set("x", num(t.pos.x))
        .set("y", num(t.pos.y))
        .set("font-size", num(t.size_mm))
        .set("text-anchor", anchor)
        .set("fill", hex(t.colour));
    if t.bold {
        e = e.set("font-weight", "bold");
    }
    e
}

/// The SVG text of a canvas (white background, items in order).
pub fn canvas_svg(c: &Canvas) -> String {
    let (w, h) = (num(c.width_mm), num(c.height_mm));
    let mut doc = Document::new()
        .set("width", format!("{w}mm"))
        .set("height", format!("{h}mm"))
        .set("viewBox", format!("0 0 {w} {h}"))
        .set("font-family", "Helvetica, Arial, sans-serif")
        .add(Title::new(c.title.clone()))
        .add(
            Rectangle::new()
                .set("x", 0)
                .set("y", 0)
                .set("width", w.clone())
                .set("height", h.clone())
                .set("fill", "#ffffff"),
        );
    for item in &c.items {
        match item {
            Item::Shape(s) => {
                if s.subpaths.iter().all(|p| p.len() < 2) {
                    continue;
                }
                let mut e = Path::new().set("d", data(s)).set(
                    "fill",
                    s.fill.map(hex).unwrap_or_else(|| "none".to_string()),
                );
                e = pen_attrs(e, s.pen.as_ref());
                doc = doc.add(e);
            }
            Item::Text(t) => doc = doc.add(text_node(t)),
        }
    }
    let mut out = doc.to_string();
    out.push('\n');
    out
}

/// Bounds of a polyline (None when empty).
pub fn bounds(points: &[DVec2]) -> Option<(DVec2, DVec2)> {
    let first = *points.first()?;
    Some(
        points
            .iter()
            .fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p))),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::canvas::Pen;

    #[test]
    fn numbers_and_documents_are_fixed() {
        assert_eq!(num(-0.0001), "0.000");
        assert_eq!(num(1.23456), "1.235");
        let mut c = Canvas::new(20.0, 10.0, "t <&>");
        c.rect(
            [1.0, 1.0, 5.0, 5.0],
            Some([1.0, 0.0, 0.0]),
            Some(Pen::solid([0.0; 3], 0.2)),
        );
        c.text(DVec2::new(2.0, 8.0), 3.0, Anchor::Start, "A & B");
        let s = canvas_svg(&c);
        assert!(s.contains("width=\"20.000mm\""), "{s}");
        assert!(
            s.contains("M1.000 1.000L6.000 1.000L6.000 6.000L1.000 6.000Z"),
            "{s}"
        );
        assert!(s.contains("A &amp; B"), "{s}");
        assert_eq!(s, canvas_svg(&c));
        usvg::Tree::from_str(&s, &usvg::Options::default()).expect("valid SVG");
    }
}
