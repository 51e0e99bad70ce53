//! The magnet guide: how many magnets and of what size, where the pockets of each tile type
//! are (drawn on the folded tile from two sides, each pocket a circle of the magnet's diameter
//! with the pole that faces out: the letter printed beside the pocket on the net), how to find
//! a magnet's pole with a test magnet, and the safety note.
//!
//! Everything comes from [`super::MagnetInfo`], which is made from the same proven plan as
//! `magnets.json`, so the PDF and the file cannot disagree.

use super::page::{BODY_MM, Doc, SMALL_MM, bold};
use super::{Kit, KitPocket, MagnetInfo};
use crate::render::canvas::{Anchor, Canvas, Pen};
use crate::render::paint::{MESH_RGB, Paint};
use crate::render::shapes::circle;
use crate::render::{Render, Scene, View};
use crate::weave::Weave;
use glam::{DVec2, DVec3};

/// Height of one type's block of pictures (mm).
const BLOCK_MM: f64 = 56.0;
/// A pocket is drawn when the surface seen at its centre is within this of it (mm, depth
/// along the view): the pocket's own face, not one in front of it.
const SEEN_MM: f64 = 1e-3;
/// Colour of the N pockets and their letters.
const NORTH_RGB: [f64; 3] = [0.75, 0.05, 0.05];
/// Colour of the S pockets.
const SOUTH_RGB: [f64; 3] = [0.05, 0.25, 0.75];

/// The pole that faces out, as printed: "N" or "S".
pub fn pole(p: &KitPocket) -> &'static str {
    if p.north_out { "N" } else { "S" }
}

/// Draws the folded type `t` seen from `view` in `rect` with its pockets; returns how many
/// pockets it shows.
fn draw_type(
    c: &mut Canvas,
    w: &Weave,
    m: &MagnetInfo,
    t: usize,
    view: View,
    rect: [f64; 4],
) -> usize {
    let ty = &w.types[t];
    let scene = Scene::from_mesh(&ty.mesh, &ty.label, Paint::solid(MESH_RGB));
    let r = Render::new(&scene, view);
    let frame = r.fit(rect, 1.5);
    r.draw(c, &frame, &|_| Some(Paint::solid(MESH_RGB)));
    let radius = m.diameter_mm / 2.0;
    let mut shown = 0;
    for p in m.pockets.iter().filter(|p| p.type_index == t) {
        let seen = r
            .depth_at(view.project(p.centre))
            .is_some_and(|d| (d - view.depth(p.centre)).abs() <= SEEN_MM);
        if !seen {
            continue;
        }
        shown += 1;
        let u = p.normal.any_orthonormal_vector();
        let v = p.normal.cross(u);
        let rim: Vec<DVec2> = circle(DVec2::ZERO, radius)
            .into_iter()
            .map(|q| frame.map(p.centre + u * q.x + v * q.y))
            .collect();
        let colour = if p.north_out { NORTH_RGB } else { SOUTH_RGB };
        c.polygon(rim, Some([1.0; 3]), Some(Pen::solid(colour, 0.3)));
        let at = frame.map(p.centre);
        let size = (radius * frame.scale * 1.1).clamp(1.6, 3.0);
        c.styled_text(
            at + DVec2::new(0.0, size * 0.36),
            size,
            Anchor::Middle,
            true,
            colour,
            pole(p),
        );
    }
    shown
}

