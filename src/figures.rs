//! Pictures the tool draws of its own geometry, as deterministic SVG text.
//!
//! - [`strip_view_svg`]: the boundary curve in the strip view (the four side squares of the
//!   cube unrolled, tile.md), one row per curve, the warp region below the curve filled.
//! - [`tile_views_svg`]: axonometric line drawings of the warp and the weft tile.
//!
//! Output is plain SVG 1.1 text written here (no SVG library), identical for identical input:
//! every number has a fixed number of decimals ([`DECIMALS`]) and elements come in a fixed
//! order. Sizes are in mm: the root element has `width`/`height` in mm and a `viewBox` in mm,
//! so one user unit is one millimetre. SVG's y axis points down; the drawings flip it so that
//! z (strip view) and the screen's up direction (tile view) point up on the page.

use crate::curve::{BoundaryCurve, CurveError, smoothed_polygon};
use crate::curve::{control_polygon, project};
use crate::mesh::{FaceKind, Mesh, Topology};
use crate::params::TileParams;
use crate::tile::Tile;
use glam::{DVec2, DVec3};
use std::fmt::Write as _;

/// Decimals of every coordinate written (mm; 0.001 mm is far below any printer's dot).
pub const DECIMALS: usize = 3;

/// Strip-view scale: millimetres per unit-cell unit (the strip is 8 x 2 units, 160 x 40 mm).
pub const STRIP_MM_PER_UNIT: f64 = 20.0;

/// Viewing direction of [`tile_views_svg`], towards the viewer: azimuth 35 degrees from +x
/// towards +y, elevation 30 degrees (a trimetric view; a true isometric view from (1, 1, 1)
/// would draw the vertical edges at (1, 1) and (-1, -1) on top of each other).
pub fn view_direction() -> DVec3 {
    let (az, el) = (35f64.to_radians(), 30f64.to_radians());
    DVec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin())
}

/// The fixed axonometric projection of [`tile_views_svg`]: screen (right, up) of a 3D point,
/// in the point's units (an orthographic projection along [`view_direction`], z up).
pub fn axonometric(p: DVec3) -> DVec2 {
    let d = view_direction();
    let right = DVec3::Z.cross(d).normalize();
    let up = d.cross(right);
    DVec2::new(p.dot(right), p.dot(up))
}

/// The usual label of a parameter set: "a=0.8 b=0.5 limit x2", or "a=0.8 b=0.5 unsmoothed".
pub fn strip_label(params: &TileParams) -> String {
    let s = params.smoothing;
    if s.rounds == 0 {
        format!("a={} b={} unsmoothed", params.a, params.b)
    } else {
        format!("a={} b={} {} x{}", params.a, params.b, s.scheme, s.rounds)
    }
}

// ---------------------------------------------------------------------------------------------
// SVG text helpers.

/// A number with [`DECIMALS`] decimals; never "-0.000".
fn num(x: f64) -> String {
    let s = format!("{x:.DECIMALS$}");
    if s.starts_with('-') && s[1..].bytes().all(|c| c == b'0' || c == b'.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// Escapes text for XML content and attribute values.
fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

fn points_attr(pts: &[DVec2]) -> String {
    let mut s = String::new();
    for (i, p) in pts.iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        let _ = write!(s, "{},{}", num(p.x), num(p.y));
    }
    s
}

/// Opens the document: XML declaration, root element in mm, white background.
fn open_svg(out: &mut String, width: f64, height: f64, title: &str) {
    let (w, h) = (num(width), num(height));
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{w}mm\" \
         height=\"{h}mm\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\">"
    );
    let _ = writeln!(out, "<title>{}</title>", esc(title));
    let _ = writeln!(
        out,
        "<rect x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>"
    );
}

fn text(out: &mut String, at: DVec2, size: f64, anchor: &str, extra: &str, body: &str) {
    let _ = writeln!(
        out,
        "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{anchor}\"{extra}>{}</text>",
        num(at.x),
        num(at.y),
        num(size),
        esc(body)
    );
}

