//! The folding page of one tile type: the net (as on the cut sheets: seam numbers, mountain
//! and valley folds, tabs) beside the folded tile seen from two sides with the same seam
//! numbers on its edges, and the fold order in words.

use super::page::{BODY_MM, Doc, GREY, SMALL_MM, bold, swatch};
use super::{Kit, KitType};
use crate::net::{FoldKind, Net};
use crate::render::canvas::{Anchor, Canvas, Pen};
use crate::render::paint::{MESH_RGB, Paint};
use crate::render::picture::ratio;
use crate::render::{Render, Scene, View};
use crate::sheets::compose::{LabelMode, PRINT_DASH_MM, PRINT_GAP_MM, place_labels, seam_labels};
use crate::sheets::pdf::DOT_MM;
use glam::{DVec2, DVec3};

/// Mountain folds: red, dash-dot, the pattern of the printed cut sheets.
pub const MOUNTAIN: Pen = Pen {
    colour: [0.80, 0.10, 0.10],
    width_mm: 0.35,
    dash_mm: Some([PRINT_DASH_MM, PRINT_GAP_MM]),
    dot_mm: Some(DOT_MM),
};
/// Valley folds: blue, dashed, the pattern of the printed cut sheets.
pub const VALLEY: Pen = Pen {
    colour: [0.10, 0.30, 0.85],
    width_mm: 0.35,
    dash_mm: Some([PRINT_DASH_MM, PRINT_GAP_MM]),
    dot_mm: None,
};
/// Face fill of the net drawing.
const FACE_RGB: [f64; 3] = [0.97, 0.95, 0.90];
/// Tab fill.
const TAB_RGB: [f64; 3] = [0.85, 0.85, 0.85];
/// Seam numbers' colour.
const SEAM_RGB: [f64; 3] = [0.55, 0.0, 0.45];

/// The 3D edge (endpoints, mm) of every seam of a net, by seam number, from the mesh the net
/// refers to: a cut's endpoints are the face's polygon corners `k`, `k + 1`, which are the
/// mesh face's vertices `k`, `k + 1`.
pub fn seam_edges(mesh: &crate::mesh::Mesh, net: &Net) -> Vec<(usize, DVec3, DVec3)> {
    let mut out: Vec<(usize, DVec3, DVec3)> = Vec::new();
    for cut in &net.cuts {
        if out.iter().any(|s| s.0 == cut.label) {
            continue;
        }
        let Some(face) = net
            .pieces
            .get(cut.piece)
            .and_then(|p| p.faces.iter().find(|f| f.face == cut.face))
        else {
            continue;
        };
        let Some(mesh_face) = mesh.faces.get(cut.face) else {
            continue;
        };
        let nearest = |q: DVec2| {
            (0..face.polygon.len())
                .min_by(|&i, &j| {
                    face.polygon[i]
                        .distance(q)
                        .total_cmp(&face.polygon[j].distance(q))
                })
                .unwrap_or(0)
        };
        let (i, j) = (nearest(cut.a), nearest(cut.b));
        if let (Some(&va), Some(&vb)) = (mesh_face.get(i), mesh_face.get(j)) {
            out.push((cut.label, mesh.positions[va], mesh.positions[vb]));
        }
    }
    out.sort_by_key(|s| s.0);
    out
}

/// Draws the net in `rect` (never above true size); returns the scale used.
pub fn draw_net(c: &mut Canvas, net: &Net, rect: [f64; 4]) -> f64 {
    let Some((lo, hi)) = net.bounds() else {
        return 1.0;
    };
    let size = (hi - lo).max(DVec2::splat(1e-9));
    let s = (rect[2] / size.x).min(rect[3] / size.y).min(1.0);
    let off = DVec2::new(
        rect[0] + (rect[2] - size.x * s) / 2.0,
        rect[1] + (rect[3] - size.y * s) / 2.0,
    );
    let map = |p: DVec2| DVec2::new(off.x + (p.x - lo.x) * s, off.y + (hi.y - p.y) * s);
    let thin = Pen::solid([0.0; 3], 0.3);
    // Faces first, then tabs: on a net whose pieces were rejoined ([`rejoin_pieces`]) the tab
    // of a split seam lies over the face it is glued under, and shows there.
    for f in net.pieces.iter().flat_map(|p| &p.faces) {
        c.polygon(
            f.polygon.iter().map(|&q| map(q)).collect(),
            Some(FACE_RGB),
            None,
        );
    }
    for t in net.pieces.iter().flat_map(|p| &p.tabs) {
        c.polygon(
            t.polygon.iter().map(|&q| map(q)).collect(),
            Some(TAB_RGB),
            Some(thin),
        );
    }
    for cut in &net.cuts {
        c.line(vec![map(cut.a), map(cut.b)], thin);
    }
    for f in &net.folds {
        let pen = match f.kind {
            FoldKind::Mountain => MOUNTAIN,
            FoldKind::Valley => VALLEY,
        };
        c.line(vec![map(f.a), map(f.b)], pen);
    }
    // The numbers are placed by the cut sheets' label placer, in net millimetres: on their
    // edge, inside their face, one character height from each other (smaller or with a leader
    // when crowded), so that no two numbers read as one at this reduced scale either.
    let size_mm = (2.2 * s.sqrt()).clamp(1.8, 2.6);
    let placed = place_labels(net, seam_labels(net), size_mm / s, LabelMode::Faces, &[]);
    for l in &placed.labels {
        if let Some([a, b]) = l.leader {
            c.line(vec![map(a), map(b)], Pen::solid(SEAM_RGB, 0.15));
        }
        let page_mm = l.size_mm * s;
        let q = map(l.centre) + DVec2::new(0.0, page_mm * 0.35);
        c.styled_text(q, page_mm, Anchor::Middle, true, SEAM_RGB, &l.text);
    }
    s
}

