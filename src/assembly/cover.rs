//! The cover: the finished object pictured, the job's parameters, the contents, the bill of
//! materials and the print-scale check.

use super::Kit;
use super::page::{BODY_MM, Doc, GREY, SMALL_MM, bold, swatch};
use crate::render::canvas::{Anchor, Canvas, Pen};
use crate::render::load::weave_scene;
use crate::render::paint::{MESH_RGB, Paint, WARP_RGB, WEFT_RGB};
use crate::render::{Render, Scene, View};
use glam::DVec2;

/// Length of the print-scale bar (mm).
pub const SCALE_BAR_MM: f64 = 50.0;
/// Side of the print-scale square (mm).
pub const SCALE_SQUARE_MM: f64 = 10.0;
/// Height of the cover picture (mm).
const PICTURE_MM: f64 = 95.0;

/// Sheet numbers as ranges: "1-3, 5".
pub fn ranges(v: &[usize]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < v.len() {
        let mut j = i;
        while j + 1 < v.len() && v[j + 1] == v[j] + 1 {
            j += 1;
        }
        out.push(if i == j {
            v[i].to_string()
        } else {
            format!("{}-{}", v[i], v[j])
        });
        i = j + 1;
    }
    out.join(", ")
}

/// Draws the print-scale check with its top-left corner at `at`; returns its height.
pub fn scale_check(c: &mut Canvas, at: DVec2) -> f64 {
    let pen = Pen::solid([0.0; 3], 0.25);
    let y = at.y + 4.0;
    bold(c, at, BODY_MM, "Print-scale check");
    // The bar with a tick every 10 mm.
    c.line(
        vec![
            DVec2::new(at.x, y + 4.0),
            DVec2::new(at.x + SCALE_BAR_MM, y + 4.0),
        ],
        pen,
    );
    for k in 0..=5 {
        let x = at.x + k as f64 * 10.0;
        let h = if k % 5 == 0 { 3.0 } else { 1.8 };
        c.line(
            vec![DVec2::new(x, y + 4.0 - h), DVec2::new(x, y + 4.0)],
            pen,
        );
    }
    c.text(
        DVec2::new(at.x + SCALE_BAR_MM / 2.0, y + 8.0),
        SMALL_MM,
        Anchor::Middle,
        "50 mm",
    );
    let sq = at.x + SCALE_BAR_MM + 10.0;
    c.rect([sq, y, SCALE_SQUARE_MM, SCALE_SQUARE_MM], None, Some(pen));
    c.text(
        DVec2::new(sq + SCALE_SQUARE_MM / 2.0, y + SCALE_SQUARE_MM + 4.0),
        SMALL_MM,
        Anchor::Middle,
        "10 x 10 mm",
    );
    c.paragraph(
        DVec2::new(sq + SCALE_SQUARE_MM + 8.0, y + 2.0),
        SMALL_MM,
        80.0,
        "Measure the bar and the square with a ruler. If they are not 50 mm and 10 mm, print \
         again at 100 % / actual size (no 'fit to page'); the cut sheets must be printed the \
         same way.",
    );
    SCALE_SQUARE_MM + 10.0
}

/// The finished object drawn in `rect`.
fn picture(c: &mut Canvas, kit: &Kit, rect: [f64; 4]) {
    let scene = match (kit.weave, kit.types.first()) {
        (Some(w), _) => weave_scene(w),
        (None, Some(t)) => Scene::from_mesh(t.mesh, &t.label, Paint::solid(MESH_RGB)),
        (None, None) => return,
    };
    let r = Render::new(&scene, View::iso());
    let frame = r.fit(rect, 2.0);
    r.draw(c, &frame, &|i| Some(scene.objects[i].paint));
}

/// Magnets per tile in words: "4" when every type has as many, "2 to 4" otherwise.
fn per_tile(m: &super::MagnetInfo, w: Option<&crate::weave::Weave>) -> String {
    let Some(w) = w else {
        return m.count.to_string();
    };
    let per: Vec<usize> = (0..w.types.len())
        .map(|t| m.pockets.iter().filter(|p| p.type_index == t).count())
        .collect();
    let lo = per.iter().copied().min().unwrap_or(0);
    let hi = per.iter().copied().max().unwrap_or(0);
    if lo == hi {
        lo.to_string()
    } else {
        format!("{lo} to {hi}")
    }
}