fn line(out: &mut String, a: DVec2, b: DVec2, style: &str) {
    let _ = writeln!(
        out,
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {style}/>",
        num(a.x),
        num(a.y),
        num(b.x),
        num(b.y)
    );
}

fn circle(out: &mut String, c: DVec2, r: f64, style: &str) {
    let _ = writeln!(
        out,
        "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {style}/>",
        num(c.x),
        num(c.y),
        num(r)
    );
}

fn square(out: &mut String, c: DVec2, half: f64, style: &str) {
    let _ = writeln!(
        out,
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {style}/>",
        num(c.x - half),
        num(c.y - half),
        num(2.0 * half),
        num(2.0 * half)
    );
}

// ---------------------------------------------------------------------------------------------
// Strip view.

/// One row of a strip view.
#[derive(Debug, Clone)]
pub struct StripRow<'a> {
    /// Label written above the row.
    pub label: String,
    /// The curve drawn as a polyline, the warp region below it filled.
    pub curve: &'a BoundaryCurve,
    /// Control points of the curve (the smoothed polygon, before projection); drawn projected
    /// onto the cube as small filled circles.
    pub control: Vec<DVec3>,
    /// The unsmoothed 8-point control polygon, drawn as hollow circles (empty: not drawn).
    pub polygon: Vec<DVec3>,
}

impl<'a> StripRow<'a> {
    /// A row for a curve alone: its control points are its original (not inserted) points,
    /// which are the projected control points.
    pub fn from_curve(label: impl Into<String>, curve: &'a BoundaryCurve) -> Self {
        Self {
            label: label.into(),
            curve,
            control: curve
                .points
                .iter()
                .filter(|p| !p.inserted)
                .map(|p| p.pos)
                .collect(),
            polygon: Vec::new(),
        }
    }

    /// A row for a curve built from `params` (the caller keeps the curve): control points from
    /// [`smoothed_polygon`], and the unsmoothed control polygon when smoothed.
    pub fn from_params(label: impl Into<String>, curve: &'a BoundaryCurve, p: &TileParams) -> Self {
        Self {
            label: label.into(),
            curve,
            control: smoothed_polygon(p.a, p.b, p.smoothing),
            polygon: if p.smoothing.rounds > 0 {
                control_polygon(p.a, p.b).to_vec()
            } else {
                Vec::new()
            },
        }
    }
}

// Strip layout (mm).
const STRIP_LEFT: f64 = 14.0;
const STRIP_RIGHT: f64 = 6.0;
const ROW_TITLE: f64 = 8.0;
const ROW_FOOT: f64 = 7.0;
const ROW_GAP: f64 = 3.0;
const LEGEND: f64 = 20.0;

const WARP_FILL: &str = "#d6e6f5";
const CURVE_COLOUR: &str = "#c0392b";
const INTERFACE_COLOUR: &str = "#2e6da4";
const CUBE_COLOUR: &str = "#333333";

/// Side square names in strip order (sigma in [2k, 2k + 2]).
const SQUARE_NAMES: [&str; 4] = ["+x", "+y", "-x", "-y"];

/// Strip coordinate (sigma, z) of a point on the side band: the nearest side square's frame.
fn strip_coords(p: DVec3) -> DVec2 {
    DVec2::new(crate::curve::strip_sigma(p), p.z)
}

/// The strip view of one or more curves, one row per curve, labelled with the string
/// (for example "a=0.8 b=0.5 limit x2"). See [`strip_view_rows_svg`]; here the control points
/// are the curve's own original points.
pub fn strip_view_svg(curves: &[(String, &BoundaryCurve)]) -> String {
    let rows: Vec<StripRow> = curves
        .iter()
        .map(|(l, c)| StripRow::from_curve(l.clone(), c))
        .collect();
    strip_view_rows_svg(&rows)
}

