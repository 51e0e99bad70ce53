//! Pages of the assembly instructions: the paper (A4 or Letter), margins, a heading per page
//! and, on every page, a footer with the job's name, its parameters and "page i / n".

use crate::render::canvas::{Anchor, Canvas, Pen};
use crate::render::paint::Rgb;
use glam::DVec2;

/// A paper size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Paper {
    /// Its name.
    pub name: &'static str,
    /// Width (mm, portrait).
    pub width_mm: f64,
    /// Height (mm, portrait).
    pub height_mm: f64,
}

/// ISO A4, 210 x 297 mm.
pub const A4: Paper = Paper {
    name: "A4",
    width_mm: 210.0,
    height_mm: 297.0,
};
/// US Letter, 8.5 x 11 in.
pub const LETTER: Paper = Paper {
    name: "Letter",
    width_mm: 215.9,
    height_mm: 279.4,
};

impl Paper {
    /// Letter for a job whose sheets are Letter (any case), A4 otherwise.
    pub fn for_sheet(sheet: &str) -> Self {
        if sheet.trim().eq_ignore_ascii_case("letter") {
            LETTER
        } else {
            A4
        }
    }
}

/// Page margin on every side (mm): inside the unprintable border of common printers.
pub const MARGIN_MM: f64 = 12.0;
/// Height of the footer band above the bottom margin (mm).
pub const FOOTER_MM: f64 = 10.0;
/// Heading font size (mm, about 14 pt).
pub const HEADING_MM: f64 = 5.0;
/// Body text size (mm, about 9 pt).
pub const BODY_MM: f64 = 3.2;
/// Small text size (mm, about 7 pt).
pub const SMALL_MM: f64 = 2.5;
/// Grey of secondary text and rules.
pub const GREY: Rgb = [0.45, 0.45, 0.45];

/// The pages being written.
#[derive(Debug, Clone)]
pub struct Doc {
    /// The paper.
    pub paper: Paper,
    /// The job's name (first footer line).
    pub job: String,
    /// The job's parameters (second footer line).
    pub params: String,
    /// Document title.
    pub title: String,
    /// Pages so far.
    pub pages: Vec<Canvas>,
}

impl Doc {
    /// An empty document.
    pub fn new(paper: Paper, title: &str, job: &str, params: &str) -> Self {
        Self {
            paper,
            job: job.to_string(),
            params: params.to_string(),
            title: title.to_string(),
            pages: Vec::new(),
        }
    }

    /// Left edge of the content (mm).
    pub fn left(&self) -> f64 {
        MARGIN_MM
    }

    /// Width of the content (mm).
    pub fn content_width(&self) -> f64 {
        self.paper.width_mm - 2.0 * MARGIN_MM
    }

    /// Bottom of the content, above the footer (mm).
    pub fn bottom(&self) -> f64 {
        self.paper.height_mm - MARGIN_MM - FOOTER_MM
    }

    /// Starts a page with a heading; returns the page and the y where content starts.
    pub fn page(&mut self, heading: &str) -> (&mut Canvas, f64) {
        let mut c = Canvas::new(self.paper.width_mm, self.paper.height_mm, &self.title);
        let y = MARGIN_MM + HEADING_MM;
        c.styled_text(
            DVec2::new(MARGIN_MM, y),
            HEADING_MM,
            Anchor::Start,
            true,
            [0.0; 3],
            heading,
        );
        let rule = y + 2.0;
        c.line(
            vec![
                DVec2::new(MARGIN_MM, rule),
                DVec2::new(self.paper.width_mm - MARGIN_MM, rule),
            ],
            Pen::solid(GREY, 0.3),
        );
        self.pages.push(c);
        (self.pages.last_mut().expect("just pushed"), rule + 6.0)
    }

    /// The pages with their footers (job, parameters, page i / n).
    pub fn finish(mut self) -> Vec<Canvas> {
        let n = self.pages.len();
        let (w, h) = (self.paper.width_mm, self.paper.height_mm);
        for (i, c) in self.pages.iter_mut().enumerate() {
            let top = h - MARGIN_MM - FOOTER_MM + 3.0;
            c.line(
                vec![DVec2::new(MARGIN_MM, top), DVec2::new(w - MARGIN_MM, top)],
                Pen::solid(GREY, 0.2),
            );
            c.styled_text(
                DVec2::new(MARGIN_MM, top + 4.0),
                SMALL_MM,
                Anchor::Start,
                true,
                [0.0; 3],
                &self.job,
            );
            c.styled_text(
                DVec2::new(MARGIN_MM, top + 7.5),
                SMALL_MM,
                Anchor::Start,
                false,
                GREY,
                &self.params,
            );
            c.styled_text(
                DVec2::new(w - MARGIN_MM, top + 4.0),
                SMALL_MM,
                Anchor::End,
                true,
                [0.0; 3],
                &format!("page {} / {n}", i + 1),
            );
        }
        self.pages
    }
}

/// A bold black text starting at `at` (the headings of blocks and lists).
pub fn bold(c: &mut Canvas, at: DVec2, size_mm: f64, text: &str) {
    c.styled_text(at, size_mm, Anchor::Start, true, [0.0; 3], text);
}

/// A legend entry: a filled swatch `w` x `h` mm whose bottom-left sits 0.6 mm under the
/// baseline at `at`, and its text after it; returns the x after the text's start.
pub fn swatch(c: &mut Canvas, at: DVec2, size: [f64; 2], fill: Rgb, text: &str) -> f64 {
    c.rect(
        [at.x, at.y + 0.6 - size[1], size[0], size[1]],
        Some(fill),
        Some(Pen::solid([0.2; 3], 0.2)),
    );
    let x = at.x + size[0] + 2.0;
    c.text(DVec2::new(x, at.y), SMALL_MM, Anchor::Start, text);
    x
}
