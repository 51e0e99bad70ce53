//! The SVG writer: one [`Drawing`] -> one SVG document a laser operator can trust.
//!
//! - `width`/`height` in mm and a `viewBox` in mm: one user unit is one millimetre, so font
//!   sizes and stroke widths are written in user units (= mm).
//! - One `<g id="OPERATION">` per layer (also an Inkscape layer), in cut order: etch, mountain
//!   folds, valley folds, inner cuts, outer cuts last; then the never-cut annotation layer. A
//!   printed sheet puts the tab fill first so the lines stay on top. Inside each layer one
//!   `<g id="part-PART-OPERATION">` per part, and `<g id="sheet-OPERATION">` for items that
//!   belong to no part.
//! - Stroke colours from the colour profile, stroke width = the profile's stroke (a hairline
//!   by default, independent of the kerf), `fill="none"` on every laser path; texts are filled
//!   in their layer's colour. A `<desc>` and a comment name the profile and its mapping.
//! - Laser profiles never use `stroke-dasharray` (cutters ignore it): folds arrive here as
//!   real dash geometry. Print profiles draw [`LineStyle::Dashed`] and [`LineStyle::DashDot`]
//!   with it.
//! - Path data is written by hand with [`DECIMALS`] fixed decimals (the svg crate's `Data`
//!   stores f32, 12 um off at 1 m). Output is byte-identical for the same input: the svg crate
//!   sorts attributes, and items keep the drawing's order.

use super::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use super::material::ColourProfile;
use std::fmt::Write as _;
use svg::Document;
use svg::node::element::{Group, Path};
use svg::node::{Blob, Comment};

/// Decimals of every coordinate written (1 um).
pub const DECIMALS: usize = 3;
/// Length of the dot of a printed dash-dot line (mm).
pub const PRINT_DOT_MM: f64 = 0.6;
/// Font family of texts (laser software substitutes its own).
pub const FONT_FAMILY: &str = "sans-serif";
/// Inkscape's namespace, for layer attributes.
const INKSCAPE_NS: &str = "http://www.inkscape.org/namespaces/inkscape";