/// The strip view of parameter sets, labelled with [`strip_label`]; each row also shows the
/// unsmoothed control polygon when smoothed. Fails when a curve cannot be built.
pub fn strip_view_params_svg(params: &[TileParams]) -> Result<String, CurveError> {
    let curves: Vec<BoundaryCurve> = params
        .iter()
        .map(BoundaryCurve::new)
        .collect::<Result<_, _>>()?;
    let rows: Vec<StripRow> = params
        .iter()
        .zip(&curves)
        .map(|(p, c)| StripRow::from_params(strip_label(p), c, p))
        .collect();
    Ok(strip_view_rows_svg(&rows))
}

/// The strip view: per row the four side squares unrolled as a strip 8 units wide and 2 high
/// (square labels below, the vertical cube edges as thin lines), the warp region below the
/// curve lightly filled, the curve as one `polyline` of (sigma, z), its control points
/// (projected) as small filled circles, its edge points (inserted on vertical cube edges) as
/// small hollow squares and, when given, the unsmoothed control polygon as hollow circles.
/// A legend closes the picture. An empty slice gives a picture with the legend only.
pub fn strip_view_rows_svg(rows: &[StripRow]) -> String {
    let k = STRIP_MM_PER_UNIT;
    let strip_h = 2.0 * k;
    let row_h = ROW_TITLE + strip_h + ROW_FOOT + ROW_GAP;
    let width = STRIP_LEFT + 8.0 * k + STRIP_RIGHT;
    let height = rows.len() as f64 * row_h + LEGEND;
    let mut out = String::new();
    open_svg(&mut out, width, height, "wovenfold strip view");
    for (r, row) in rows.iter().enumerate() {
        let top = r as f64 * row_h + ROW_TITLE;
        // Page position of strip coordinates (sigma, z).
        let at = |s: DVec2| DVec2::new(STRIP_LEFT + s.x * k, top + (1.0 - s.y) * k);
        let _ = writeln!(out, "<g id=\"row{r}\">");
        text(
            &mut out,
            DVec2::new(STRIP_LEFT, top - 2.5),
            4.0,
            "start",
            " font-weight=\"bold\"",
            &row.label,
        );
        // The curve closed over the strip: from sigma 0 to the return to its first point at 8.
        let strip = row.curve.strip();
        let mut pts: Vec<DVec2> = strip.iter().map(|&(s, z)| at(DVec2::new(s, z))).collect();
        if let Some(&(_, z0)) = strip.first() {
            pts.push(at(DVec2::new(8.0, z0)));
        }
        // Warp region: below the curve.
        let mut region = pts.clone();
        region.push(at(DVec2::new(8.0, -1.0)));
        region.push(at(DVec2::new(0.0, -1.0)));
        let _ = writeln!(
            out,
            "<polygon points=\"{}\" fill=\"{WARP_FILL}\" stroke=\"none\"/>",
            points_attr(&region)
        );
        // Frame: horizontal cube edges z = +-1, vertical cube edges sigma = 0, 2, 4, 6, 8.
        let thin = format!("stroke=\"{CUBE_COLOUR}\" stroke-width=\"0.2\"");
        for z in [1.0, -1.0] {
            line(
                &mut out,
                at(DVec2::new(0.0, z)),
                at(DVec2::new(8.0, z)),
                &thin,
            );
        }
        for e in 0..=4 {
            let s = 2.0 * e as f64;
            line(
                &mut out,
                at(DVec2::new(s, -1.0)),
                at(DVec2::new(s, 1.0)),
                &thin,
            );
        }
        line(
            &mut out,
            at(DVec2::new(0.0, 0.0)),
            at(DVec2::new(8.0, 0.0)),
            "stroke=\"#999999\" stroke-width=\"0.15\" stroke-dasharray=\"1 1\"",
        );
        // Region names, where each tile always is (the centres of the squares).
        let tag = " fill=\"#777777\" font-style=\"italic\"";
        text(
            &mut out,
            at(DVec2::new(3.0, -0.85)),
            3.0,
            "middle",
            tag,
            "warp",
        );
        text(
            &mut out,
            at(DVec2::new(1.0, 0.75)),
            3.0,
            "middle",
            tag,
            "weft",
        );
        // The curve.
        let _ = writeln!(
            out,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{CURVE_COLOUR}\" \
             stroke-width=\"0.45\" stroke-linejoin=\"round\"/>",
            points_attr(&pts)
        );
        // The unsmoothed control polygon (on the cube already), hollow circles.
        for &p in &row.polygon {
            circle(
                &mut out,
                at(strip_coords(project(p))),
                1.1,
                "fill=\"none\" stroke=\"#555555\" stroke-width=\"0.25\"",
            );
        }
        // Control points, projected.
        for &p in &row.control {
            if p.x == 0.0 && p.y == 0.0 {
                continue; // no strip position (never for a built curve)
            }
            circle(
                &mut out,
                at(strip_coords(project(p))),
                0.55,
                "fill=\"#222222\"",
            );
        }
        // Edge points.
        for p in row.curve.points.iter().filter(|p| p.inserted) {
            square(
                &mut out,
                at(DVec2::new(p.sigma, p.pos.z)),
                0.7,
                &format!("fill=\"#ffffff\" stroke=\"{CURVE_COLOUR}\" stroke-width=\"0.25\""),
            );
        }
        // z ticks on the left, square names below.
        for (z, t) in [(1.0, "+1"), (0.0, "0"), (-1.0, "-1")] {
            let p = at(DVec2::new(0.0, z)) + DVec2::new(-1.5, 1.0);
            text(&mut out, p, 3.0, "end", "", t);
        }
        text(
            &mut out,
            at(DVec2::new(0.0, 1.0)) + DVec2::new(-8.5, 2.0 + k),
            3.0,
            "middle",
            " fill=\"#555555\"",
            "z",
        );
        for (i, name) in SQUARE_NAMES.iter().enumerate() {
            let p = at(DVec2::new(2.0 * i as f64 + 1.0, -1.0)) + DVec2::new(0.0, 4.5);
            text(&mut out, p, 3.5, "middle", "", name);
        }
        out.push_str("</g>\n");
    }
    // Legend.
    let y = rows.len() as f64 * row_h + 5.0;
    let x0 = STRIP_LEFT;
    let _ = writeln!(out, "<g id=\"legend\">");
    line(
        &mut out,
        DVec2::new(x0, y),
        DVec2::new(x0 + 6.0, y),
        &format!("stroke=\"{CURVE_COLOUR}\" stroke-width=\"0.45\""),
    );
    text(
        &mut out,
        DVec2::new(x0 + 7.5, y + 1.0),
        3.0,
        "start",
        "",
        "boundary curve",
    );
    circle(&mut out, DVec2::new(x0 + 36.0, y), 0.55, "fill=\"#222222\"");
    text(
        &mut out,
        DVec2::new(x0 + 38.0, y + 1.0),
        3.0,
        "start",
        "",
        "control points (projected)",
    );
    square(
        &mut out,
        DVec2::new(x0 + 82.0, y),
        0.7,
        &format!("fill=\"#ffffff\" stroke=\"{CURVE_COLOUR}\" stroke-width=\"0.25\""),
    );
    text(
        &mut out,
        DVec2::new(x0 + 84.0, y + 1.0),
        3.0,
        "start",
        "",
        "edge points",
    );
    circle(
        &mut out,
        DVec2::new(x0 + 106.0, y),
        1.1,
        "fill=\"none\" stroke=\"#555555\" stroke-width=\"0.25\"",
    );
    text(
        &mut out,
        DVec2::new(x0 + 108.5, y + 1.0),
        3.0,
        "start",
        "",
        "unsmoothed control polygon",
    );
    let _ = writeln!(
        out,
        "<rect x=\"{}\" y=\"{}\" width=\"6.000\" height=\"3.000\" fill=\"{WARP_FILL}\"/>",
        num(x0),
        num(y + 3.5)
    );
    text(
        &mut out,
        DVec2::new(x0 + 7.5, y + 6.0),
        3.0,
        "start",
        "",
        "warp (below the curve)",
    );
    text(
        &mut out,
        DVec2::new(x0, y + 11.5),
        3.0,
        "start",
        " fill=\"#555555\"",
        &format!(
            "Side squares unrolled counter-clockwise about +z; across: sigma, up: z; \
             1 unit = {STRIP_MM_PER_UNIT} mm."
        ),
    );
    out.push_str("</g>\n</svg>\n");
    out
}

