//! Step-by-step assembly pages, drawn from the computed buildable order ([`super::order`]):
//! each step is one layer (the tiles that lie under, then those over them) of one row of a
//! slab or height field, or of one ring of a cylinder; two steps to a page.
//!
//! Each step says how the tiles move in a builder's words ("lower each tile straight down onto
//! its place", "push each tile straight in towards the axis"), pictures what is already built
//! in grey and the tiles it adds in their thread's colour with an arrow (a lyon path) along
//! the motion of each, and lists the parts: per type and turn the count, the orientation glyph
//! of the pattern map with the turn in words ([`super::turn`]), the cells it goes into and the
//! tiles it attaches to. The parts counts of all steps add up to the tiles of the layout.

use super::Kit;
use super::map::{draw_glyph, glyph};
use super::order::{Layer, Order, Step, order};
use super::page::{BODY_MM, Doc, SMALL_MM, bold};
use super::turn::describe;
use crate::render::bsp::Frame;
use crate::render::canvas::{Anchor, Canvas, Pen};
use crate::render::load::weave_scene;
use crate::render::paint::{BUILT_RGB, Paint};
use crate::render::shapes::{TOLERANCE_MM, arrow_head, flatten};
use crate::render::{Render, View};
use crate::weave::{LayoutKind, Thread, Weave};
use glam::{DVec2, DVec3};
use std::collections::BTreeMap;

/// Colour of the motion arrows.
const ARROW_RGB: [f64; 3] = [0.05, 0.05, 0.05];

/// The view of the step pictures.
pub fn step_view(w: &Weave) -> View {
    match w.spec.layout {
        LayoutKind::Cylinder => View::new(DVec3::new(0.2, -1.0, 0.5)).expect("valid"),
        _ => View::new(DVec3::new(0.8, -1.0, 1.1)).expect("valid"),
    }
}

fn centre(w: &Weave, tile: usize) -> DVec3 {
    let m = &w.tiles[tile].mesh;
    let n = m.positions.len().max(1) as f64;
    m.positions.iter().copied().sum::<DVec3>() / n
}

/// The arrow of one move on the page: a lyon path (shaft and head) ending just outside the
/// tile's centre, along the motion; returns the tail (for the tile's label).
fn motion_arrow(c: &mut Canvas, frame: &Frame, w: &Weave, tile: usize, d: DVec3) -> DVec2 {
    let (tip, tail) = arrow_ends(frame, w, tile, d);
    let head = 2.2;
    let mut b = lyon::path::Path::builder();
    let q = |v: DVec2| lyon::math::point(v.x as f32, v.y as f32);
    b.begin(q(tail));
    let base = tip - (tip - tail).normalize_or_zero() * head * 0.6;
    b.line_to(q(base));
    b.end(false);
    let corners = arrow_head(tip, tail, head);
    if corners.len() == 3 {
        b.begin(q(corners[0]));
        b.line_to(q(corners[1]));
        b.line_to(q(corners[2]));
        b.end(true);
    }
    for (pts, closed) in flatten(&b.build(), TOLERANCE_MM) {
        if closed {
            c.polygon(pts, Some(ARROW_RGB), None);
        } else {
            c.line(pts, Pen::solid(ARROW_RGB, 0.35));
        }
    }
    tail
}

/// Where a move's arrow starts and ends on the page (tip, tail): it ends just outside the
/// tile's centre and points along the motion.
fn arrow_ends(frame: &Frame, w: &Weave, tile: usize, d: DVec3) -> (DVec2, DVec2) {
    let cyl = w.spec.layout == LayoutKind::Cylinder;
    let len = w.cell_mm * if cyl { 0.4 } else { 0.9 };
    let tip3 = centre(w, tile) - d * (w.cell_mm * if cyl { 0.45 } else { 0.55 });
    (frame.map(tip3), frame.map(tip3 - d * len))
}

/// The frame of a step picture: the scene fitted into `rect`, then shrunk so that the arrows
/// (and their labels) stay inside it too.
fn step_frame(render: &Render, w: &Weave, s: &Step, rect: [f64; 4]) -> Frame {
    let f0 = render.fit(rect, 2.0);
    let (mut lo, mut hi) = (
        DVec2::new(rect[0], rect[1]),
        DVec2::new(rect[0] + rect[2], rect[1] + rect[3]),
    );
    let label = SMALL_MM * 1.5;
    for m in &s.moves {
        let (_, tail) = arrow_ends(&f0, w, m.tile, m.direction);
        lo = lo.min(tail - DVec2::splat(label));
        hi = hi.max(tail + DVec2::splat(label));
    }
    // Per side, how far the arrows reach out of the rectangle (at most 30 % of it).
    let (wx, hy) = (rect[2] * 0.3, rect[3] * 0.3);
    let l = (rect[0] - lo.x).clamp(0.0, wx);
    let t = (rect[1] - lo.y).clamp(0.0, hy);
    let r = (hi.x - rect[0] - rect[2]).clamp(0.0, wx);
    let b = (hi.y - rect[1] - rect[3]).clamp(0.0, hy);
    if l + t + r + b <= 0.0 {
        return f0;
    }
    // Shrinking the scene pulls the arrows in as well, so this inset is enough.
    let inset = [rect[0] + l, rect[1] + t, rect[2] - l - r, rect[3] - t - b];
    render.fit(inset, 2.0)
}

