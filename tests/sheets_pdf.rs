//! The PDF writer, checked by parsing its output with lopdf: page count, true-scale MediaBox
//! in points for A4, Letter and A3, the no-print-scaling preference, dash patterns, texts,
//! and byte-identical output. `render_example` (ignored) draws two nested default-tile nets
//! on A4 and renders the page with pdftoppm for a look.

use glam::DVec2;
use lopdf::{Document, Object};
use wovenfold::net::FoldKind;
use wovenfold::sheets::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use wovenfold::sheets::kerf::piece_outline;
use wovenfold::sheets::nest::{NestOptions, nest};
use wovenfold::sheets::pdf::{
    FOOTER_MM, PAGE_MARGIN_MM, PRINT_NOTE, PT_PER_MM, PdfOptions, write_pdf, write_pdf_with,
};
use wovenfold::unfold::{UnfoldOptions, unfold};
use wovenfold::{Tile, TileParams};

/// MediaBox tolerance (pt).
const BOX_TOL_PT: f64 = 0.01;

fn colours(op: Operation) -> [u8; 3] {
    match op {
        Operation::OuterCut | Operation::InnerCut => [0, 0, 0],
        Operation::FoldMountain | Operation::TabHinge => [200, 0, 0],
        Operation::FoldValley => [0, 0, 200],
        Operation::TabFill => [225, 225, 225],
        Operation::Etch | Operation::PocketMark => [0, 120, 0],
        Operation::Annotation => [90, 90, 90],
    }
}

fn path(
    op: Operation,
    pts: &[(f64, f64)],
    closed: bool,
    filled: bool,
    style: LineStyle,
) -> PathItem {
    PathItem {
        op,
        points: pts.iter().map(|&(x, y)| DVec2::new(x, y)).collect(),
        closed,
        filled,
        style,
        part: None,
    }
}

fn text(pos: (f64, f64), s: &str, rotate_deg: f64, anchor: Anchor) -> TextItem {
    TextItem {
        op: Operation::Etch,
        pos: DVec2::new(pos.0, pos.1),
        size_mm: 4.0,
        rotate_deg,
        anchor,
        text: s.into(),
        part: None,
    }
}

/// A small synthetic page of `w x h` mm with every kind of item.
fn page(w: f64, h: f64, title: &str) -> Drawing {
    Drawing {
        width_mm: w,
        height_mm: h,
        title: title.into(),
        profile: "print".into(),
        paths: vec![
            path(
                Operation::TabFill,
                &[(20.0, 20.0), (60.0, 20.0), (55.0, 15.0), (25.0, 15.0)],
                true,
                true,
                LineStyle::Solid,
            ),
            path(
                Operation::OuterCut,
                &[(20.0, 20.0), (60.0, 20.0), (60.0, 60.0), (20.0, 60.0)],
                true,
                false,
                LineStyle::Solid,
            ),
            path(
                Operation::FoldValley,
                &[(20.0, 40.0), (60.0, 40.0)],
                false,
                false,
                LineStyle::Dashed {
                    dash_mm: 3.0,
                    gap_mm: 2.0,
                },
            ),
            path(
                Operation::FoldMountain,
                &[(40.0, 20.0), (40.0, 60.0)],
                false,
                false,
                LineStyle::DashDot {
                    dash_mm: 4.0,
                    gap_mm: 1.5,
                },
            ),
            path(
                Operation::OuterCut,
                &[(f64::NAN, 1.0), (70.0, 70.0), (90.0, 75.0)],
                false,
                false,
                LineStyle::Solid,
            ),
        ],
        texts: vec![
            text((40.0, 70.0), "centred 6 9", 0.0, Anchor::Middle),
            text((70.0, 30.0), "turned", 90.0, Anchor::Start),
            text(
                (20.0, 80.0),
                "non-ASCII \u{2013} \u{e9}",
                0.0,
                Anchor::Start,
            ),
        ],
    }
}

fn three_sizes() -> Vec<Drawing> {
    vec![
        page(210.0, 297.0, "A4"),
        page(215.9, 279.4, "Letter"),
        page(297.0, 420.0, "A3"),
    ]
}

fn media_box(d: &Document, id: lopdf::ObjectId) -> Vec<f64> {
    let page = d.get_dictionary(id).expect("page dictionary");
    let mb = page
        .get(b"MediaBox")
        .expect("MediaBox")
        .as_array()
        .expect("array");
    mb.iter()
        .map(|o| f64::from(o.as_float().expect("number")))
        .collect()
}

#[test]
fn pages_have_true_scale_media_boxes() {
    let bytes = write_pdf(&three_sizes(), &colours, 0.2);
    let d = Document::load_mem(&bytes).expect("parse");
    let pages = d.get_pages();
    assert_eq!(pages.len(), 3);
    let expected = [(595.276, 841.890), (612.0, 792.0), (841.890, 1190.551)];
    for ((_, id), (w, h)) in pages.iter().zip(expected) {
        let mb = media_box(&d, *id);
        assert_eq!((mb[0], mb[1]), (0.0, 0.0));
        assert!(
            (mb[2] - w).abs() < BOX_TOL_PT && (mb[3] - h).abs() < BOX_TOL_PT,
            "{mb:?} vs {w} x {h}"
        );
    }
    assert!((PT_PER_MM * 25.4 - 72.0).abs() < 1e-12);
}