/// Adds the cover page (`contents`: section name, first and last page).
pub fn cover(doc: &mut Doc, kit: &Kit, contents: &[(String, usize, usize)]) {
    let heading = match kit.weave {
        Some(w) => format!("Assembly instructions: {}", super::layout_name(w)),
        None => "Folding guide: one woven tile".to_string(),
    };
    let left = doc.left();
    let width = doc.content_width();
    let bottom = doc.bottom();
    let (c, mut y) = doc.page(&heading);
    picture(c, kit, [left, y, width, PICTURE_MM]);
    y += PICTURE_MM + 4.0;
    if kit.weave.is_some() {
        let mut x = left;
        for (rgb, name) in [
            (WARP_RGB, "warp tiles (run along y)"),
            (WEFT_RGB, "weft tiles (run along x)"),
        ] {
            swatch(c, DVec2::new(x, y), [4.0, 3.0], rgb, name);
            x += 55.0;
        }
        y += 6.0;
    }
    // Parameters and contents side by side.
    let col2 = left + width * 0.55;
    let top = y;
    bold(c, DVec2::new(left, y), BODY_MM, "Job");
    y += BODY_MM * 1.5;
    for line in std::iter::once(&kit.job).chain(kit.params_lines.iter()) {
        y = c.paragraph(DVec2::new(left, y), SMALL_MM, width * 0.52, line);
    }
    let mut y2 = top;
    bold(c, DVec2::new(col2, y2), BODY_MM, "Contents");
    y2 += BODY_MM * 1.5;
    for (name, a, b) in contents {
        let pages = if a == b {
            format!("page {a}")
        } else {
            format!("pages {a}-{b}")
        };
        c.text(DVec2::new(col2, y2), SMALL_MM, Anchor::Start, name);
        c.text(DVec2::new(left + width, y2), SMALL_MM, Anchor::End, &pages);
        y2 += SMALL_MM * 1.5;
    }
    y = y.max(y2) + 4.0;
    // Bill of materials.
    bold(c, DVec2::new(left, y), BODY_MM, "Bill of materials");
    y += BODY_MM * 1.6;
    let cols = [left, left + 22.0, left + 42.0, left + 92.0];
    for (x, h) in cols.iter().zip([
        "tile type",
        "count",
        "labels on the parts",
        "cut from sheets",
    ]) {
        c.styled_text(DVec2::new(*x, y), SMALL_MM, Anchor::Start, true, GREY, h);
    }
    y += SMALL_MM * 1.5;
    let mut seams = 0usize;
    for t in &kit.types {
        let labels = if t.count > 1 {
            format!("{0} #1 ... #{1}", t.part_name(), t.count)
        } else {
            format!("{} #1", t.part_name())
        };
        let sheets = if t.sheets.is_empty() {
            "-".to_string()
        } else {
            ranges(&t.sheets)
        };
        let mirror = t
            .mirror_of
            .as_ref()
            .map(|m| format!(" (mirror image of {m})"))
            .unwrap_or_default();
        for (x, v) in cols.iter().zip([
            format!("{}{mirror}", t.label),
            t.count.to_string(),
            labels,
            sheets,
        ]) {
            c.text(DVec2::new(*x, y), SMALL_MM, Anchor::Start, &v);
        }
        y += SMALL_MM * 1.5;
        seams += t.count * t.net.seams_or_numbered().len();
    }
    let magnets = match (&kit.magnets, kit.weave) {
        (Some(m), _) => format!(
            "magnets: {} neodymium disc magnets {} x {} mm (diameter x height), {} per tile \
             (pockets: see the magnet page); glue them with a drop of two-part epoxy or \
             gel superglue each",
            m.count,
            m.diameter_mm,
            m.height_mm,
            per_tile(m, kit.weave)
        ),
        (None, Some(_)) => "magnets: none; this kit was made without magnets (magnets = false \
             or --no-magnets): the tiles hold by their interlocking shape alone"
            .to_string(),
        (None, None) => "magnets: none".to_string(),
    };
    for line in [
        magnets,
        format!(
            "glue: a glue stick or PVA (white glue) for {seams} seams in all; a bone folder \
             or a blunt knife to crease the folds; material: {}",
            kit.material
        ),
    ] {
        y = c.paragraph(DVec2::new(left, y), SMALL_MM, width, &line);
    }
    let check_h = SCALE_SQUARE_MM + 14.0;
    let at = DVec2::new(left, (y + 6.0).max(bottom - check_h));
    scale_check(c, at);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sheet_ranges_read_well() {
        assert_eq!(ranges(&[1, 2, 3, 5, 7, 8]), "1-3, 5, 7-8");
        assert_eq!(ranges(&[]), "");
    }
}