/// One line of a step's parts list: tiles of one type, thread and turn.
#[derive(Debug, Clone, PartialEq)]
pub struct PartLine {
    /// The type's label.
    pub label: String,
    /// The tiles (indices into `Weave::tiles`).
    pub tiles: Vec<usize>,
    /// The text.
    pub text: String,
}

/// What a step adds, grouped per (type, thread, turn): count, turn, cells, attachments
/// (`magnets`: whether the kit has magnets, which then are what meets).
pub fn part_lines(w: &Weave, s: &Step, magnets: bool) -> Vec<PartLine> {
    let cyl = w.spec.layout == LayoutKind::Cylinder;
    let mut groups: BTreeMap<(String, &str, String), Vec<usize>> = BTreeMap::new();
    for m in &s.moves {
        let t = &w.tiles[m.tile];
        // Cylinder types are defined in their cell's frame: each sits in its cell as on its
        // folding page, its top (+z) away from the axis; the turn around the ring is the cell's.
        let turn = if cyl {
            "its top (up on its folding page) facing away from the axis".to_string()
        } else {
            describe(&t.transform)
        };
        let key = (w.types[t.type_index].label.clone(), t.thread.name(), turn);
        groups.entry(key).or_default().push(m.tile);
    }
    let g = s.group;
    let under = s.layer == Layer::Under;
    let mut out = Vec::new();
    for ((label, thread, turn), tiles) in groups {
        let along: Vec<String> = tiles
            .iter()
            .map(|&i| (if cyl { w.tiles[i].row } else { w.tiles[i].col }).to_string())
            .collect();
        let cells = if cyl {
            format!("ring {g}, rows {}", along.join(", "))
        } else {
            format!("row {g}, columns {}", along.join(", "))
        };
        let warp = thread == Thread::Warp.name();
        // The thread runs across the groups (a warp across rows, a weft across rings) or
        // along the group; its tile meets the tiles of its thread on both sides.
        let across = if cyl { !warp } else { warp };
        let meets = if magnets {
            "its magnets meet"
        } else {
            "it meets"
        };
        let attach = match (across, g) {
            (true, 0) => "it starts its thread: nothing to attach to yet".to_string(),
            (true, _) => format!(
                "{meets} the {thread} tile of {} {} in the same {}",
                if cyl { "ring" } else { "row" },
                g - 1,
                if cyl { "row" } else { "column" }
            ),
            (false, _) => format!(
                "{meets} the {thread} tiles beside it in this {}",
                if cyl { "ring" } else { "row" }
            ),
        };
        let side = match (under, cyl) {
            (true, false) => "under (lower side)",
            (false, false) => "over (upper side)",
            (true, true) => "under (inside)",
            (false, true) => "over (outside)",
        };
        let text = format!(
            "{} x tile {label}, {thread} {side}, {turn}; into {cells}; {attach}",
            tiles.len()
        );
        out.push(PartLine { label, tiles, text });
    }
    out
}

/// "4 x tile A, 4 x tile B = 8 tiles": the parts count of a step.
pub fn parts_count(w: &Weave, s: &Step) -> String {
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    for m in &s.moves {
        *counts
            .entry(w.types[w.tiles[m.tile].type_index].label.as_str())
            .or_default() += 1;
    }
    let parts: Vec<String> = counts
        .iter()
        .map(|(l, c)| format!("{c} x tile {l}"))
        .collect();
    format!("{} = {} tiles", parts.join(", "), s.moves.len())
}

/// Adds the step pages (two steps per page).
pub fn step_pages(doc: &mut Doc, kit: &Kit, w: &Weave) {
    let scene = weave_scene(w);
    let render = Render::new(&scene, step_view(w));
    let o: Order = order(w);
    let n = o.steps.len();
    let left = doc.left();
    let width = doc.content_width();
    let bottom = doc.bottom();
    let mut placed = vec![false; w.tiles.len()];
    for (k, pair) in o.steps.chunks(2).enumerate() {
        let heading = format!("Assembly, step by step ({} of {})", k + 1, n.div_ceil(2));
        let (c, y0) = doc.page(&heading);
        let block = (bottom - y0) / 2.0;
        for (j, s) in pair.iter().enumerate() {
            let number = 2 * k + j + 1;
            let y = y0 + j as f64 * block;
            step_block(
                c,
                w,
                &render,
                s,
                &placed,
                [left, y, width, block],
                (number, n),
                kit.magnets.is_some(),
            );
            for m in &s.moves {
                placed[m.tile] = true;
            }
        }
    }
}