/// A number with [`DECIMALS`] decimals, never "-0.000".
pub fn num(v: f64) -> String {
    let s = format!("{v:.DECIMALS$}");
    if s.trim_start_matches('-')
        .bytes()
        .all(|b| b == b'0' || b == b'.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// A size in mm as short as it can be written (at most [`DECIMALS`] decimals).
fn short(v: f64) -> String {
    let s = num(v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// The `d` attribute of a path: `M x y L x y ... [Z]`.
pub fn path_data(points: &[glam::DVec2], closed: bool) -> String {
    let mut d = String::new();
    for (i, p) in points.iter().enumerate() {
        let cmd = if i == 0 { 'M' } else { 'L' };
        let _ = write!(
            d,
            "{}{cmd}{} {}",
            if i == 0 { "" } else { " " },
            num(p.x),
            num(p.y)
        );
    }
    if closed && !points.is_empty() {
        d.push_str(" Z");
    }
    d
}

/// Text safe inside an XML comment (no "--").
fn comment_safe(text: &str) -> String {
    let mut s = text.to_string();
    while s.contains("--") {
        s = s.replace("--", "- -");
    }
    s
}

/// The layers in the order they are written.
pub fn layer_order(print: bool) -> Vec<Operation> {
    let mut v: Vec<Operation> = Vec::with_capacity(Operation::ORDER.len());
    if print {
        v.push(Operation::TabFill);
    }
    for op in Operation::ORDER {
        if op != Operation::TabFill && op != Operation::Annotation {
            v.push(op);
        }
    }
    v.push(Operation::Annotation);
    v
}

/// What each layer is for, for the description.
fn purpose(op: Operation, print: bool) -> &'static str {
    match (op, print) {
        (Operation::Etch, false) => "engrave labels and edge-match numbers",
        (Operation::PocketMark, false) => "etch magnet pocket marks (inside face: back sheet)",
        (Operation::PocketMark, true) => "magnet pocket marks (inside face: back page)",
        (Operation::FoldMountain, false) => "mountain folds (perforate / score)",
        (Operation::FoldValley, false) => "valley folds (perforate / score, long-short dashes)",
        (Operation::TabHinge, false) => "glue-tab hinges (perforate / score)",
        (Operation::TabHinge, true) => "glue-tab hinges (dash-dot)",
        (Operation::InnerCut, false) => "inner cuts",
        (Operation::OuterCut, false) => "outer cuts (last)",
        (Operation::Annotation, false) => "annotation, never cut",
        (Operation::TabFill, false) => "unused",
        (Operation::Etch, true) => "labels and edge-match numbers",
        (Operation::FoldMountain, true) => "mountain folds (dash-dot)",
        (Operation::FoldValley, true) => "valley folds (dashed)",
        (Operation::InnerCut, true) => "inner cut lines",
        (Operation::OuterCut, true) => "cut lines",
        (Operation::Annotation, true) => "notes, reference bar, legend",
        (Operation::TabFill, true) => "glue tabs",
    }
}

/// The profile and its mapping, one line.
pub fn mapping_text(profile: &ColourProfile) -> String {
    let layers: Vec<String> = layer_order(profile.print)
        .into_iter()
        .map(|op| {
            format!(
                "{} {} ({})",
                op.id(),
                profile.colour(op),
                purpose(op, profile.print)
            )
        })
        .collect();
    format!(
        "wovenfold {} sheet, colour profile {:?}: {}. Layers in cut order: {}. Units mm \
         (1 user unit = 1 mm); stroke width {} mm is not the kerf.",
        if profile.print { "print" } else { "laser" },
        profile.name,
        profile.description,
        layers.join(", "),
        short(profile.stroke_mm)
    )
}

fn path_element(p: &PathItem, profile: &ColourProfile) -> Path {
    let colour = profile.colour(p.op);
    let mut e = Path::new().set("d", path_data(&p.points, p.closed));
    if p.filled && profile.print {
        e = e.set("fill", colour).set("stroke", "none");
    }
    if profile.print {
        let dot = PRINT_DOT_MM;
        match p.style {
            LineStyle::Solid => {}
            LineStyle::Dashed { dash_mm, gap_mm } => {
                e = e.set(
                    "stroke-dasharray",
                    format!("{} {}", short(dash_mm), short(gap_mm)),
                );
            }
            LineStyle::DashDot { dash_mm, gap_mm } => {
                let (d, g, o) = (short(dash_mm), short(gap_mm), short(dot));
                e = e.set("stroke-dasharray", format!("{d} {g} {o} {g}"));
            }
        }
    }
    e
}

/// XML text escaping (also quotes, for attributes).
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A `<text>` element written by hand: the svg crate puts its content on a line of its own,
/// and laser software should not have to trim whitespace.
fn text_element(t: &TextItem, profile: &ColourProfile) -> Blob {
    let (x, y) = (num(t.pos.x), num(t.pos.y));
    let mut attrs = format!(
        r#"fill="{}" font-size="{}" stroke="none""#,
        escape(profile.colour(t.op)),
        short(t.size_mm)
    );
    if t.anchor == Anchor::Middle {
        attrs.push_str(r#" text-anchor="middle""#);
    }
    if num(t.rotate_deg) != "0.000" {
        let _ = write!(
            attrs,
            r#" transform="rotate({} {x} {y})""#,
            num(t.rotate_deg)
        );
    }
    Blob::new(format!(
        r#"<text {attrs} x="{x}" y="{y}">{}</text>"#,
        escape(&t.text)
    ))
}

/// Writes one sheet as an SVG document (UTF-8 text, deterministic).
pub fn write_svg(d: &Drawing, profile: &ColourProfile) -> String {
    let mapping = mapping_text(profile);
    let mut doc = Document::new()
        .set("xmlns:inkscape", INKSCAPE_NS)
        .set("version", "1.1")
        .set("width", format!("{}mm", short(d.width_mm)))
        .set("height", format!("{}mm", short(d.height_mm)))
        .set(
            "viewBox",
            format!("0 0 {} {}", short(d.width_mm), short(d.height_mm)),
        )
        .add(Comment::new(comment_safe(&mapping)))
        .add(Blob::new(format!("<title>{}</title>", escape(&d.title))))
        .add(Blob::new(format!("<desc>{}</desc>", escape(&mapping))));
    for op in layer_order(profile.print) {
        let colour = profile.colour(op);
        let paths: Vec<&PathItem> = d.paths.iter().filter(|p| p.op == op).collect();
        let texts: Vec<&TextItem> = d.texts.iter().filter(|t| t.op == op).collect();
        if paths.is_empty() && texts.is_empty() {
            continue;
        }
        let mut layer = Group::new()
            .set("id", op.id())
            .set("inkscape:groupmode", "layer")
            .set("inkscape:label", format!("{} {colour}", op.id()))
            .set("stroke", colour)
            .set("stroke-width", short(profile.stroke_mm))
            .set("fill", "none")
            .set("font-family", FONT_FAMILY);
        // Parts in order of first appearance, then the sheet's own items.
        let mut owners: Vec<Option<&str>> = Vec::new();
        for o in paths
            .iter()
            .map(|p| p.part.as_deref())
            .chain(texts.iter().map(|t| t.part.as_deref()))
        {
            if !owners.contains(&o) {
                owners.push(o);
            }
        }
        owners.sort_by_key(|o| o.is_none());
        for owner in owners {
            let id = match owner {
                Some(part) => format!("part-{part}-{}", op.id()),
                None => format!("sheet-{}", op.id()),
            };
            let mut g = Group::new().set("id", id);
            for p in paths.iter().filter(|p| p.part.as_deref() == owner) {
                g = g.add(path_element(p, profile));
            }
            for t in texts.iter().filter(|t| t.part.as_deref() == owner) {
                g = g.add(text_element(t, profile));
            }
            layer = layer.add(g);
        }
        doc = doc.add(layer);
    }
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n{doc}\n")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sheets::material::Catalogue;
    use glam::DVec2;

    fn drawing() -> Drawing {
        let item = |op, points: Vec<DVec2>, closed, style| PathItem {
            op,
            points,
            closed,
            filled: false,
            style,
            part: Some("a-1".into()),
        };
        let sq = vec![
            DVec2::new(10.0, 10.0),
            DVec2::new(20.0, 10.0),
            DVec2::new(20.0, 20.0),
            DVec2::new(10.0, 20.0),
        ];
        let dashed = LineStyle::Dashed {
            dash_mm: 3.0,
            gap_mm: 1.5,
        };
        Drawing {
            width_mm: 210.0,
            height_mm: 297.0,
            title: "t <&>".into(),
            profile: "boxes".into(),
            paths: vec![
                item(Operation::OuterCut, sq, true, LineStyle::Solid),
                item(
                    Operation::FoldValley,
                    vec![DVec2::new(10.0, 15.0), DVec2::new(20.0, 15.0)],
                    false,
                    dashed,
                ),
            ],
            texts: vec![TextItem {
                op: Operation::Etch,
                pos: DVec2::new(15.0, 12.0),
                size_mm: 3.0,
                rotate_deg: -0.0000001,
                anchor: Anchor::Middle,
                text: "6.".into(),
                part: Some("a-1".into()),
            }],
        }
    }

    #[test]
    fn numbers_are_fixed_and_never_negative_zero() {
        assert_eq!(num(-0.0000001), "0.000");
        assert_eq!(num(1.23456), "1.235");
        assert_eq!(num(-2.5), "-2.500");
        assert_eq!(short(215.9), "215.9");
        assert_eq!(short(0.025), "0.025");
        assert_eq!(comment_safe("a---b--"), "a- - -b- -");
        assert_eq!(
            path_data(&[DVec2::ZERO, DVec2::X], true),
            "M0.000 0.000 L1.000 0.000 Z"
        );
    }

    #[test]
    fn laser_and_print_documents() {
        let c = Catalogue::builtin();
        let boxes = c.profile("boxes").unwrap();
        let s = write_svg(&drawing(), boxes);
        assert!(s.contains(r#"width="210mm""#) && s.contains(r#"viewBox="0 0 210 297""#));
        assert!(
            !s.contains("stroke-dasharray"),
            "laser output has no dasharray"
        );
        assert!(s.contains(r#"id="part-a-1-outer-cut""#) && s.contains("t &lt;&amp;&gt;"));
        let etch = s.find(r#"id="etch""#).unwrap();
        let valley = s.find(r#"id="fold-valley""#).unwrap();
        let outer = s.find(r#"id="outer-cut""#).unwrap();
        assert!(etch < valley && valley < outer, "cut order");
        assert!(s.contains(r##"stroke="#000000""##) && s.contains(r#"stroke-width="0.025""#));
        assert_eq!(s, write_svg(&drawing(), boxes), "deterministic");
        assert!(
            s.contains(r#"x="15.000" y="12.000">6.</text>"#),
            "text inline: {s}"
        );
        let print = c.profile("print").unwrap();
        let p = write_svg(&drawing(), print);
        assert!(p.contains(r#"stroke-dasharray="3 1.5""#));
    }
}
