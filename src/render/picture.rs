//! A stand-alone picture of a scene (the `render` command, docs and previews): the scene seen
//! from a view, fitted into a page of at most [`PICTURE_MM`] a side, with a caption and a
//! warp/weft legend; highlighted objects in colour, the others in grey.

use super::bsp::Render;
use super::canvas::{Anchor, Canvas, Pen};
use super::paint::{DIM_RGB, Paint, WARP_RGB, WEFT_RGB};
use super::scene::Scene;
use super::view::View;
use crate::params::ParamError;
use glam::DVec2;
use std::collections::BTreeSet;

/// Largest side of the drawing area of a picture (mm).
pub const PICTURE_MM: f64 = 160.0;
/// Margin around the drawing (mm).
const MARGIN_MM: f64 = 6.0;
/// Height of the caption band (mm).
const CAPTION_MM: f64 = 12.0;

/// What `--highlight` accepts, in words.
pub const HIGHLIGHT_ALLOWED: &str = "rows:LIST, cols:LIST (LIST of numbers and ranges, e.g. \
                                     0,2-3) or tiles:NAME,NAME (object names such as \
                                     tile-0-1-warp)";

/// Which objects are drawn in colour.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Highlight {
    /// Every object.
    All,
    /// The tiles of these grid rows.
    Rows(BTreeSet<usize>),
    /// The tiles of these grid columns.
    Cols(BTreeSet<usize>),
    /// These objects by name.
    Tiles(BTreeSet<String>),
}

fn numbers(list: &str, whole: &str) -> Result<BTreeSet<usize>, ParamError> {
    let bad = || ParamError::new("highlight", whole, HIGHLIGHT_ALLOWED);
    let mut out = BTreeSet::new();
    for part in list.split(',') {
        let part = part.trim();
        let (a, b) = match part.split_once('-') {
            Some((a, b)) => (a.trim(), b.trim()),
            None => (part, part),
        };
        let a: usize = a.parse().map_err(|_| bad())?;
        let b: usize = b.parse().map_err(|_| bad())?;
        if b < a || b - a > 1_000_000 {
            return Err(bad());
        }
        out.extend(a..=b);
    }
    Ok(out)
}

impl Highlight {
    /// Parses `rows:0,2-3`, `cols:1`, `tiles:tile-0-1-warp,tile-0-1-weft`.
    pub fn parse(s: &str) -> Result<Self, ParamError> {
        let bad = || ParamError::new("highlight", s, HIGHLIGHT_ALLOWED);
        let (kind, list) = s.split_once(':').ok_or_else(bad)?;
        match kind.trim() {
            "rows" | "row" => Ok(Self::Rows(numbers(list, s)?)),
            "cols" | "col" | "columns" => Ok(Self::Cols(numbers(list, s)?)),
            "tiles" | "tile" => {
                let names: BTreeSet<String> = list
                    .split(',')
                    .map(|n| n.trim().to_string())
                    .filter(|n| !n.is_empty())
                    .collect();
                if names.is_empty() {
                    return Err(bad());
                }
                Ok(Self::Tiles(names))
            }
            _ => Err(bad()),
        }
    }

    /// Checks that the highlight names something in the scene.
    pub fn check(&self, scene: &Scene, spec: &str) -> Result<(), ParamError> {
        let hit = (0..scene.objects.len()).any(|i| self.covers(scene, i));
        if hit || *self == Self::All {
            return Ok(());
        }
        let rows = scene
            .objects
            .iter()
            .filter_map(|o| o.cell.map(|c| c.0))
            .max();
        let cols = scene
            .objects
            .iter()
            .filter_map(|o| o.cell.map(|c| c.1))
            .max();
        let allowed = match (self, rows, cols) {
            (Self::Rows(_), Some(r), _) => format!("rows 0 to {r}"),
            (Self::Cols(_), _, Some(c)) => format!("columns 0 to {c}"),
            _ => format!(
                "object names of the scene (such as {})",
                scene.objects.first().map_or("none", |o| o.name.as_str())
            ),
        };
        Err(ParamError::new("highlight", spec, &allowed))
    }

    /// Whether object `i` is drawn in colour.
    pub fn covers(&self, scene: &Scene, i: usize) -> bool {
        let o = &scene.objects[i];
        match self {
            Self::All => true,
            Self::Rows(r) => o.cell.is_some_and(|c| r.contains(&c.0)),
            Self::Cols(k) => o.cell.is_some_and(|c| k.contains(&c.1)),
            Self::Tiles(n) => n.contains(&o.name),
        }
    }
}

/// The picture: the scene from `view`, highlighted objects in their paint and the others in
/// light grey, scaled to fit [`PICTURE_MM`] (never enlarged beyond true size x 4), a caption
/// line and the legend.
pub fn picture(scene: &Scene, view: View, highlight: &Highlight, caption: &str) -> Canvas {
    let render = Render::new(scene, view);
    let (lo, hi) = render.bounds;
    let size = (hi - lo).max(DVec2::splat(1e-9));
    let scale = (PICTURE_MM / size.x).min(PICTURE_MM / size.y).min(4.0);
    let draw = size * scale;
    let w = draw.x + 2.0 * MARGIN_MM;
    let h = draw.y + 2.0 * MARGIN_MM + CAPTION_MM;
    let mut c = Canvas::new(w.max(120.0), h, caption);
    let x0 = (c.width_mm - draw.x) / 2.0;
    let frame = render.fit([x0, MARGIN_MM, draw.x, draw.y], scale);
    render.draw(&mut c, &frame, &|i| {
        let p = scene.objects[i].paint;
        Some(if highlight.covers(scene, i) {
            p
        } else {
            Paint { fill: DIM_RGB, ..p }
        })
    });
    let y = MARGIN_MM + draw.y + 6.0;
    c.text(DVec2::new(MARGIN_MM, y), 3.0, Anchor::Start, caption);
    let mut x = MARGIN_MM;
    for (rgb, name) in [(WARP_RGB, "warp"), (WEFT_RGB, "weft")] {
        c.rect(
            [x, y + 2.0, 4.0, 3.0],
            Some(rgb),
            Some(Pen::solid([0.1; 3], 0.15)),
        );
        c.text(DVec2::new(x + 5.5, y + 4.8), 2.8, Anchor::Start, name);
        x += 20.0;
    }
    c.text(
        DVec2::new(c.width_mm - MARGIN_MM, y + 4.8),
        2.8,
        Anchor::End,
        &format!("scale {}", ratio(scale)),
    );
    c
}

/// A scale as a readable ratio: "1:1" for true size, "1:2.5" reduced, "1.50:1" enlarged.
pub fn ratio(scale: f64) -> String {
    if scale > 1.0 + 1e-9 {
        return format!("{scale:.2}:1");
    }
    let r = 1.0 / scale;
    if (r - r.round()).abs() < 0.05 {
        format!("1:{}", r.round())
    } else {
        format!("1:{r:.2}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn highlights_parse_and_refuse() {
        assert_eq!(
            Highlight::parse("rows:0,2-3").unwrap(),
            Highlight::Rows([0, 2, 3].into_iter().collect())
        );
        assert!(matches!(
            Highlight::parse("tiles:tile-0-0-warp"),
            Ok(Highlight::Tiles(_))
        ));
        for bad in [
            "rows",
            "rows:",
            "rows:3-1",
            "rows:a",
            "diagonal:1",
            "tiles:",
        ] {
            assert_eq!(
                Highlight::parse(bad).unwrap_err().name,
                "highlight",
                "{bad}"
            );
        }
    }
}