// ---------------------------------------------------------------------------------------------
// Tile views.

/// How a mesh edge is drawn in a tile view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum EdgeClass {
    /// Between two interface faces (the fan edges from the centre).
    Interface,
    /// Between an interface face and a cube-boundary face: the boundary curve.
    Curve,
    /// Between two cube-boundary faces (cube edges and seams in a cube face).
    Cube,
}

fn edge_class(kinds: &[FaceKind]) -> EdgeClass {
    let interface = kinds.iter().filter(|k| **k == FaceKind::Interface).count();
    if interface == kinds.len() {
        EdgeClass::Interface
    } else if interface > 0 {
        EdgeClass::Curve
    } else {
        EdgeClass::Cube
    }
}

// Tile view layout (mm).
const VIEW_MARGIN: f64 = 8.0;
const VIEW_TITLE: f64 = 8.0;
const VIEW_FOOT: f64 = 16.0;

/// Axonometric line drawings of the warp and the weft tile side by side, at true size (mm,
/// 1:1) and seen along [`view_direction`]: every mesh edge once (from [`Topology`]),
/// interface edges blue, the boundary curve red, cube-boundary edges dark grey. Edges with no
/// face turned towards the viewer are drawn thin and dashed (a cue, not exact hidden-line
/// removal: the tiles are not convex).
pub fn tile_views_svg(tile: &Tile) -> String {
    let s = tile.mm_per_unit();
    let meshes = [
        ("warp", tile.warp.scaled(s)),
        ("weft", tile.weft().scaled(s)),
    ];
    // Common screen bounds: both tiles lie in the cell, so use the cell's 8 corners.
    let corners: Vec<DVec2> = (0..8)
        .map(|i| {
            let c = |bit: usize| if i & bit == 0 { -s } else { s };
            axonometric(DVec3::new(c(1), c(2), c(4)))
        })
        .collect();
    let lo = corners.iter().fold(DVec2::INFINITY, |a, p| a.min(*p));
    let hi = corners.iter().fold(DVec2::NEG_INFINITY, |a, p| a.max(*p));
    let panel = hi - lo;
    let width = VIEW_MARGIN * 3.0 + 2.0 * panel.x;
    let height = VIEW_TITLE + VIEW_MARGIN + panel.y + VIEW_FOOT;
    let mut out = String::new();
    open_svg(&mut out, width, height, "wovenfold tile views");
    let d = view_direction();
    for (i, (name, mesh)) in meshes.iter().enumerate() {
        let x0 = VIEW_MARGIN + i as f64 * (panel.x + VIEW_MARGIN);
        let y0 = VIEW_TITLE + VIEW_MARGIN / 2.0;
        // Page position: screen right -> +x, screen up -> -y.
        let at = |p: DVec3| {
            let q = axonometric(p);
            DVec2::new(x0 + (q.x - lo.x), y0 + (hi.y - q.y))
        };
        let _ = writeln!(out, "<g id=\"{name}\">");
        text(
            &mut out,
            DVec2::new(x0 + panel.x / 2.0, VIEW_TITLE - 1.0),
            4.5,
            "middle",
            " font-weight=\"bold\"",
            name,
        );
        draw_edges(&mut out, mesh, d, &at);
        out.push_str("</g>\n");
    }
    let p = &tile.params;
    let caption = format!(
        "{}; cell {} mm; 1:1; view from azimuth 35 deg, elevation 30 deg",
        strip_label(p),
        p.size_mm
    );
    let y = height - VIEW_FOOT + 5.0;
    text(
        &mut out,
        DVec2::new(VIEW_MARGIN, y),
        3.0,
        "start",
        "",
        &caption,
    );
    let legend = [
        (INTERFACE_COLOUR, "0.25", "interface"),
        (CURVE_COLOUR, "0.45", "boundary curve"),
        (CUBE_COLOUR, "0.3", "cube boundary"),
    ];
    for (j, (colour, w, label)) in legend.into_iter().enumerate() {
        let x = VIEW_MARGIN + j as f64 * 34.0;
        line(
            &mut out,
            DVec2::new(x, y + 5.0),
            DVec2::new(x + 6.0, y + 5.0),
            &format!("stroke=\"{colour}\" stroke-width=\"{w}\""),
        );
        text(
            &mut out,
            DVec2::new(x + 7.5, y + 6.0),
            3.0,
            "start",
            "",
            label,
        );
    }
    out.push_str("</svg>\n");
    out
}