/// A seam number as printed on the cut sheets ("6.", "9.", "16.", ...: a trailing dot on the
/// numbers that read as another number upside down, [`crate::net::match_text`]).
pub fn seam_text(n: usize) -> String {
    crate::net::match_text(n)
}

/// The pieces of `drawn` (a net split to fit the sheet, its pieces laid out apart) moved back
/// to where their faces lie in `unfolded` (the same net before the split), so the folding
/// page shows the net as one whole with the split seams as cuts between its pieces. Each
/// piece moves rigidly (a rotation and a translation fitted to the first two corners of its
/// first face); a piece whose faces do not all land on their places within 1e-6 mm, or any
/// face missing from `unfolded`, leaves `drawn` as it is.
pub fn rejoin_pieces(drawn: &Net, unfolded: &Net) -> Net {
    /// How far a moved corner may land from its place (mm): far below any drawn detail.
    const REJOIN_TOL_MM: f64 = 1e-6;
    let place = |face: usize| {
        unfolded
            .pieces
            .iter()
            .flat_map(|p| p.faces.iter())
            .find(|f| f.face == face)
            .map(|f| f.polygon.clone())
    };
    let mut out = drawn.clone();
    let mut moves = Vec::new();
    for p in &drawn.pieces {
        let Some(f) = p.faces.first() else {
            moves.push(None);
            continue;
        };
        let Some(q) = place(f.face) else {
            return drawn.clone();
        };
        if f.polygon.len() < 2 || q.len() != f.polygon.len() {
            return drawn.clone();
        }
        let (a, b) = (f.polygon[1] - f.polygon[0], q[1] - q[0]);
        if a.length() < 1e-9 || b.length() < 1e-9 {
            return drawn.clone();
        }
        let rot = b.normalize().rotate(DVec2::new(a.x, -a.y).normalize());
        let (p0, q0) = (f.polygon[0], q[0]);
        let m = move |v: DVec2| q0 + rot.rotate(v - p0);
        for g in &p.faces {
            let Some(target) = place(g.face) else {
                return drawn.clone();
            };
            let ok = target.len() == g.polygon.len()
                && g.polygon
                    .iter()
                    .zip(&target)
                    .all(|(&v, &w)| m(v).distance(w) <= REJOIN_TOL_MM);
            if !ok {
                return drawn.clone();
            }
        }
        moves.push(Some(m));
    }
    for (p, m) in out.pieces.iter_mut().zip(&moves) {
        let Some(m) = m else { continue };
        for f in &mut p.faces {
            f.polygon.iter_mut().for_each(|v| *v = m(*v));
        }
        for t in &mut p.tabs {
            t.polygon.iter_mut().for_each(|v| *v = m(*v));
        }
    }
    for c in &mut out.cuts {
        if let Some(Some(m)) = moves.get(c.piece) {
            (c.a, c.b) = (m(c.a), m(c.b));
        }
    }
    for f in &mut out.folds {
        if let Some(Some(m)) = moves.get(f.piece) {
            (f.a, f.b) = (m(f.a), m(f.b));
        }
    }
    out
}

/// A list of seam numbers closing a sentence: one full stop, also after "19.".
fn list_end(items: &[String]) -> String {
    let s = items.join(", ");
    if s.ends_with('.') { s } else { format!("{s}.") }
}

/// A seam's number and its length (mm).
pub type SeamLength = (usize, f64);

