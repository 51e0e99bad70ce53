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

/// Colours shared by the strip and tile views.
const CURVE_COLOUR: &str = "#c0392b";
const INTERFACE_COLOUR: &str = "#2e6da4";
const CUBE_COLOUR: &str = "#333333";

mod strip;
mod tiles;

pub use strip::{StripRow, strip_view_params_svg, strip_view_rows_svg, strip_view_svg};
pub use tiles::tile_views_svg;

#[cfg(test)]
mod tests {
    use super::strip::{ROW_TITLE, SQUARE_NAMES, STRIP_LEFT};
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