#[test]
fn print_scaling_is_none() {
    let bytes = write_pdf(&three_sizes(), &colours, 0.2);
    let d = Document::load_mem(&bytes).expect("parse");
    let vp = d
        .catalog()
        .expect("catalog")
        .get(b"ViewerPreferences")
        .expect("ViewerPreferences");
    let vp = vp.as_dict().expect("dictionary");
    assert_eq!(
        vp.get(b"PrintScaling")
            .expect("PrintScaling")
            .as_name()
            .expect("name"),
        b"None"
    );
    assert!(
        d.version.as_str() >= "1.6",
        "PrintScaling needs PDF 1.6, got {}",
        d.version
    );
}

#[test]
fn footer_texts_and_dashes_are_on_every_page() {
    let bytes = write_pdf(&three_sizes(), &colours, 0.2);
    let d = Document::load_mem(&bytes).expect("parse");
    for (no, id) in d.get_pages() {
        let t = d.extract_text(&[no]).expect("text");
        for want in [
            format!("page {no} / 3"),
            PRINT_NOTE.to_string(),
            "10 x 10 mm".into(),
            "mountain".into(),
            "valley".into(),
            "tab".into(),
        ] {
            assert!(t.contains(&want), "page {no} lacks {want:?}: {t:?}");
        }
        assert!(t.contains("non-ASCII ? ?"), "{t:?}");
        let content = d.get_and_decode_page_content(id).expect("content");
        let dashes: Vec<Vec<f32>> = content
            .operations
            .iter()
            .filter(|op| op.operator == "d")
            .map(|op| {
                op.operands[0]
                    .as_array()
                    .expect("array")
                    .iter()
                    .map(|o| o.as_float().expect("number"))
                    .collect()
            })
            .collect();
        let mm = |v: f64| (v * PT_PER_MM) as f32;
        assert!(
            dashes.iter().any(|p| p.len() == 2
                && (p[0] - mm(3.0)).abs() < 1e-3
                && (p[1] - mm(2.0)).abs() < 1e-3),
            "{dashes:?}"
        );
        assert!(
            dashes
                .iter()
                .any(|p| p.len() == 4 && (p[0] - mm(4.0)).abs() < 1e-3),
            "{dashes:?}"
        );
        let widths: Vec<f32> = content
            .operations
            .iter()
            .filter(|op| op.operator == "w")
            .map(|op| op.operands[0].as_float().expect("w"))
            .collect();
        assert_eq!(widths, vec![mm(0.2)]);
        let fill_grey = content.operations.iter().any(|op| {
            op.operator == "rg"
                && op
                    .operands
                    .iter()
                    .all(|o| (o.as_float().expect("rg") - 225.0 / 255.0).abs() < 1e-3)
        });
        assert!(fill_grey, "the tab fill is light grey");
    }
}

#[test]
fn legend_can_be_left_out() {
    let opts = PdfOptions {
        colours: &colours,
        stroke_mm: 0.2,
        legend: false,
        footer: true,
    };
    let bytes = write_pdf_with(&three_sizes()[..1], &opts);
    let d = Document::load_mem(&bytes).expect("parse");
    let t = d.extract_text(&[1]).expect("text");
    assert!(
        t.contains(PRINT_NOTE) && t.contains("page 1 / 1") && !t.contains("mountain"),
        "{t:?}"
    );
}

#[test]
fn output_is_byte_identical() {
    let pages = three_sizes();
    let a = write_pdf(&pages, &colours, 0.2);
    let handles: Vec<_> = (0..4)
        .map(|_| {
            let pages = pages.clone();
            std::thread::spawn(move || write_pdf(&pages, &colours, 0.2))
        })
        .collect();
    for h in handles {
        assert!(
            h.join().expect("thread") == a,
            "a run in another thread differs"
        );
    }
    assert!(write_pdf(&pages, &colours, 0.2) == a);
    let d = Document::load_mem(&a).expect("parse");
    let id = d.trailer.get(b"ID").expect("ID").as_array().expect("array");
    assert!(matches!(&id[0], Object::String(s, _) if s.len() == 16));
    let other = write_pdf(&pages[..1], &colours, 0.2);
    assert_ne!(
        Document::load_mem(&other)
            .expect("parse")
            .trailer
            .get(b"ID")
            .expect("ID"),
        d.trailer.get(b"ID").expect("ID")
    );
}

