//! The PDF writer: one true-scale page per [`Drawing`], vector lines and the standard
//! Helvetica text (printpdf; a base-14 font, not embedded), for printing nets on paper or
//! card.
//!
//! - Every page's MediaBox is the sheet size in points (1 pt = 25.4/72 mm), so A4 is
//!   595.276 x 841.890 pt. Drawing coordinates (mm, y down) are flipped to PDF's y up.
//! - Paths are stroked in their layer's colour with the given stroke width; filled paths (tab
//!   fills) are filled, not stroked, in their layer's colour. [`LineStyle::Dashed`] becomes the
//!   dash pattern `[dash gap]`, [`LineStyle::DashDot`] `[dash gap dot gap]` with a
//!   [`DOT_MM`] dot, all in points.
//! - Texts use Helvetica; characters outside printable ASCII print as '?'.
//! - With [`PdfOptions::footer`], every page gets a footer line in the [`FOOTER_MM`] band above
//!   its bottom [`PAGE_MARGIN_MM`] margin: the note [`PRINT_NOTE`], the legend (cut,
//!   mountain, valley, tab) and "page i / n"; and a labelled 10 x 10 mm scale box in a free
//!   spot of the page inside the margins (searched on an ink map, bottom left first; just
//!   above the footer when the page is full). Page content must then leave the bottom
//!   `PAGE_MARGIN_MM + FOOTER_MM` free. Kit sheets carry their own bar, legend and notes and
//!   turn it off.
//! - Only what is true is claimed: no PDF/X version (printpdf writes an empty
//!   `/GTS_PDFXVersion`, removed here), no empty document information strings. Texts use the
//!   standard base-14 font Helvetica, declared as such (`/Type1`, `/BaseFont /Helvetica`,
//!   WinAnsi encoding, no descriptor): every PDF reader has it, so it is not embedded.
//! - The catalog carries `/ViewerPreferences << /PrintScaling /None >>` (PDF 1.6 key, so the
//!   file is written as PDF 1.7). printpdf has no API for it: the document is built with
//!   printpdf, converted to its lopdf document, and the key added there before saving.
//! - Deterministic: no clock (the dates are the Unix epoch), fixed producer, and the trailer
//!   `/ID` is a hash of the input instead of printpdf's process-global random string, so the
//!   same pages give byte-identical files in any process.

mod footer;
mod spot;

pub use footer::{PRINT_NOTE, SCALE_BOX_MM, ascii, text_width_mm};
pub use spot::free_spot;

use crate::sheets::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use lopdf044::{Dictionary, Object, StringFormat};
use printpdf::{
    BuiltinFont, Color, Line, LineDashPattern, LinePoint, Mm, Op, PaintMode, PdfDocument,
    PdfFontHandle, PdfPage, PdfSaveOptions, Point, Polygon, PolygonRing, Pt, Rgb, TextMatrix,
    WindingOrder,
};

/// Page margin kept free of the page furniture on every side (mm).
pub const PAGE_MARGIN_MM: f64 = 10.0;
/// Height of the footer band just above the bottom page margin (mm).
pub const FOOTER_MM: f64 = 10.0;
/// Length of the dot of a dash-dot line (mm).
pub const DOT_MM: f64 = 0.4;
/// Stroke width used when the given one is not a positive finite number (mm).
pub const DEFAULT_STROKE_MM: f64 = 0.2;
/// Points per millimetre (72 pt per inch, 25.4 mm per inch).
pub const PT_PER_MM: f64 = 72.0 / 25.4;
/// Largest page side (mm): PDF's 14 400 unit (200 inch) limit. Larger pages are clamped.
pub const MAX_PAGE_MM: f64 = 5080.0;
/// Points farther than this from the page origin (mm) are skipped (they cannot be on the
/// page and would overflow the f32 coordinates PDF files use).
const MAX_COORD_MM: f64 = 1e6;
/// PDF version written (ViewerPreferences /PrintScaling needs 1.6).
const PDF_VERSION: &str = "1.7";
/// Producer and creator recorded in the document information.
const PRODUCER: &str = concat!("wovenfold ", env!("CARGO_PKG_VERSION"));

fn pt(mm: f64) -> Pt {
    Pt((mm * PT_PER_MM) as f32)
}