/// One step in the rectangle `r` (x, y, width, height).
#[allow(clippy::too_many_arguments)]
fn step_block(
    c: &mut Canvas,
    w: &Weave,
    render: &Render,
    s: &Step,
    placed: &[bool],
    r: [f64; 4],
    (number, n): (usize, usize),
    magnets: bool,
) {
    let [left, y, width, block] = r;
    let cyl = w.spec.layout == LayoutKind::Cylinder;
    let which = match (s.layer, cyl) {
        (Layer::Under, false) => "the tiles that lie under",
        (Layer::Over, false) => "the tiles that lie over",
        (Layer::Under, true) => "the inside (under) tiles",
        (Layer::Over, true) => "the outside (over) tiles",
    };
    bold(
        c,
        DVec2::new(left, y + 4.0),
        BODY_MM * 1.1,
        &format!(
            "Step {number} of {n}: {} {}, {which}",
            o_group(cyl),
            s.group
        ),
    );
    let pic_w = width * 0.5;
    let mut new = vec![false; w.tiles.len()];
    for m in &s.moves {
        new[m.tile] = true;
    }
    let frame = step_frame(render, w, s, [left, y + 8.0, pic_w, block - 14.0]);
    render.draw(c, &frame, &|i| {
        if new[i] {
            Some(Paint::thread(w.tiles[i].thread.name()))
        } else if placed[i] {
            Some(Paint::solid(BUILT_RGB))
        } else {
            None
        }
    });
    for m in &s.moves {
        let tail = motion_arrow(c, &frame, w, m.tile, m.direction);
        c.styled_text(
            tail + DVec2::new(0.0, -1.0),
            SMALL_MM * 0.9,
            Anchor::Middle,
            true,
            ARROW_RGB,
            &w.types[w.tiles[m.tile].type_index].label,
        );
    }
    let x = left + pic_w + 4.0;
    let tw = width - pic_w - 4.0;
    let mut ty = y + 12.0;
    ty = bold_paragraph(c, DVec2::new(x, ty), tw, &format!("Motion: {}.", s.motion));
    ty += 1.0;
    ty = bold_paragraph(
        c,
        DVec2::new(x, ty),
        tw,
        &format!("Parts of this step: {}", parts_count(w, s)),
    );
    ty += 1.0;
    let built = placed.iter().filter(|p| **p).count();
    ty = c.paragraph(
        DVec2::new(x, ty),
        SMALL_MM,
        tw,
        &format!(
            "Grey: the {built} tiles already in place. In colour: the {} tiles of this step, \
             each with an arrow showing its motion and its type letter. Every tile goes in by \
             that one straight motion and touches no placed tile on its way.",
            s.moves.len()
        ),
    ) + 1.0;
    let lines = part_lines(w, s, magnets);
    let limit = y + block - 4.0 * SMALL_MM;
    let glyph_mm = 4.0;
    for (k, line) in lines.iter().enumerate() {
        if ty > limit {
            c.text(
                DVec2::new(x, ty),
                SMALL_MM,
                Anchor::Start,
                &format!(
                    "... and {} more groups of tiles: see the pattern map",
                    lines.len() - k
                ),
            );
            break;
        }
        let t = &w.tiles[line.tiles[0]];
        let (dir, up) = glyph(t, w.spec.layout);
        draw_glyph(
            c,
            DVec2::new(x + glyph_mm / 2.0, ty - SMALL_MM * 0.35),
            dir,
            up,
            glyph_mm * 0.9,
            [0.0; 3],
        );
        ty = c.paragraph(
            DVec2::new(x + glyph_mm + 1.5, ty),
            SMALL_MM,
            tw - glyph_mm - 1.5,
            &line.text,
        ) + 0.8;
    }
}

fn o_group(cyl: bool) -> &'static str {
    if cyl { "ring" } else { "row" }
}

fn bold_paragraph(c: &mut Canvas, at: DVec2, width: f64, text: &str) -> f64 {
    let mut y = at.y;
    for line in crate::render::canvas::wrap(text, SMALL_MM * 1.1, width) {
        bold(c, DVec2::new(at.x, y), SMALL_MM * 1.1, &line);
        y += SMALL_MM * 1.1 * 1.35;
    }
    y
}
