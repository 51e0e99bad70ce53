//! The loft's picture: the layer preview (`layers-preview.svg`: a few layers side by side,
//! every line's polygons in its own colour, the control lines on top). The stacking guide
//! page is a cut-kit drawing and lives with the kit ([`crate::loft::kit`]).
//!
//! Layers are drawn as seen from above: x to the right, z down the page (the thesis frame
//! seen from +y; the mesh frame's X right, Y up).

use crate::loft::{Loft, lines};
use crate::sheets::svg::num;
use glam::DVec2;
use std::fmt::Write as _;

/// Side of one layer panel in the preview (px, 1 px = 1 SVG user unit).
const PANEL_PX: f64 = 240.0;
/// Gap between panels (px).
const GAP_PX: f64 = 24.0;

/// A colour per line: hues spread by the golden angle, horizontal lines warm, vertical cool.
pub fn line_colour(line: usize, horizontal: bool) -> String {
    let h = (line as f64 * 137.508).rem_euclid(60.0) + if horizontal { 0.0 } else { 180.0 };
    let (s, l) = (0.55, if line.is_multiple_of(2) { 0.62 } else { 0.5 });
    let c = (1.0 - (2.0 * l - 1.0f64).abs()) * s;
    let x = c * (1.0 - ((h / 60.0).rem_euclid(2.0) - 1.0).abs());
    let m = l - c / 2.0;
    let (r, g, b) = match (h / 60.0) as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let to = |v: f64| ((v + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    format!("#{:02x}{:02x}{:02x}", to(r), to(g), to(b))
}

/// The layers shown in the preview: top, quarter, middle, three quarters, bottom.
pub fn preview_layers(m: usize) -> Vec<usize> {
    let mut v: Vec<usize> = [0.0, 0.25, 0.5, 0.75, 1.0]
        .iter()
        .map(|t| (t * (m - 1) as f64).round() as usize)
        .collect();
    v.dedup();
    v
}

/// The preview SVG (domain polygons of a few layers, control lines, labels).
pub fn preview_svg(loft: &Loft) -> String {
    let show = preview_layers(loft.params.layers);
    let w = show.len() as f64 * (PANEL_PX + GAP_PX) + GAP_PX;
    let h = PANEL_PX + 4.0 * GAP_PX;
    let mut s = String::new();
    let _ = write!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
         viewBox=\"0 0 {w} {h}\">\n<rect width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n"
    );
    let px = PANEL_PX / 2.0;
    for (k, &i) in show.iter().enumerate() {
        let layer = &loft.layers[i];
        let ox = GAP_PX + k as f64 * (PANEL_PX + GAP_PX);
        let oy = 2.5 * GAP_PX;
        // (u, v) -> page: x right, z = -v down.
        let at = |p: DVec2| (ox + (p.x + 1.0) * px, oy + (1.0 - p.y) * px);
        for (line, polys) in layer.domain.iter().enumerate() {
            let colour = line_colour(line, loft.lines[line].horizontal);
            for poly in polys {
                let mut d = String::new();
                for r in poly.rings() {
                    for (j, &p) in r.iter().enumerate() {
                        let (x, y) = at(p);
                        let _ = write!(
                            d,
                            "{}{} {} ",
                            if j == 0 { "M" } else { "L" },
                            num(x),
                            num(y)
                        );
                    }
                    d.push_str("Z ");
                }
                let _ = writeln!(
                    s,
                    "<path d=\"{}\" fill=\"{colour}\" fill-rule=\"evenodd\" stroke=\"#202020\" \
                     stroke-width=\"0.6\"/>",
                    d.trim_end()
                );
            }
        }
        let _ = writeln!(
            s,
            "<clipPath id=\"panel{k}\"><rect x=\"{}\" y=\"{}\" width=\"{PANEL_PX}\" \
             height=\"{PANEL_PX}\"/></clipPath>\n<g clip-path=\"url(#panel{k})\">",
            num(ox),
            num(oy)
        );
        for line in &loft.lines {
            let (a, b) = lines::segment(&loft.params, line, layer.state, loft.params.length);
            let (a, b) = (at(a), at(b));
            let _ = writeln!(
                s,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#000000\" \
                 stroke-width=\"1.2\" stroke-dasharray=\"3 2\"/>",
                num(a.0),
                num(a.1),
                num(b.0),
                num(b.1)
            );
        }
        s.push_str("</g>\n");
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"12\" \
             text-anchor=\"middle\">layer {} of {}, y = {:.3}</text>\n<text x=\"{}\" \
             y=\"{}\" font-family=\"sans-serif\" font-size=\"12\" text-anchor=\"middle\">\
             turned {:.1} deg, scale {:.3}</text>",
            num(ox + px),
            num(oy - 22.0),
            i + 1,
            loft.params.layers,
            layer.y,
            num(ox + px),
            num(oy - 7.0),
            layer.state.angle.to_degrees(),
            layer.state.scale
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"13\">{} {}x{}, {} sites \
         per line, length {} L (case {}), offset {}, ramp {}; seen from above: x right, z down</text>",
        GAP_PX,
        num(h - 10.0),
        loft.params.pattern.name(),
        loft.params.cells,
        loft.params.cells,
        loft.params.sites,
        loft.params.length,
        loft.case.number(),
        loft.params.offset,
        loft.params.ramp.text()
    );
    s.push_str("</svg>\n");
    s
}