fn rgb(c: [u8; 3]) -> Color {
    let f = |v: u8| f32::from(v) / 255.0;
    Color::Rgb(Rgb {
        r: f(c[0]),
        g: f(c[1]),
        b: f(c[2]),
        icc_profile: None,
    })
}

/// Graphics state already set in the content stream, so unchanged values are not repeated.
#[derive(Default)]
struct State {
    stroke: Option<[u8; 3]>,
    fill: Option<[u8; 3]>,
    dash: Option<Vec<f32>>,
}

/// Renders one page.
struct Page<'a> {
    h: f64,
    colours: &'a dyn Fn(Operation) -> [u8; 3],
    ops: Vec<Op>,
    state: State,
}

impl Page<'_> {
    fn point(&self, p: glam::DVec2) -> LinePoint {
        LinePoint {
            p: Point {
                x: pt(p.x),
                y: pt(self.h - p.y),
            },
            bezier: false,
        }
    }

    fn set_stroke(&mut self, c: [u8; 3]) {
        if self.state.stroke != Some(c) {
            self.ops.push(Op::SetOutlineColor { col: rgb(c) });
            self.state.stroke = Some(c);
        }
    }

    fn set_fill(&mut self, c: [u8; 3]) {
        if self.state.fill != Some(c) {
            self.ops.push(Op::SetFillColor { col: rgb(c) });
            self.state.fill = Some(c);
        }
    }

    fn set_dash(&mut self, style: LineStyle) {
        let mm: Vec<f64> = match style {
            LineStyle::Solid => Vec::new(),
            LineStyle::Dashed { dash_mm, gap_mm } => vec![dash_mm, gap_mm],
            LineStyle::DashDot { dash_mm, gap_mm } => vec![dash_mm, gap_mm, DOT_MM, gap_mm],
        };
        // A pattern with a non-positive or non-finite entry is drawn solid.
        let valid = mm.iter().all(|v| v.is_finite() && *v > 0.0);
        let pattern: Vec<f32> = if valid {
            mm.iter().map(|&v| pt(v).0).collect()
        } else {
            Vec::new()
        };
        if self.state.dash.as_ref() != Some(&pattern) {
            self.ops.push(Op::SetLineDashPattern {
                dash: LineDashPattern::new(0.0, &pattern),
            });
            self.state.dash = Some(pattern);
        }
    }

    fn path(&mut self, p: &PathItem) {
        let pts: Vec<LinePoint> = p
            .points
            .iter()
            .filter(|q| q.is_finite() && q.abs().max_element() <= MAX_COORD_MM)
            .map(|&q| self.point(q))
            .collect();
        if pts.len() < 2 {
            return;
        }
        let colour = (self.colours)(p.op);
        if p.filled {
            self.set_fill(colour);
            self.ops.push(Op::DrawPolygon {
                polygon: Polygon {
                    rings: vec![PolygonRing { points: pts }],
                    mode: PaintMode::Fill,
                    winding_order: WindingOrder::NonZero,
                },
            });
            return;
        }
        self.set_stroke(colour);
        self.set_dash(p.style);
        self.ops.push(Op::DrawLine {
            line: Line {
                points: pts,
                is_closed: p.closed,
            },
        });
    }

    fn text(&mut self, t: &TextItem, colour: [u8; 3]) {
        let s = ascii(&t.text);
        let pos_ok = t.pos.is_finite() && t.pos.abs().max_element() <= MAX_COORD_MM;
        if s.is_empty() || !(pos_ok && t.size_mm.is_finite() && t.size_mm > 0.0) {
            return;
        }
        let rot = if t.rotate_deg.is_finite() {
            t.rotate_deg
        } else {
            0.0
        };
        // Clockwise on the y-down sheet is clockwise on paper: a negative angle in y-up PDF.
        let (sin, cos) = (-rot.to_radians()).sin_cos();
        let mut x = t.pos.x * PT_PER_MM;
        let mut y = (self.h - t.pos.y) * PT_PER_MM;
        if t.anchor == Anchor::Middle {
            let half = text_width_mm(&s, t.size_mm) / 2.0 * PT_PER_MM;
            x -= cos * half;
            y -= sin * half;
        }
        self.set_fill(colour);
        self.ops.push(Op::StartTextSection);
        self.ops.push(Op::SetFont {
            font: PdfFontHandle::Builtin(BuiltinFont::Helvetica),
            size: pt(t.size_mm),
        });
        let m = [cos, sin, -sin, cos, x, y].map(|v| v as f32);
        self.ops.push(Op::SetTextMatrix {
            matrix: TextMatrix::Raw(m),
        });
        self.ops.push(Op::ShowText {
            items: vec![printpdf::TextItem::Text(s)],
        });
        self.ops.push(Op::EndTextSection);
    }
}