/// Adds the magnet pages.
pub fn magnet_pages(doc: &mut Doc, kit: &Kit, w: &Weave) {
    let left = doc.left();
    let width = doc.content_width();
    let bottom = doc.bottom();
    let (c, mut y) = doc.page("Magnets");
    let Some(m) = &kit.magnets else {
        c.paragraph(
            DVec2::new(left, y),
            BODY_MM,
            width,
            "No magnets: this kit was made without magnets (magnets = false in the job, or \
             --no-magnets), so no pocket is marked on the nets and no magnets.json was \
             written. The tiles hold by their interlocking shape alone; handle the finished \
             object gently.",
        );
        return;
    };
    let intro = format!(
        "This object uses {} neodymium disc magnets of {} mm diameter and {} mm height, in \
         pairs on the faces where tiles of one thread touch; {} pairs of magnets touch in the \
         finished object, every one N against S (checked by computation, the same data as \
         magnets.json). Glue each magnet into its pocket before you close the tile, its outer \
         face flush with the tile face{}.",
        m.count,
        m.diameter_mm,
        m.height_mm,
        m.contacts,
        if m.recess_mm > 0.0 {
            format!(" or {} mm behind it", m.recess_mm)
        } else {
            String::new()
        }
    );
    y = c.paragraph(DVec2::new(left, y), BODY_MM * 0.9, width, &intro) + 2.0;
    y = c.paragraph(
        DVec2::new(left, y),
        SMALL_MM,
        width,
        "Below, each tile type folded, from the front and from behind. Each circle is a \
         pocket, the size of the magnet; the letter in it is the pole that must face OUT of \
         the tile (towards the neighbour it will touch), the same letter as printed beside the \
         pocket's circle on the net.",
    ) + 3.0;
    let mut c = c;
    let views = [
        (View::iso(), "from the front"),
        (
            View::new(DVec3::new(-1.0, 1.0, -0.8)).expect("valid"),
            "from behind and below",
        ),
    ];
    for (t, ty) in w.types.iter().enumerate() {
        if y + BLOCK_MM > bottom {
            let (c2, y2) = doc.page("Magnets (continued)");
            c = c2;
            y = y2;
        }
        let pockets: Vec<&KitPocket> = m.pockets.iter().filter(|p| p.type_index == t).collect();
        let north = pockets.iter().filter(|p| p.north_out).count();
        bold(
            c,
            DVec2::new(left, y),
            BODY_MM,
            &format!(
                "Tile {}: {} pockets, {} with N out and {} with S out, in every one of its {} \
                 copies",
                ty.label,
                pockets.len(),
                north,
                pockets.len() - north,
                ty.count
            ),
        );
        let pic_w = width * 0.3;
        for (k, (view, name)) in views.iter().enumerate() {
            let x = left + k as f64 * (pic_w + 4.0);
            draw_type(c, w, m, t, *view, [x, y + 2.0, pic_w, BLOCK_MM - 13.0]);
            c.text(
                DVec2::new(x + pic_w / 2.0, y + BLOCK_MM - 8.0),
                SMALL_MM,
                Anchor::Middle,
                name,
            );
        }
        let x = left + 2.0 * (pic_w + 4.0);
        c.paragraph(
            DVec2::new(x, y + 6.0),
            SMALL_MM,
            width - (x - left),
            &format!(
                "The pockets sit on the faces of tile {} that touch the next tile of its \
                 thread: a pair on each such face, one above the other across the tile's \
                 thickness, one N out and one S out; the face opposite carries the swapped \
                 pair. Red circle: N faces out. Blue circle: S faces out.",
                ty.label
            ),
        );
        y += BLOCK_MM;
    }
    let sections = [
        (
            "Find the poles with a test magnet",
            "Take one spare magnet as the test magnet. Hold it near a compass: the face that \
             pulls the needle's north-pointing end is its S pole; mark the other face N with a \
             marker. Before gluing each magnet, bring the test magnet's N face close to it: \
             the face of the new magnet that is pulled towards it is S, the face pushed away \
             is N. Glue it with the letter of its pocket facing out, and check again once the \
             glue is set. Two finished tiles of one thread must pull together where they \
             meet; if they push apart, a magnet is the wrong way round.",
        ),
        (
            "Safety",
            "Small strong magnets are dangerous if swallowed: two magnets swallowed can attract \
             through the intestine walls. Keep magnets and unfinished tiles away from children \
             and pets; the magnets must stay enclosed in the finished tiles. Keep magnets away \
             from pacemakers, cards and screens; they pinch fingers when they snap together.",
        ),
    ];
    let need = 70.0;
    if y + need > bottom {
        let (c2, y2) = doc.page("Magnets (continued)");
        c = c2;
        y = y2;
    }
    for (title, body) in sections {
        bold(c, DVec2::new(left, y), BODY_MM, title);
        y += BODY_MM * 1.5;
        y = c.paragraph(DVec2::new(left, y), BODY_MM * 0.9, width, body) + 4.0;
    }
}