#[test]
fn bad_input_does_not_panic() {
    let mut p = page(f64::NAN, -3.0, "bad");
    p.texts.push(TextItem {
        size_mm: f64::INFINITY,
        ..p.texts[0].clone()
    });
    let mut huge = page(1e9, 1e12, "huge");
    huge.paths[1].points[2] = DVec2::new(1e300, -1e300);
    huge.texts[0].pos = DVec2::new(1e300, 5.0);
    let bytes = write_pdf(&[p, huge], &colours, f64::NAN);
    let d = Document::load_mem(&bytes).expect("parse");
    assert_eq!(d.get_pages().len(), 2);
    let mb = media_box(&d, d.get_pages()[&2]);
    assert!(
        (mb[2] - 5080.0 * PT_PER_MM).abs() < 0.1,
        "clamped to the PDF limit: {mb:?}"
    );
    let empty = write_pdf(&[], &colours, 0.2);
    assert_eq!(
        Document::load_mem(&empty).expect("parse").get_pages().len(),
        0
    );
}

/// The default tile's net nested on A4 (above the footer band, first page), drawn like a
/// print sheet: outlines, light tabs, dashed folds, edge numbers.
fn example_sheet() -> Drawing {
    let tile = Tile::new(&TileParams::default()).expect("tile");
    let net = unfold(&tile.scaled(), &UnfoldOptions::default())
        .expect("unfold")
        .net;
    let piece = &net.pieces[0];
    let outline: Vec<DVec2> = piece_outline(piece).expect("one region").outer;
    let (w, h, margin) = (210.0, 297.0, 10.0);
    let parts: Vec<_> = (0..2)
        .map(|i| wovenfold::sheets::nest::Part {
            id: format!("tile-{i}"),
            outline: outline.clone(),
        })
        .collect();
    let opts = NestOptions {
        sheet_w_mm: w,
        sheet_h_mm: h - FOOTER_MM,
        margin_mm: margin,
        spacing_mm: 2.0,
        free_rotation: true,
    };
    let nesting = nest(&parts, &opts).expect("nest");
    let mut d = Drawing {
        width_mm: w,
        height_mm: h,
        title: "wovenfold example".into(),
        profile: "print".into(),
        paths: vec![],
        texts: vec![],
    };
    for pl in nesting.placed.iter().filter(|p| p.sheet == 0) {
        let map = |pts: &[DVec2]| pts.iter().map(|&q| pl.to_sheet(q)).collect::<Vec<_>>();
        for t in &piece.tabs {
            d.paths.push(PathItem {
                op: Operation::TabFill,
                points: map(&t.polygon),
                closed: true,
                filled: true,
                style: LineStyle::Solid,
                part: None,
            });
        }
        d.paths.push(PathItem {
            op: Operation::OuterCut,
            points: map(&outline),
            closed: true,
            filled: false,
            style: LineStyle::Solid,
            part: None,
        });
        for f in &net.folds {
            let (op, style) = match f.kind {
                FoldKind::Mountain => (
                    Operation::FoldMountain,
                    LineStyle::DashDot {
                        dash_mm: 3.0,
                        gap_mm: 1.5,
                    },
                ),
                FoldKind::Valley => (
                    Operation::FoldValley,
                    LineStyle::Dashed {
                        dash_mm: 3.0,
                        gap_mm: 1.5,
                    },
                ),
            };
            d.paths.push(PathItem {
                op,
                points: map(&[f.a, f.b]),
                closed: false,
                filled: false,
                style,
                part: None,
            });
        }
        for c in &net.cuts {
            let m = pl.to_sheet((c.a + c.b) / 2.0);
            d.texts.push(TextItem {
                op: Operation::Etch,
                pos: m,
                size_mm: 2.5,
                rotate_deg: 0.0,
                anchor: Anchor::Middle,
                text: c.label.to_string(),
                part: None,
            });
        }
    }
    d
}

#[test]
fn example_sheet_stays_above_the_footer() {
    let d = example_sheet();
    let outlines = d
        .paths
        .iter()
        .filter(|p| p.op == Operation::OuterCut)
        .count();
    // The writer's furniture takes the bottom margin and the footer band (20 mm): one
    // 266.8 mm net fits above it, the second goes to another page.
    assert_eq!(
        outlines, 1,
        "one default net on the first A4 page above the footer"
    );
    for p in &d.paths {
        assert!(
            p.points
                .iter()
                .all(|q| q.y <= d.height_mm - PAGE_MARGIN_MM - FOOTER_MM + 1e-9),
            "content stays above the footer"
        );
    }
}

/// Writes `target/pdf-example.pdf` and, if pdftoppm is installed, renders it to
/// `target/pdf-example.png` (run with `--ignored`, then look at the PNG).
#[test]
#[ignore = "writes files and needs pdftoppm (poppler-utils) to render"]
fn render_example() {
    let bytes = write_pdf(&[example_sheet()], &colours, 0.2);
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target");
    let pdf = dir.join("pdf-example.pdf");
    std::fs::write(&pdf, bytes).expect("write pdf");
    let status = std::process::Command::new("pdftoppm")
        .args(["-png", "-r", "60", "-singlefile"])
        .arg(&pdf)
        .arg(dir.join("pdf-example"))
        .status();
    match status {
        Ok(s) => assert!(s.success(), "pdftoppm failed"),
        Err(e) => eprintln!("pdftoppm not available ({e}): {} written", pdf.display()),
    }
}
