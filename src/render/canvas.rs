//! The 2D picture every writer renders: a page of a given size in mm holding shapes (filled
//! and/or stroked paths of one or more subpaths) and texts, in drawing order. Coordinates are
//! mm from the top-left corner with y pointing down.
//!
//! Texts are ASCII (the PDF's built-in Helvetica cannot show more; others print as '?'), sized
//! by their font size in mm; [`text_width_mm`] measures them in Helvetica so layouts can
//! centre and wrap them.

use super::paint::Rgb;
use glam::DVec2;

pub use crate::sheets::pdf::text_width_mm;

/// A stroke: colour, width (mm) and an optional printed dash pattern `[dash, gap]` (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pen {
    /// Colour.
    pub colour: Rgb,
    /// Width (mm).
    pub width_mm: f64,
    /// Dash and gap lengths (mm); None: solid.
    pub dash_mm: Option<[f64; 2]>,
    /// With dashes: a dot of this length (mm) between them, each followed by the gap (dash-dot,
    /// the printed sheets' mountain folds).
    pub dot_mm: Option<f64>,
}

impl Pen {
    /// A solid pen.
    pub fn solid(colour: Rgb, width_mm: f64) -> Self {
        Self {
            colour,
            width_mm,
            dash_mm: None,
            dot_mm: None,
        }
    }

    /// A dashed pen.
    pub fn dashed(colour: Rgb, width_mm: f64, dash: f64, gap: f64) -> Self {
        Self {
            colour,
            width_mm,
            dash_mm: Some([dash, gap]),
            dot_mm: None,
        }
    }

    /// The dash pattern (mm): `[dash, gap]`, or `[dash, gap, dot, gap]` for a dash-dot pen;
    /// empty for a solid pen.
    pub fn pattern_mm(&self) -> Vec<f64> {
        match (self.dash_mm, self.dot_mm) {
            (None, _) => Vec::new(),
            (Some([a, b]), None) => vec![a, b],
            (Some([a, b]), Some(d)) => vec![a, b, d, b],
        }
    }
}

/// A path of one or more subpaths, filled (non-zero rule) and/or stroked.
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// The subpaths (mm, y down).
    pub subpaths: Vec<Vec<DVec2>>,
    /// Every subpath is closed.
    pub closed: bool,
    /// Fill colour.
    pub fill: Option<Rgb>,
    /// Stroke.
    pub pen: Option<Pen>,
}

/// Horizontal anchoring of a text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// The text starts at its position.
    Start,
    /// The text is centred on its position.
    Middle,
    /// The text ends at its position.
    End,
}

/// A line of text.
#[derive(Debug, Clone, PartialEq)]
pub struct Text {
    /// Baseline anchor (mm, y down).
    pub pos: DVec2,
    /// Font size (mm).
    pub size_mm: f64,
    /// Anchoring.
    pub anchor: Anchor,
    /// Bold face.
    pub bold: bool,
    /// Colour.
    pub colour: Rgb,
    /// The text (ASCII).
    pub text: String,
}

/// A drawing item.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// A path.
    Shape(Shape),
    /// A text.
    Text(Text),
}

/// One page.
#[derive(Debug, Clone, PartialEq)]
pub struct Canvas {
    /// Width (mm).
    pub width_mm: f64,
    /// Height (mm).
    pub height_mm: f64,
    /// Title (SVG title, PDF document title).
    pub title: String,
    /// Items in drawing order.
    pub items: Vec<Item>,
}

/// Black.
pub const BLACK: Rgb = [0.0, 0.0, 0.0];

impl Canvas {
    /// An empty page.
    pub fn new(width_mm: f64, height_mm: f64, title: &str) -> Self {
        Self {
            width_mm,
            height_mm,
            title: title.to_string(),
            items: Vec::new(),
        }
    }

    /// Adds a shape.
    pub fn push(&mut self, s: Shape) {
        self.items.push(Item::Shape(s));
    }

    /// A stroked polyline.
    pub fn line(&mut self, points: Vec<DVec2>, pen: Pen) {
        self.push(Shape {
            subpaths: vec![points],
            closed: false,
            fill: None,
            pen: Some(pen),
        });
    }

    /// A closed polygon, filled and/or stroked.
    pub fn polygon(&mut self, points: Vec<DVec2>, fill: Option<Rgb>, pen: Option<Pen>) {
        self.push(Shape {
            subpaths: vec![points],
            closed: true,
            fill,
            pen,
        });
    }

    /// An axis-aligned rectangle `(x, y, w, h)`.
    pub fn rect(&mut self, r: [f64; 4], fill: Option<Rgb>, pen: Option<Pen>) {
        let [x, y, w, h] = r;
        let pts = vec![
            DVec2::new(x, y),
            DVec2::new(x + w, y),
            DVec2::new(x + w, y + h),
            DVec2::new(x, y + h),
        ];
        self.polygon(pts, fill, pen);
    }

    /// A text in black, regular.
    pub fn text(&mut self, pos: DVec2, size_mm: f64, anchor: Anchor, text: &str) {
        self.styled_text(pos, size_mm, anchor, false, BLACK, text);
    }

    /// A text with every option.
    pub fn styled_text(
        &mut self,
        pos: DVec2,
        size_mm: f64,
        anchor: Anchor,
        bold: bool,
        colour: Rgb,
        text: &str,
    ) {
        self.items.push(Item::Text(Text {
            pos,
            size_mm,
            anchor,
            bold,
            colour,
            text: crate::sheets::pdf::ascii(text),
        }));
    }

    /// Writes `text` as lines no wider than `width_mm` (breaking at spaces) from the
    /// baseline `pos` down, `leading` times the size apart; returns the y below the last line.
    pub fn paragraph(&mut self, pos: DVec2, size_mm: f64, width_mm: f64, text: &str) -> f64 {
        let mut y = pos.y;
        for line in wrap(text, size_mm, width_mm) {
            self.text(DVec2::new(pos.x, y), size_mm, Anchor::Start, &line);
            y += size_mm * LEADING;
        }
        y
    }
}

/// Line spacing of paragraphs, in font sizes.
pub const LEADING: f64 = 1.35;

/// Breaks a text into lines no wider than `width_mm` in Helvetica (a word longer than the
/// width stands alone on its line).
pub fn wrap(text: &str, size_mm: f64, width_mm: f64) -> Vec<String> {
    let mut lines = Vec::new();
    let mut cur = String::new();
    for word in text.split_whitespace() {
        let trial = if cur.is_empty() {
            word.to_string()
        } else {
            format!("{cur} {word}")
        };
        if !cur.is_empty() && text_width_mm(&trial, size_mm) > width_mm {
            lines.push(std::mem::take(&mut cur));
            cur = word.to_string();
        } else {
            cur = trial;
        }
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_every_word_within_the_width() {
        let t = "fold every tab inwards and glue it under the face with the same number";
        let lines = wrap(t, 3.0, 40.0);
        assert!(lines.len() > 1);
        assert_eq!(lines.join(" "), t);
        for l in &lines {
            assert!(text_width_mm(l, 3.0) <= 40.0 || !l.contains(' '), "{l}");
        }
    }
}