/// Draws every edge of `mesh` once: first those facing away from the viewer (dashed), then
/// the others, each group in edge-id order.
fn draw_edges(out: &mut String, mesh: &Mesh, towards_viewer: DVec3, at: &dyn Fn(DVec3) -> DVec2) {
    let top = Topology::new(mesh);
    let front: Vec<bool> = (0..mesh.faces.len())
        .map(|f| {
            mesh.face_normal(f)
                .is_some_and(|n| n.dot(towards_viewer) > 0.0)
        })
        .collect();
    for pass_front in [false, true] {
        for e in &top.edges {
            let is_front = e.uses.iter().any(|u| front[u.face]);
            if is_front != pass_front {
                continue;
            }
            let kinds: Vec<FaceKind> = e.uses.iter().map(|u| mesh.kinds[u.face]).collect();
            let (colour, w) = match edge_class(&kinds) {
                EdgeClass::Interface => (INTERFACE_COLOUR, 0.25),
                EdgeClass::Curve => (CURVE_COLOUR, 0.45),
                EdgeClass::Cube => (CUBE_COLOUR, 0.3),
            };
            let style = if is_front {
                format!(
                    "stroke=\"{colour}\" stroke-width=\"{}\" stroke-linecap=\"round\"",
                    num(w)
                )
            } else {
                format!(
                    "stroke=\"{colour}\" stroke-width=\"{}\" stroke-opacity=\"0.45\" \
                     stroke-dasharray=\"0.8 0.8\"",
                    num(0.5 * w)
                )
            };
            let (a, b) = (mesh.positions[e.v[0]], mesh.positions[e.v[1]]);
            line(out, at(a), at(b), &style);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Scheme, Smoothing};

    /// Checks that tags are balanced (a small XML well-formedness check: elements nest,
    /// self-closing elements close themselves; declarations and comments are skipped).
    fn assert_balanced(svg: &str) {
        let mut stack: Vec<String> = Vec::new();
        let mut rest = svg;
        while let Some(i) = rest.find('<') {
            let j = rest[i..].find('>').expect("unclosed tag") + i;
            let tag = &rest[i + 1..j];
            rest = &rest[j + 1..];
            if tag.starts_with('?') || tag.starts_with('!') {
                continue;
            }
            assert!(!tag.contains('<'), "'<' inside a tag: {tag}");
            if let Some(name) = tag.strip_prefix('/') {
                let open = stack.pop().unwrap_or_else(|| panic!("stray </{name}>"));
                assert_eq!(open, name.trim(), "mismatched close tag");
            } else if !tag.ends_with('/') {
                let name = tag.split_whitespace().next().expect("tag name");
                stack.push(name.to_string());
            }
        }
        assert!(stack.is_empty(), "unclosed elements {stack:?}");
        assert!(!rest.contains('>'), "stray '>' after the last tag");
    }

    /// The value of attribute `name` of the root `<svg>` element.
    fn root_attr<'s>(svg: &'s str, name: &str) -> &'s str {
        let start = svg.find("<svg ").expect("root element");
        let end = svg[start..].find('>').unwrap() + start;
        let tag = &svg[start..end];
        let key = format!(" {name}=\"");
        let i = tag.find(&key).unwrap_or_else(|| panic!("no {name}")) + key.len();
        let j = tag[i..].find('"').unwrap() + i;
        &tag[i..j]
    }

    fn assert_mm_document(svg: &str) {
        assert!(svg.starts_with("<?xml"));
        assert_balanced(svg);
        for a in ["width", "height"] {
            let v = root_attr(svg, a);
            assert!(v.ends_with("mm"), "{a}={v}");
            let n: f64 = v.trim_end_matches("mm").parse().expect("number");
            assert!(n > 0.0);
        }
        let vb: Vec<f64> = root_attr(svg, "viewBox")
            .split(' ')
            .map(|t| t.parse().unwrap())
            .collect();
        assert_eq!(vb.len(), 4);
        assert_eq!(format!("{}mm", num(vb[2])), root_attr(svg, "width"));
        assert_eq!(format!("{}mm", num(vb[3])), root_attr(svg, "height"));
        assert!(
            !svg.contains("NaN") && !svg.contains("inf"),
            "non-finite number"
        );
        assert!(!svg.contains("-0.000"), "negative zero");
    }

    fn params(a: f64, b: f64, scheme: Scheme, n: u32) -> TileParams {
        TileParams::new(a, b, Smoothing::new(scheme, n).unwrap(), 50.0).unwrap()
    }

    #[test]
    fn strip_view_is_balanced_in_mm_deterministic_with_one_polyline_per_curve() {
        let ps = [
            params(0.8, 0.5, Scheme::Limit, 2),
            params(1.0, 0.0, Scheme::Corner, 0),
            params(1.0, 1.0, Scheme::Corner, 0),
        ];
        let curves: Vec<BoundaryCurve> =
            ps.iter().map(|p| BoundaryCurve::new(p).unwrap()).collect();
        let named: Vec<(String, &BoundaryCurve)> = ps
            .iter()
            .zip(&curves)
            .map(|(p, c)| (strip_label(p), c))
            .collect();
        let svg = strip_view_svg(&named);
        assert_mm_document(&svg);
        assert_eq!(svg, strip_view_svg(&named), "deterministic");
        assert_eq!(svg.matches("<polyline").count(), 3);
        assert!(svg.contains(">a=0.8 b=0.5 limit x2</text>"));
        for name in SQUARE_NAMES {
            assert_eq!(svg.matches(&format!(">{name}</text>")).count(), 3);
        }
        // One control-point circle per original curve point, one square per edge point.
        let originals: usize = curves
            .iter()
            .map(|c| c.points.iter().filter(|p| !p.inserted).count())
            .sum();
        assert_eq!(svg.matches("r=\"0.550\"").count(), originals + 1); // + legend
        let edge_points: usize = curves
            .iter()
            .map(|c| c.points.iter().filter(|p| p.inserted).count())
            .sum();
        assert_eq!(svg.matches("width=\"1.400\"").count(), edge_points + 1);
        // With parameters the control points are the smoothed polygon, and the unsmoothed
        // polygon is shown for the smoothed row only.
        let by_params = strip_view_params_svg(&ps).unwrap();
        assert_mm_document(&by_params);
        assert_eq!(by_params.matches("<polyline").count(), 3);
        assert_eq!(by_params.matches("r=\"1.100\"").count(), 8 + 1);
        assert_eq!(by_params.matches("r=\"0.550\"").count(), 32 + 8 + 8 + 1);
    }

    #[test]
    fn strip_view_geometry_is_in_the_strip() {
        // Every polyline point lies in the strip rectangle of its row.
        let p = params(0.5, 0.5, Scheme::Vertex, 3);
        let c = BoundaryCurve::new(&p).unwrap();
        let svg = strip_view_svg(&[("x".to_string(), &c)]);
        let i = svg.find("<polyline points=\"").unwrap() + 18;
        let j = svg[i..].find('"').unwrap() + i;
        let pts: Vec<(f64, f64)> = svg[i..j]
            .split(' ')
            .map(|t| {
                let (x, y) = t.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        assert_eq!(pts.len(), c.len() + 1);
        let k = STRIP_MM_PER_UNIT;
        for (x, y) in &pts {
            assert!((STRIP_LEFT..=STRIP_LEFT + 8.0 * k).contains(x), "x {x}");
            assert!((ROW_TITLE..=ROW_TITLE + 2.0 * k).contains(y), "y {y}");
        }
        // Closed over the strip: starts at sigma 0, ends at sigma 8 at the same height.
        assert_eq!(pts[0].0, STRIP_LEFT);
        assert_eq!(pts[pts.len() - 1].0, STRIP_LEFT + 8.0 * k);
        assert_eq!(pts[0].1, pts[pts.len() - 1].1);
        // x increases along the curve (a graph over sigma).
        assert!(pts.windows(2).all(|w| w[1].0 >= w[0].0));
    }

    #[test]
    fn empty_strip_view_and_escaping() {
        let svg = strip_view_svg(&[]);
        assert_mm_document(&svg);
        assert_eq!(svg.matches("<polyline").count(), 0);
        let c = BoundaryCurve::new(&params(0.5, 0.5, Scheme::Corner, 0)).unwrap();
        let svg = strip_view_svg(&[("a<b & \"c\"".to_string(), &c)]);
        assert_mm_document(&svg);
        assert!(svg.contains("a&lt;b &amp; &quot;c&quot;"));
    }

    #[test]
    fn tile_views_draw_every_edge_once() {
        for (p, name) in [
            (TileParams::default(), "default"),
            (params(1.0, 1.0, Scheme::Corner, 0), "a=b=1"),
            (params(0.8, 0.5, Scheme::Limit, 3), "limit x3"),
        ] {
            let t = Tile::new(&p).unwrap();
            let svg = tile_views_svg(&t);
            assert_mm_document(&svg);
            assert_eq!(svg, tile_views_svg(&t), "{name}: deterministic");
            let edges = Topology::new(&t.warp).edges.len();
            // Warp and weft have the same edges; + 3 legend lines.
            assert_eq!(svg.matches("<line").count(), 2 * edges + 3, "{name}");
            let curve = svg.matches(&format!("stroke=\"{CURVE_COLOUR}\"")).count();
            // The curve has one edge per curve segment (at least; cube edges may split them).
            assert!(curve > 2 * t.curve.len(), "{name}: {curve} curve edges");
            // 1:1 in mm: the panel is at least the cell's width wide.
            let w: f64 = root_attr(&svg, "width")
                .trim_end_matches("mm")
                .parse()
                .unwrap();
            assert!(w > 2.0 * p.size_mm, "{name}: width {w}");
        }
    }

    #[test]
    fn numbers_have_fixed_decimals_and_no_negative_zero() {
        assert_eq!(num(1.0), "1.000");
        assert_eq!(num(-0.0), "0.000");
        assert_eq!(num(-0.0001), "0.000");
        assert_eq!(num(-0.0006), "-0.001");
        assert_eq!(num(12.34567), "12.346");
    }

    #[test]
    fn labels() {
        assert_eq!(
            strip_label(&params(0.8, 0.5, Scheme::Limit, 2)),
            "a=0.8 b=0.5 limit x2"
        );
        assert_eq!(
            strip_label(&TileParams::default()),
            "a=0.8 b=0.5 unsmoothed"
        );
    }
}
