//! [`Canvas`] pages as PDF: each canvas becomes one page of its size (true scale, points
//! computed from mm, y flipped up), shapes as printpdf polygon and line operations, texts in
//! the built-in Helvetica / Helvetica-Bold (no fonts embedded; ASCII only).
//!
//! The document is saved by [`crate::sheets::pdf::save_deterministic`] (PDF 1.7, print
//! scaling off, the `/ID` a hash of the pages, epoch dates): the same pages give the same
//! bytes in any process.

use super::canvas::{Anchor, Canvas, Item, Pen, Shape, Text};
use super::paint::Rgb;
use crate::sheets::pdf::{PT_PER_MM, document_id, save_deterministic, text_width_mm};
use glam::DVec2;
use printpdf::{
    BuiltinFont, Color, Line, LineCapStyle, LineDashPattern, LineJoinStyle, LinePoint, Mm, Op,
    PaintMode, PdfDocument, PdfFontHandle, PdfPage, Point, Polygon, PolygonRing, Pt, TextMatrix,
    WindingOrder,
};

/// Producer recorded in the document information.
const PRODUCER: &str = concat!("wovenfold ", env!("CARGO_PKG_VERSION"));

fn pt(mm: f64) -> Pt {
    Pt((mm * PT_PER_MM) as f32)
}

fn colour(c: Rgb) -> Color {
    Color::Rgb(printpdf::Rgb {
        r: c[0].clamp(0.0, 1.0) as f32,
        g: c[1].clamp(0.0, 1.0) as f32,
        b: c[2].clamp(0.0, 1.0) as f32,
        icc_profile: None,
    })
}

/// The content stream of one page, with the graphics state tracked so that unchanged values
/// are not repeated.
struct Page {
    h: f64,
    ops: Vec<Op>,
    stroke: Option<Rgb>,
    fill: Option<Rgb>,
    width: Option<f64>,
    dash: Option<Vec<f64>>,
}

impl Page {
    fn point(&self, p: DVec2) -> LinePoint {
        LinePoint {
            p: Point {
                x: pt(p.x),
                y: pt(self.h - p.y),
            },
            bezier: false,
        }
    }

    fn set_fill(&mut self, c: Rgb) {
        if self.fill != Some(c) {
            self.ops.push(Op::SetFillColor { col: colour(c) });
            self.fill = Some(c);
        }
    }

    fn set_pen(&mut self, p: &Pen) {
        if self.stroke != Some(p.colour) {
            self.ops.push(Op::SetOutlineColor {
                col: colour(p.colour),
            });
            self.stroke = Some(p.colour);
        }
        if self.width != Some(p.width_mm) {
            self.ops
                .push(Op::SetOutlineThickness { pt: pt(p.width_mm) });
            self.width = Some(p.width_mm);
        }
        let mm = p.pattern_mm();
        if self.dash.as_ref() != Some(&mm) {
            let pattern: Vec<f32> = mm.iter().map(|&v| pt(v).0).collect();
            self.ops.push(Op::SetLineDashPattern {
                dash: LineDashPattern::new(0.0, &pattern),
            });
            self.dash = Some(mm);
        }
    }

    fn shape(&mut self, s: &Shape) {
        let finite = |q: &&DVec2| q.is_finite();
        let rings: Vec<Vec<LinePoint>> = s
            .subpaths
            .iter()
            .map(|sub| {
                sub.iter()
                    .filter(finite)
                    .map(|&q| self.point(q))
                    .collect::<Vec<_>>()
            })
            .filter(|r| r.len() >= 2)
            .collect();
        if rings.is_empty() {
            return;
        }
        if let Some(f) = s.fill {
            self.set_fill(f);
            let mode = match &s.pen {
                Some(p) if s.closed => {
                    self.set_pen(p);
                    PaintMode::FillStroke
                }
                _ => PaintMode::Fill,
            };
            self.ops.push(Op::DrawPolygon {
                polygon: Polygon {
                    rings: rings
                        .iter()
                        .map(|r| PolygonRing { points: r.clone() })
                        .collect(),
                    mode,
                    winding_order: WindingOrder::NonZero,
                },
            });
            if s.closed || s.pen.is_none() {
                return;
            }
        }
        if let Some(p) = &s.pen {
            self.set_pen(p);
            for r in rings {
                self.ops.push(Op::DrawLine {
                    line: Line {
                        points: r,
                        is_closed: s.closed,
                    },
                });
            }
        }
    }

    fn text(&mut self, t: &Text) {
        if t.text.is_empty() || !t.pos.is_finite() || t.size_mm.is_nan() || t.size_mm <= 0.0 {
            return;
        }
        let w = text_width_mm(&t.text, t.size_mm);
        let dx = match t.anchor {
            Anchor::Start => 0.0,
            Anchor::Middle => w / 2.0,
            Anchor::End => w,
        };
        self.set_fill(t.colour);
        self.ops.push(Op::StartTextSection);
        self.ops.push(Op::SetFont {
            font: PdfFontHandle::Builtin(if t.bold {
                BuiltinFont::HelveticaBold
            } else {
                BuiltinFont::Helvetica
            }),
            size: pt(t.size_mm),
        });
        let x = (t.pos.x - dx) * PT_PER_MM;
        let y = (self.h - t.pos.y) * PT_PER_MM;
        self.ops.push(Op::SetTextMatrix {
            matrix: TextMatrix::Raw([1.0, 0.0, 0.0, 1.0, x as f32, y as f32]),
        });
        self.ops.push(Op::ShowText {
            items: vec![printpdf::TextItem::Text(t.text.clone())],
        });
        self.ops.push(Op::EndTextSection);
    }
}

/// The printpdf operations of one canvas (a page of height `c.height_mm`).
pub fn canvas_ops(c: &Canvas) -> Vec<Op> {
    let mut page = Page {
        h: c.height_mm,
        ops: vec![
            Op::SaveGraphicsState,
            Op::SetLineJoinStyle {
                join: LineJoinStyle::Round,
            },
            Op::SetLineCapStyle {
                cap: LineCapStyle::Round,
            },
        ],
        stroke: None,
        fill: None,
        width: None,
        dash: None,
    };
    for item in &c.items {
        match item {
            Item::Shape(s) => page.shape(s),
            Item::Text(t) => page.text(t),
        }
    }
    page.ops.push(Op::RestoreGraphicsState);
    page.ops
}

/// The PDF of the pages (each at its own size), titled like the first page.
pub fn canvases_pdf(pages: &[Canvas]) -> Vec<u8> {
    let title = pages.first().map(|c| c.title.clone()).unwrap_or_default();
    let mut doc = PdfDocument::new(&crate::sheets::pdf::ascii(&title));
    doc.metadata.info.producer = PRODUCER.into();
    doc.metadata.info.creator = PRODUCER.into();
    // Pages are independent: their operations are built in parallel, in page order.
    use rayon::prelude::*;
    let out: Vec<PdfPage> = pages
        .par_iter()
        .map(|c| PdfPage::new(Mm(c.width_mm as f32), Mm(c.height_mm as f32), canvas_ops(c)))
        .collect();
    doc.with_pages(out);
    let id = document_id(format!("{pages:?}").as_bytes());
    save_deterministic(&doc, id)
}
