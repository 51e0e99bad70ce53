//! Axonometric line drawings of the warp and the weft tile.

use super::*;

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
