//! The pattern map: the grid seen from above (a cylinder unrolled: columns along the axis,
//! rows around it), each cell in the colour of the thread that lies over, row and column
//! numbers, and per tile its type and how it is turned (an orientation glyph).

use super::Kit;
use super::page::{BODY_MM, Doc, SMALL_MM, bold, swatch};
use crate::render::canvas::{Anchor, Canvas, Pen};
use crate::render::paint::{WARP_RGB, WEFT_RGB, lighten};
use crate::render::shapes::arrow_head;
use crate::weave::{LayoutKind, Placed, Thread, Weave};
use glam::{DMat3, DVec2, DVec3};

/// Largest cell on the map (mm).
const MAX_CELL_MM: f64 = 18.0;

/// The orientation of a placed tile on the map: the direction (page, y down) its own +y axis
/// points to, and whether its own +z points up (right side up).
pub fn glyph(t: &Placed, layout: LayoutKind) -> (DVec2, bool) {
    if layout == LayoutKind::Cylinder {
        // Types are defined in their cell's frame: every tile of a type sits alike.
        return (DVec2::new(0.0, -1.0), true);
    }
    let r = DMat3::from_mat4(t.transform);
    let y = r * DVec3::Y;
    let up = (r * DVec3::Z).z > 0.0;
    let d = DVec2::new(y.x, -y.y);
    (d.try_normalize().unwrap_or(DVec2::new(0.0, -1.0)), up)
}

/// Draws an orientation glyph: an arrow of length `len` centred at `at` along `dir`, its
/// head filled when right side up, hollow when upside down.
pub fn draw_glyph(c: &mut Canvas, at: DVec2, dir: DVec2, up: bool, len: f64, colour: [f64; 3]) {
    let a = at - dir * (len / 2.0);
    let b = at + dir * (len / 2.0);
    let head = len * 0.45;
    c.line(vec![a, b - dir * head * 0.6], Pen::solid(colour, 0.3));
    let fill = if up { Some(colour) } else { Some([1.0; 3]) };
    c.polygon(arrow_head(b, a, head), fill, Some(Pen::solid(colour, 0.25)));
}

/// Adds the pattern map page.
pub fn map_page(doc: &mut Doc, _kit: &Kit, w: &Weave) {
    let left = doc.left();
    let width = doc.content_width();
    let bottom = doc.bottom();
    let cyl = w.spec.layout == LayoutKind::Cylinder;
    let heading = if cyl {
        "Pattern map (the cylinder unrolled)"
    } else {
        "Pattern map (seen from above)"
    };
    let (c, y0) = doc.page(heading);
    let (cols, rows) = (w.spec.cols, w.spec.rows);
    let legend_h = 42.0;
    let avail_w = width - 14.0;
    let avail_h = bottom - y0 - legend_h - 12.0;
    let cell = (avail_w / cols as f64)
        .min(avail_h / rows as f64)
        .min(MAX_CELL_MM);
    let gx = left + 10.0 + (avail_w - cell * cols as f64) / 2.0;
    let gy = y0 + 2.0;
    let grid_h = cell * rows as f64;
    let font = (cell * 0.3).clamp(1.4, 3.0);
    let mut by_cell: Vec<[Option<&Placed>; 2]> = vec![[None, None]; rows * cols];
    for t in &w.tiles {
        let k = t.row * cols + t.col;
        by_cell[k][usize::from(t.thread == Thread::Weft)] = Some(t);
    }
    for r in 0..rows {
        // Row 0 at the bottom (lowest y).
        let y = gy + grid_h - (r + 1) as f64 * cell;
        c.text(
            DVec2::new(gx - 2.0, y + cell / 2.0 + font * 0.35),
            font,
            Anchor::End,
            &r.to_string(),
        );
        for col in 0..cols {
            let x = gx + col as f64 * cell;
            let [warp, weft] = by_cell[r * cols + col];
            let warp_over = warp.is_some_and(|t| t.over);
            let bg = if warp_over { WARP_RGB } else { WEFT_RGB };
            c.rect(
                [x, y, cell, cell],
                Some(lighten(bg, 0.55)),
                Some(Pen::solid([0.3; 3], 0.2)),
            );
            // The tile that is over (upper half, bold) and the one under (lower half).
            let (over, under) = if warp_over {
                (warp, weft)
            } else {
                (weft, warp)
            };
            for (k, t) in [over, under].into_iter().enumerate() {
                let Some(t) = t else { continue };
                let label = &w.types[t.type_index].label;
                let cy = y + cell * (0.3 + 0.42 * k as f64);
                let colour = if t.thread == Thread::Warp {
                    [0.45, 0.2, 0.0]
                } else {
                    [0.0, 0.15, 0.45]
                };
                c.styled_text(
                    DVec2::new(x + cell * 0.3, cy + font * 0.35),
                    font,
                    Anchor::Middle,
                    k == 0,
                    colour,
                    label,
                );
                let (dir, up) = glyph(t, w.spec.layout);
                draw_glyph(
                    c,
                    DVec2::new(x + cell * 0.7, cy),
                    dir,
                    up,
                    cell * 0.3,
                    colour,
                );
            }
        }
    }
    for col in 0..cols {
        let x = gx + (col as f64 + 0.5) * cell;
        c.text(
            DVec2::new(x, gy + grid_h + font + 1.5),
            font,
            Anchor::Middle,
            &col.to_string(),
        );
    }
    let mut y = gy + grid_h + font + 8.0;
    let axes = if cyl {
        "Columns (numbers below) run along the axis; rows (numbers left) go around it, row 0 at \
         the top of the cylinder, rows counting towards +y. Column C is the warp ring C."
    } else {
        "Columns (numbers below) run along x, one warp each; rows (numbers left) along y, one \
         weft each; row 0 is the row nearest you."
    };
    y = c.paragraph(DVec2::new(left, y), SMALL_MM, width, axes) + 2.0;
    swatch(
        c,
        DVec2::new(left, y),
        [5.0, 4.0],
        lighten(WARP_RGB, 0.55),
        "warp over (its tile on top)",
    );
    swatch(
        c,
        DVec2::new(left + 70.0, y),
        [5.0, 4.0],
        lighten(WEFT_RGB, 0.55),
        "weft over (its tile on top)",
    );
    y += 6.0;
    bold(c, DVec2::new(left, y), BODY_MM * 0.9, "In each cell");
    y += 5.0;
    let text = if cyl {
        "Upper line, bold: the type of the tile that lies outside (over); lower line: the tile \
         inside (under). Each of the four types always sits the same way in its cell: the arrow \
         points around the cylinder (towards the next row)."
    } else {
        "Upper line, bold: the type of the tile on top (over); lower line: the tile below it \
         (under). The arrow is the tile's own y direction (the arrow on its folding page); a \
         filled head means the tile lies as on its folding page, a hollow head means it is \
         turned upside down (a half-turn about its long axis)."
    };
    y = c.paragraph(DVec2::new(left, y), SMALL_MM, width - 30.0, text);
    // The two glyphs the text explains: right side up (filled), upside down (hollow).
    for (dx, up) in [(20.0, true), (8.0, false)] {
        let at = DVec2::new(left + width - dx, y - 6.0);
        draw_glyph(c, at, DVec2::new(0.0, -1.0), up, 7.0, [0.0; 3]);
    }
}
