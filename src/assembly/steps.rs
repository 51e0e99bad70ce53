//! Step-by-step assembly: one step per row of a slab (per ring of a cylinder), two steps to a
//! page. Each step pictures what is already built in grey and the tiles it adds in their
//! thread's colour with an arrow along their sliding direction, and lists the parts: how many
//! of each type, which lie under and which over, how each is turned.
//!
//! Order and motion: within a cell the tile that lies under (inside, on a cylinder) goes in
//! before the one over it, and every tile reaches its place by one straight motion along the
//! direction in which the interface between the two tiles of a cell is a function (tile.md):
//! straight down (-z) onto a slab, towards the axis on a cylinder. Cells of one row occupy
//! disjoint columns of space along that direction, so no tile passes through a placed one;
//! the magnets helper's sweep test (src/assembly/order.rs) checks this by sweeping.

use super::Kit;
use super::page::{BODY_MM, Doc, SMALL_MM};
use super::turn::describe;
use crate::render::bsp::Frame;
use crate::render::canvas::{Anchor, Canvas, Pen};
use crate::render::load::weave_scene;
use crate::render::paint::{BUILT_RGB, Paint};
use crate::render::shapes::arrow_head;
use crate::render::{Render, View};
use crate::weave::{LayoutKind, Placed, Weave};
use glam::{DVec2, DVec3};
use std::collections::BTreeMap;

/// One assembly step: the tiles it adds (indices into `Weave::tiles`), under ones first.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// "row 3" or "ring 2 (column 2)".
    pub name: String,
    /// Tiles added, in order.
    pub tiles: Vec<usize>,
}

/// The steps of a weave: rows of a slab or height field, rings (columns) of a cylinder; in
/// each, the tiles that lie under before those over them, then by column / row.
pub fn steps(w: &Weave) -> Vec<Step> {
    let cyl = w.spec.layout == LayoutKind::Cylinder;
    let groups = if cyl { w.spec.cols } else { w.spec.rows };
    (0..groups)
        .map(|g| {
            let mut tiles: Vec<usize> = (0..w.tiles.len())
                .filter(|&i| {
                    let t = &w.tiles[i];
                    (if cyl { t.col } else { t.row }) == g
                })
                .collect();
            tiles.sort_by_key(|&i| {
                let t = &w.tiles[i];
                (t.over, if cyl { t.row } else { t.col }, t.thread)
            });
            Step {
                name: if cyl {
                    format!("ring {g} (column {g}, warp {g})")
                } else {
                    format!("row {g} (weft {g})")
                },
                tiles,
            }
        })
        .collect()
}

/// The unit direction a tile moves along into its place.
pub fn slide_direction(w: &Weave, t: &Placed) -> DVec3 {
    match w.spec.layout {
        LayoutKind::Cylinder => {
            let c = centre(t);
            -DVec3::new(0.0, c.y, c.z)
                .try_normalize()
                .unwrap_or(DVec3::Z)
        }
        _ => -DVec3::Z,
    }
}

fn centre(t: &Placed) -> DVec3 {
    let n = t.mesh.positions.len().max(1) as f64;
    t.mesh.positions.iter().copied().sum::<DVec3>() / n
}

/// The view of the step pictures.
pub fn step_view(w: &Weave) -> View {
    match w.spec.layout {
        LayoutKind::Cylinder => View::new(DVec3::new(0.55, -1.0, 0.75)).expect("valid"),
        _ => View::new(DVec3::new(0.8, -1.0, 1.1)).expect("valid"),
    }
}

/// Draws the sliding arrow of a new tile.
fn slide_arrow(c: &mut Canvas, frame: &Frame, w: &Weave, t: &Placed) {
    let d = slide_direction(w, t);
    let len = w.cell_mm
        * if w.spec.layout == LayoutKind::Cylinder {
            0.5
        } else {
            0.9
        };
    let tip = centre(t) - d * (w.cell_mm * 0.55);
    let tail = tip - d * len;
    let (a, b) = (frame.map(tail), frame.map(tip));
    let colour = [0.05, 0.05, 0.05];
    c.line(vec![a, b], Pen::solid(colour, 0.35));
    c.polygon(arrow_head(b, a, 2.2), Some(colour), None);
}

/// What a step adds, summarised: per (type, thread, over, turn) the columns or rows.
fn summary(w: &Weave, s: &Step) -> Vec<String> {
    let cyl = w.spec.layout == LayoutKind::Cylinder;
    let mut groups: BTreeMap<(bool, String, &str, String), Vec<usize>> = BTreeMap::new();
    for &i in &s.tiles {
        let t = &w.tiles[i];
        // Cylinder types are defined in their cell's frame: each sits in its cell as on its
        // folding page, its top (+z) away from the axis; the turn around the ring is the cell's.
        let turn = if cyl {
            "its top (up on the folding page) facing away from the axis".to_string()
        } else {
            describe(&t.transform)
        };
        let key = (
            t.over,
            w.types[t.type_index].label.clone(),
            t.thread.name(),
            turn,
        );
        groups
            .entry(key)
            .or_default()
            .push(if cyl { t.row } else { t.col });
    }
    let (down, under, over) = if cyl {
        ("towards the axis", "inside (under)", "outside (over)")
    } else {
        ("straight down", "under", "over")
    };
    let mut out = Vec::new();
    for ((is_over, label, thread, turn), at) in groups {
        let at: Vec<String> = at.iter().map(|v| v.to_string()).collect();
        out.push(format!(
            "{} x {label}, {thread} {}, {turn}; slide it {down} into {} {}",
            at.len(),
            if is_over { over } else { under },
            if cyl { "rows" } else { "columns" },
            at.join(", ")
        ));
    }
    out
}