/// How [`write_pdf_with`] renders.
pub struct PdfOptions<'a> {
    /// RGB colour of each layer.
    pub colours: &'a dyn Fn(Operation) -> [u8; 3],
    /// Stroke width of every line (mm); [`DEFAULT_STROKE_MM`] if not positive and finite.
    pub stroke_mm: f64,
    /// Draw the legend in the footer line (turn off when the pages carry their own legend).
    pub legend: bool,
    /// Draw the page furniture (footer line and scale box); turn off when the pages carry
    /// their own (the sheets of a kit hold the bar, legend and notes inside their margins).
    pub footer: bool,
}

/// Writes `pages` as a PDF (see the module docs) with the legend: `colours` gives each layer's
/// RGB colour, `stroke_mm` the stroke width of every line. Same as [`write_pdf_with`].
pub fn write_pdf(
    pages: &[Drawing],
    colours: &dyn Fn(Operation) -> [u8; 3],
    stroke_mm: f64,
) -> Vec<u8> {
    write_pdf_with(
        pages,
        &PdfOptions {
            colours,
            stroke_mm,
            legend: true,
            footer: true,
        },
    )
}

/// Writes `pages` as a PDF (see the module docs). Non-finite points and texts are skipped;
/// an empty `pages` gives a PDF without pages. Never panics on drawing data.
pub fn write_pdf_with(pages: &[Drawing], opts: &PdfOptions) -> Vec<u8> {
    let (colours, stroke_mm) = (opts.colours, opts.stroke_mm);
    let stroke = if stroke_mm.is_finite() && stroke_mm > 0.0 {
        stroke_mm
    } else {
        DEFAULT_STROKE_MM
    };
    let title = pages.first().map(|d| ascii(&d.title)).unwrap_or_default();
    let mut doc = PdfDocument::new(&title);
    let info = &mut doc.metadata.info;
    info.producer = PRODUCER.into();
    info.creator = PRODUCER.into();
    let all_paths: Vec<&PathItem> = pages.iter().flat_map(|d| d.paths.iter()).collect();
    let n = pages.len();
    let mut out_pages = Vec::with_capacity(n);
    for (i, d) in pages.iter().enumerate() {
        let (w, h) = (finite_or(d.width_mm, 1.0), finite_or(d.height_mm, 1.0));
        let mut page = Page {
            h,
            colours,
            ops: vec![
                Op::SaveGraphicsState,
                Op::SetOutlineThickness { pt: pt(stroke) },
            ],
            state: State::default(),
        };
        for p in &d.paths {
            page.path(p);
        }
        for t in &d.texts {
            page.text(t, colours(t.op));
        }
        let sized = Drawing {
            width_mm: w,
            height_mm: h,
            ..d.clone()
        };
        let (fpaths, ftexts) = if opts.footer {
            footer::furniture(&sized, i + 1, n, &all_paths, opts.legend)
        } else {
            (Vec::new(), Vec::new())
        };
        for p in &fpaths {
            // The scale box is black whatever the annotation colour.
            if p.op == Operation::Annotation {
                page.set_stroke([0, 0, 0]);
                page.set_dash(LineStyle::Solid);
                page.ops.push(Op::DrawLine {
                    line: Line {
                        points: p.points.iter().map(|&q| page.point(q)).collect(),
                        is_closed: p.closed,
                    },
                });
            } else {
                page.path(p);
            }
        }
        for t in &ftexts {
            page.text(t, [0, 0, 0]);
        }
        page.ops.push(Op::RestoreGraphicsState);
        out_pages.push(PdfPage::new(Mm(w as f32), Mm(h as f32), page.ops));
    }
    doc.with_pages(out_pages);
    finish(&doc, pages)
}

