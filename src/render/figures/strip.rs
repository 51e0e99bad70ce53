//! The strip view of boundary curves (the four side squares of the cube unrolled).

use super::*;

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
pub(super) const STRIP_LEFT: f64 = 14.0;
const STRIP_RIGHT: f64 = 6.0;
pub(super) const ROW_TITLE: f64 = 8.0;
const ROW_FOOT: f64 = 7.0;
const ROW_GAP: f64 = 3.0;
const LEGEND: f64 = 20.0;

const WARP_FILL: &str = "#d6e6f5";

/// Side square names in strip order (sigma in [2k, 2k + 2]).
pub(super) const SQUARE_NAMES: [&str; 4] = ["+x", "+y", "-x", "-y"];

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