/// Adds the step pages (two steps per page).
pub fn step_pages(doc: &mut Doc, _kit: &Kit, w: &Weave) {
    let scene = weave_scene(w);
    let view = step_view(w);
    let render = Render::new(&scene, view);
    let all = steps(w);
    let n = all.len();
    let left = doc.left();
    let width = doc.content_width();
    let bottom = doc.bottom();
    let mut placed = vec![false; w.tiles.len()];
    for (k, pair) in all.chunks(2).enumerate() {
        let heading = format!("Assembly, step by step ({} of {})", k + 1, n.div_ceil(2));
        let (c, y0) = doc.page(&heading);
        let block = (bottom - y0) / 2.0;
        for (j, s) in pair.iter().enumerate() {
            let number = 2 * k + j + 1;
            let y = y0 + j as f64 * block;
            let pic_w = width * 0.56;
            let mut new = vec![false; w.tiles.len()];
            for &i in &s.tiles {
                new[i] = true;
            }
            let frame = render.fit([left, y + 8.0, pic_w, block - 14.0], 2.0);
            render.draw(c, &frame, &|i| {
                if new[i] {
                    Some(scene.objects[i].paint)
                } else if placed[i] {
                    Some(Paint::solid(BUILT_RGB))
                } else {
                    None
                }
            });
            for &i in &s.tiles {
                slide_arrow(c, &frame, w, &w.tiles[i]);
            }
            c.styled_text(
                DVec2::new(left, y + 4.0),
                BODY_MM * 1.1,
                Anchor::Start,
                true,
                [0.0; 3],
                &format!("Step {number} of {n}: {}", s.name),
            );
            let x = left + pic_w + 4.0;
            let tw = width - pic_w - 4.0;
            let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
            for &i in &s.tiles {
                *counts
                    .entry(w.types[w.tiles[i].type_index].label.as_str())
                    .or_default() += 1;
            }
            let parts: Vec<String> = counts
                .iter()
                .map(|(l, c)| format!("{c} x tile {l}"))
                .collect();
            let built = placed.iter().filter(|p| **p).count();
            let mut ty = y + 12.0;
            c.styled_text(
                DVec2::new(x, ty),
                BODY_MM * 0.9,
                Anchor::Start,
                true,
                [0.0; 3],
                &format!("Parts: {}", parts.join(", ")),
            );
            ty += BODY_MM * 1.4;
            ty = c.paragraph(
                DVec2::new(x, ty),
                SMALL_MM,
                tw,
                &format!(
                    "Grey: the {built} tiles already in place. In colour: the {} tiles of this \
                     step; the arrows show the way each one slides in. Put the tiles that lie \
                     under first, then those over them:",
                    s.tiles.len()
                ),
            ) + 1.0;
            let lines = summary(w, s);
            let limit = y + block - 4.0 * SMALL_MM;
            for (k, line) in lines.iter().enumerate() {
                if ty > limit {
                    c.text(
                        DVec2::new(x, ty),
                        SMALL_MM,
                        Anchor::Start,
                        &format!(
                            "... and {} more groups: see the pattern map",
                            lines.len() - k
                        ),
                    );
                    break;
                }
                c.text(DVec2::new(x, ty), SMALL_MM, Anchor::Start, "-");
                ty = c.paragraph(DVec2::new(x + 3.0, ty), SMALL_MM, tw - 3.0, line) + 0.8;
            }
            for &i in &s.tiles {
                placed[i] = true;
            }
        }
    }
}

/// Adds the magnet page.
pub fn magnet_page(doc: &mut Doc, kit: &Kit) {
    let left = doc.left();
    let width = doc.content_width();
    let (c, mut y) = doc.page("Magnets");
    let text = match &kit.magnets {
        Some(m) => format!(
            "This object uses {} disc magnets of {} mm diameter and {} mm height.",
            m.count, m.diameter_mm, m.height_mm
        ),
        None => "The magnet pockets of this kit are not computed yet: this version of \
                 wovenfold writes no magnets.json, so no pocket is marked on the nets. Build the \
                 object without magnets (the tiles interlock and hold by their shape), or add \
                 them by hand following the rule below."
            .to_string(),
    };
    y = c.paragraph(DVec2::new(left, y), BODY_MM, width, &text) + 3.0;
    for (title, body) in [
        (
            "The rule",
            "Neighbouring tiles along a thread meet in all four combinations of plain and \
             flipped. Put a pair of magnets on each connecting face, one above the other across \
             the thickness, with opposite poles facing out; the opposite face of the tile \
             carries the same pair with the poles swapped. Then every contact is N against S.",
        ),
        (
            "Check each magnet before gluing",
            "Mark one pole of a spare test magnet with a dot of paint: that is its N side. Hold \
             it over the magnet you are about to glue: if they attract, the face towards the \
             test magnet's mark is S. Glue it with the pole the pocket's mark asks for facing \
             out, and check again once the glue is set.",
        ),
        (
            "Safety",
            "Small strong magnets are dangerous if swallowed: two magnets swallowed can attract \
             through the intestine walls. Keep magnets and unfinished tiles away from children \
             and pets; the magnets must stay enclosed in the finished tiles. Keep magnets away \
             from pacemakers, cards and screens; they pinch fingers when they snap together.",
        ),
    ] {
        c.styled_text(
            DVec2::new(left, y),
            BODY_MM,
            Anchor::Start,
            true,
            [0.0; 3],
            title,
        );
        y += BODY_MM * 1.5;
        y = c.paragraph(DVec2::new(left, y), BODY_MM * 0.9, width, body) + 4.0;
    }
}