fn finite_or(v: f64, fallback: f64) -> f64 {
    if v.is_finite() && v > 0.0 {
        v.min(MAX_PAGE_MM)
    } else {
        fallback
    }
}

/// Saves the document with the print-scaling preference and a content-derived `/ID`.
fn finish(doc: &PdfDocument, pages: &[Drawing]) -> Vec<u8> {
    save_deterministic(
        doc,
        document_id(&serde_json::to_vec(pages).unwrap_or_default()),
    )
}

/// Saves a printpdf document as PDF 1.7 with `/ViewerPreferences << /PrintScaling /None >>`
/// and the trailer `/ID` given (a hash of the input, so the bytes depend on the input only).
/// Shared by every PDF the tool writes (cut sheets, assembly instructions).
pub fn save_deterministic(doc: &PdfDocument, id: [u8; 16]) -> Vec<u8> {
    let opts = PdfSaveOptions::default();
    let mut warnings = Vec::new();
    let mut lo = doc.to_lopdf_document(&opts, &mut warnings);
    lo.version = PDF_VERSION.to_string();
    let mut vp = Dictionary::new();
    vp.set("PrintScaling", Object::Name(b"None".to_vec()));
    if let Ok(cat) = lo.catalog_mut() {
        cat.set("ViewerPreferences", Object::Dictionary(vp));
    }
    // printpdf writes an empty /GTS_PDFXVersion (a PDF/X claim this file does not meet) and
    // empty strings for unset fields: keep only what is true and set.
    if let Ok(info_id) = lo.trailer.get(b"Info").and_then(Object::as_reference)
        && let Ok(Object::Dictionary(info)) = lo.get_object_mut(info_id)
    {
        info.remove(b"GTS_PDFXVersion");
        let empty: Vec<Vec<u8>> = info
            .iter()
            .filter(|(_, v)| matches!(v, Object::String(s, _) if s.is_empty() || is_empty_utf16(s)))
            .map(|(k, _)| k.clone())
            .collect();
        for k in empty {
            info.remove(&k);
        }
    }
    let id = Object::String(id.to_vec(), StringFormat::Hexadecimal);
    lo.trailer.set("ID", Object::Array(vec![id.clone(), id]));
    if opts.optimize {
        // As lopdf's `Document::compress`, stream by stream in parallel (each stream is
        // deflated on its own: the bytes do not depend on the threads), at the default level.
        use rayon::prelude::*;
        lo.objects.par_iter_mut().for_each(|(_, object)| {
            if let Object::Stream(stream) = object
                && stream.allows_compression
            {
                deflate(stream);
            }
        });
    }
    let mut out = Vec::new();
    // Writing into a Vec cannot fail; an error would leave a truncated buffer, never a panic.
    let _ = lo.save_to(&mut out);
    out
}

/// Deflates an unfiltered stream (zlib, default level) when that makes it shorter, as lopdf's
/// `Stream::compress` does at its best level; a stream that fails to compress stays as it is.
fn deflate(stream: &mut lopdf044::Stream) {
    use std::io::Write;
    if stream.dict.get(b"Filter").is_ok() {
        return;
    }
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
    if z.write_all(&stream.content).is_err() {
        return;
    }
    let Ok(packed) = z.finish() else { return };
    if packed.len() + 19 < stream.content.len() {
        stream.dict.set("Filter", "FlateDecode");
        stream.set_content(packed);
    }
}

/// True for a UTF-16BE string holding only its byte order mark.
fn is_empty_utf16(s: &[u8]) -> bool {
    s == [0xFE, 0xFF]
}

/// 16 bytes identifying an input: two 64-bit FNV-1a hashes of its bytes (for example its
/// JSON form).
pub fn document_id(json: &[u8]) -> [u8; 16] {
    let fnv = |seed: u64| {
        json.iter().fold(seed, |h, &b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        })
    };
    let mut id = [0u8; 16];
    id[..8].copy_from_slice(&fnv(0xcbf2_9ce4_8422_2325).to_be_bytes());
    id[8..].copy_from_slice(&fnv(0x6c62_272e_07bb_0142).to_be_bytes());
    id
}