/// The order to glue the seams of a net in, with each seam's length (mm, the whole run):
/// first the seams that join its pieces into one (a spanning tree of the pieces, taken from
/// the highest number down, see below; gluing them while everything is flat is always
/// possible), then every other seam, each list in number order; the last seam closes the tile.
pub fn glue_order(net: &Net) -> (Vec<SeamLength>, Vec<SeamLength>) {
    let mut group: Vec<usize> = (0..net.pieces.len()).collect();
    fn root(g: &mut [usize], mut i: usize) -> usize {
        while g[i] != i {
            g[i] = g[g[i]];
            i = g[i];
        }
        i
    }
    let (mut joins, mut rest) = (Vec::new(), Vec::new());
    let mut seams = net.seams_or_numbered().into_owned();
    // Highest numbers first: the seams a split for the sheet size cut are numbered after all
    // of the unfolder's, and gluing them back makes the net the unfolder laid out without
    // overlaps.
    seams.sort_by_key(|s| std::cmp::Reverse(s.number));
    for s in &seams {
        let entry = (s.number, s.length_mm(&net.cuts));
        let piece = |side: usize| {
            s.sides[side]
                .first()
                .and_then(|&i| net.cuts.get(i))
                .map(|c| c.piece)
                .filter(|&p| p < group.len())
        };
        if let (Some(p), Some(q)) = (piece(0), piece(1)) {
            let (rp, rq) = (root(&mut group, p), root(&mut group, q));
            if rp != rq {
                group[rp] = rq;
                joins.push(entry);
                continue;
            }
        }
        rest.push(entry);
    }
    joins.reverse();
    rest.reverse();
    (joins, rest)
}

/// The folded tile seen from `view` in `rect`, with the numbers of the seams it shows.
fn draw_folded(c: &mut Canvas, t: &KitType, view: View, rect: [f64; 4]) {
    let scene = Scene::from_mesh(t.mesh, &t.label, Paint::solid(MESH_RGB));
    let r = Render::new(&scene, view);
    let frame = r.fit(rect, 1.5);
    r.draw(c, &frame, &|_| Some(Paint::solid(MESH_RGB)));
    for (label, a, b) in seam_edges(t.mesh, t.net) {
        let m = 0.5 * (a + b);
        let q = view.project(m);
        // Shown when the edge's midpoint is the nearest surface there.
        let visible = r
            .depth_at(q)
            .is_none_or(|d| d <= view.depth(m) + 1e-6 * (1.0 + m.length()));
        if !visible {
            continue;
        }
        let p = frame.map(m);
        c.line(vec![frame.map(a), frame.map(b)], Pen::solid(SEAM_RGB, 0.5));
        c.polygon(
            crate::render::shapes::circle(p, 1.9),
            Some([1.0; 3]),
            Some(Pen::solid(SEAM_RGB, 0.25)),
        );
        c.styled_text(
            p + DVec2::new(0.0, 0.8),
            2.2,
            Anchor::Middle,
            true,
            SEAM_RGB,
            &seam_text(label),
        );
    }
}

/// Adds the folding page of type `t`.
pub fn fold_page(doc: &mut Doc, kit: &Kit, t: &KitType) {
    let left = doc.left();
    let width = doc.content_width();
    let copies = if t.count == 1 {
        "1 copy".to_string()
    } else {
        format!("{} copies", t.count)
    };
    let heading = if kit.weave.is_some() {
        format!("Folding tile {} ({copies})", t.label)
    } else {
        format!("Folding the tile ({copies})")
    };
    let (c, y0) = doc.page(&heading);
    let net_w = width * 0.58;
    let net_h = 125.0;
    let s = draw_net(c, t.net, [left, y0, net_w, net_h]);
    c.text(
        DVec2::new(left, y0 + net_h + 4.0),
        SMALL_MM,
        Anchor::Start,
        &format!("The net, printed side up, scale {}", ratio(s)),
    );
    let x1 = left + net_w + 4.0;
    let w1 = width - net_w - 4.0;
    let h1 = (net_h - 10.0) / 2.0;
    draw_folded(c, t, View::iso(), [x1, y0, w1, h1]);
    c.text(
        DVec2::new(x1 + w1 / 2.0, y0 + h1 + 3.0),
        SMALL_MM,
        Anchor::Middle,
        "folded, seen from the front",
    );
    let back = View::new(DVec3::new(-1.0, 1.0, -0.8)).expect("valid");
    draw_folded(c, t, back, [x1, y0 + h1 + 8.0, w1, h1]);
    c.text(
        DVec2::new(x1 + w1 / 2.0, y0 + 2.0 * h1 + 11.0),
        SMALL_MM,
        Anchor::Middle,
        "folded, seen from behind and below",
    );
    // Legend.
    let mut y = y0 + net_h + 10.0;
    let mut x = left;
    for (pen, name) in [
        (MOUNTAIN, "mountain fold: the crease points up, towards you"),
        (VALLEY, "valley fold: the crease points down, away from you"),
    ] {
        c.line(
            vec![DVec2::new(x, y - 1.0), DVec2::new(x + 9.0, y - 1.0)],
            pen,
        );
        c.text(DVec2::new(x + 11.0, y), SMALL_MM, Anchor::Start, name);
        x += width / 2.0;
    }
    y += 5.0;
    swatch(c, DVec2::new(left, y), [6.0, 3.2], TAB_RGB, "glue tab");
    c.styled_text(
        DVec2::new(left + width / 2.0 + 4.5, y),
        SMALL_MM,
        Anchor::Middle,
        true,
        SEAM_RGB,
        "7",
    );
    c.text(
        DVec2::new(left + width / 2.0 + 11.0, y),
        SMALL_MM,
        Anchor::Start,
        "seam number, printed on both edges that meet",
    );
    y += 8.0;
    // The fold order.
    let (joins, seams) = glue_order(t.net);
    let mountains = t
        .net
        .folds
        .iter()
        .filter(|f| f.kind == FoldKind::Mountain)
        .count();
    let valleys = t.net.folds.len() - mountains;
    let pieces = t.net.pieces.len();
    let sheets = if t.sheets.is_empty() {
        String::new()
    } else {
        format!(" (cut sheets {})", super::cover::ranges(&t.sheets))
    };
    let last = seams.last().map(|s| s.0).unwrap_or(0);
    let order: Vec<String> = seams.iter().map(|s| seam_text(s.0)).collect();
    let join_text: Vec<String> = joins.iter().map(|s| seam_text(s.0)).collect();
    let mut steps = vec![
        format!(
            "Cut out the parts labelled {} #1 to #{}{sheets}; each tile is {} piece{}.",
            t.part_name(),
            t.count.max(1),
            pieces,
            if pieces == 1 { "" } else { "s" }
        ),
        format!(
            "Crease every fold before gluing, printed side up: {mountains} mountain folds (red, \
             dash-dot as on the sheets) and {valleys} valley folds (blue, dashed). Fold each one \
             fully, then open it half way."
        ),
        if joins.is_empty() {
            format!(
                "Glue the seams in this order: {} Each tab sits on one side of a seam; put glue \
                 on the tab and press it under the edge that carries the same number, from inside.",
                list_end(&order)
            )
        } else {
            format!(
                "First join the {pieces} pieces flat, printed side up: glue seam{} {} (tab under \
                 the edge with the same number, from behind). Then glue the other seams in this \
                 order: {} Each tab sits on one side of a seam; put glue on the tab and press it \
                 under the edge that carries the same number, from inside.",
                if joins.len() == 1 { "" } else { "s" },
                join_text.join(", "),
                list_end(&order)
            )
        },
        format!(
            "Seam {} closes the tile: glue it last and hold it for a minute from outside.{}",
            seam_text(last),
            if kit.magnets.is_some() {
                " Glue the magnets into their pockets before closing (see the magnet page)."
            } else {
                ""
            }
        ),
    ];
    if let Some(m) = &t.mirror_of {
        steps.push(format!(
            "This type is the mirror image of type {m}: its net is the mirror image too; do not \
             mix the two piles."
        ));
    }
    bold(c, DVec2::new(left, y), BODY_MM, "Fold order");
    y += BODY_MM * 1.6;
    for (i, s) in steps.iter().enumerate() {
        bold(
            c,
            DVec2::new(left, y),
            BODY_MM * 0.9,
            &format!("{}.", i + 1),
        );
        y = c.paragraph(DVec2::new(left + 6.0, y), BODY_MM * 0.9, width - 6.0, s) + 1.0;
    }
    y += 2.0;
    let mut all = [joins, seams].concat();
    all.sort_by_key(|s| s.0);
    let lengths: Vec<String> = all
        .iter()
        .map(|(n, l)| format!("{}: {:.0} mm", seam_text(*n), l))
        .collect();
    c.styled_text(
        DVec2::new(left, y),
        SMALL_MM,
        Anchor::Start,
        true,
        GREY,
        "Seam lengths",
    );
    c.paragraph(
        DVec2::new(left + 24.0, y),
        SMALL_MM,
        width - 24.0,
        &lengths.join("   "),
    );
}
