//! Kit pages as a person who prints, cuts and folds uses them: the printed PDF keeps the
//! legend, the 100 mm bar, the parameters and "print at 100 %" on every page and claims no
//! PDF/X; nets larger than the sheet are split along folds into pieces that fit, with a tab on
//! every new seam; the default kit is one A4 sheet.

use lopdf::{Document, Object};
use std::path::Path;
use std::process::Command;
use wovenfold::net::Net;
use wovenfold::sheets::compose::ComposeOptions;
use wovenfold::sheets::kit::{SheetFiles, SheetsRequest, make_sheets};
use wovenfold::unfold::{UnfoldOptions, unfold};
use wovenfold::{Tile, TileParams};

fn net(size_mm: f64) -> Net {
    let p = TileParams {
        size_mm,
        ..TileParams::default()
    };
    let tile = Tile::new(&p).expect("tile");
    unfold(&tile.scaled(), &UnfoldOptions::default())
        .expect("unfold")
        .net
}

fn request(net: Net, copies: usize, profile: &str) -> SheetsRequest {
    SheetsRequest {
        nets: vec![("tile".into(), net, copies)],
        material: "cardstock-300gsm".into(),
        sheet: "A4".into(),
        profile: profile.into(),
        catalogues: Vec::new(),
        title: "wovenfold tile a=0.8 b=0.5".into(),
        params_text: vec!["a=0.8 b=0.5 limit x0 cell 50 mm".into()],
        pdf: true,
        valleys_from_back: false,
        options: ComposeOptions::default(),
    }
}

/// Text of every page of the PDF.
fn page_texts(pdf: &[u8]) -> Vec<String> {
    let d = Document::load_mem(pdf).expect("the PDF parses");
    d.get_pages()
        .keys()
        .map(|&no| d.extract_text(&[no]).expect("text"))
        .collect()
}

fn assert_print_ready(files: &SheetFiles) {
    let pdf = files.pdf.as_ref().expect("a PDF");
    let texts = page_texts(pdf);
    assert!(!texts.is_empty());
    for (i, t) in texts.iter().enumerate() {
        for want in [
            "print at 100 %",
            "100 mm",
            "valley fold",
            "mountain fold",
            "glue tab",
            "cut",
            "a=0.8 b=0.5",
        ] {
            assert!(t.contains(want), "page {} lacks {want:?}: {t:?}", i + 1);
        }
    }
    // No false PDF/X claim; the only font is the standard Helvetica, declared as a Type 1
    // base-14 font.
    let raw = String::from_utf8_lossy(pdf);
    assert!(!raw.contains("GTS_PDFX"), "PDF/X claimed");
    let d = Document::load_mem(pdf).unwrap();
    let mut fonts = 0;
    for (_, obj) in d.objects.iter() {
        if let Object::Dictionary(dict) = obj
            && dict.get(b"Type").ok().and_then(|t| t.as_name().ok()) == Some(b"Font".as_slice())
        {
            fonts += 1;
            assert_eq!(dict.get(b"Subtype").unwrap().as_name().unwrap(), b"Type1");
            assert_eq!(
                dict.get(b"BaseFont").unwrap().as_name().unwrap(),
                b"Helvetica"
            );
        }
    }
    assert_eq!(fonts, 1);
}

#[test]
fn a4_print_of_two_tiles_keeps_legend_bar_and_note_on_every_page() {
    let files = make_sheets(&request(net(50.0), 2, "print")).expect("sheets");
    assert_print_ready(&files);
}

#[test]
fn the_pdf_of_a_laser_job_is_drawn_for_print() {
    let files = make_sheets(&request(net(50.0), 2, "boxes")).expect("sheets");
    assert_print_ready(&files);
    // Black 0.2 mm lines: the print profile's, not the laser hairline.
    let d = Document::load_mem(files.pdf.as_ref().unwrap()).unwrap();
    for (_, id) in d.get_pages() {
        let content = d.get_and_decode_page_content(id).unwrap();
        let widths: Vec<f32> = content
            .operations
            .iter()
            .filter(|op| op.operator == "w")
            .map(|op| op.operands[0].as_float().unwrap())
            .collect();
        assert!(
            widths.iter().all(|w| (w - 0.2 * 72.0 / 25.4).abs() < 1e-3),
            "{widths:?}"
        );
        for op in content.operations.iter().filter(|op| op.operator == "RG") {
            let c: Vec<f32> = op.operands.iter().map(|o| o.as_float().unwrap()).collect();
            assert_eq!(c, vec![0.0, 0.0, 0.0], "stroke colour");
        }
    }
}

#[test]
fn a_100_mm_cell_is_split_to_fit_a4() {
    for size in [100.0, 90.0] {
        let files = make_sheets(&request(net(size), 1, "boxes")).expect("a 100 mm cell builds");
        let n = &files.nets[0];
        assert!(n.pieces.len() > 1, "split into pieces");
        wovenfold::net::validate(n).expect("the split net is valid");
        for p in &files.report.parts {
            assert!(p.sheet < files.report.sheets);
        }
        // Every seam between two pieces has a tab on exactly one side and the same label.
        let mut between = 0;
        for c in &n.cuts {
            let other = n
                .cuts
                .iter()
                .find(|d| d.edge == c.edge && (d.piece, d.face) != (c.piece, c.face))
                .expect("both sides of every cut");
            assert_eq!(c.label, other.label);
            if c.piece != other.piece && c.piece < other.piece {
                between += 1;
                let tabs = n
                    .pieces
                    .iter()
                    .flat_map(|p| p.tabs.iter())
                    .filter(|t| t.edge == c.edge)
                    .count();
                assert_eq!(tabs, 1, "seam {} has {tabs} tabs", c.label);
            }
        }
        assert!(between >= 1);
        assert!(
            files.report.notes.iter().any(|s| s.contains("split along")),
            "{:?}",
            files.report.notes
        );
        assert_print_ready(&files);
    }
}

#[test]
fn a_split_net_has_every_part_inside_the_margins() {
    let mut req = request(net(100.0), 1, "boxes");
    req.pdf = false;
    let files = make_sheets(&req).expect("sheets");
    // Parse the outer cuts back out of the composed drawings through the SVG: every
    // coordinate of the outer-cut layer is inside [10, 200] x [10, 287].
    for svg in &files.svgs {
        let start = svg.find("id=\"outer-cut\"").expect("outer cut layer");
        let end = svg[start..]
            .find("</g>\n</g>")
            .map_or(svg.len(), |e| start + e);
        let layer = &svg[start..end];
        let mut nums = Vec::new();
        for d in layer.split(" d=\"").skip(1) {
            let d = &d[..d.find('"').unwrap()];
            nums.extend(
                d.split([' ', 'M', 'L', 'Z'])
                    .filter(|s| !s.is_empty())
                    .map(|s| s.parse::<f64>().unwrap()),
            );
        }
        assert!(!nums.is_empty());
        for xy in nums.chunks(2) {
            assert!(
                (10.0 - 1e-6..=200.0 + 1e-6).contains(&xy[0])
                    && (10.0 - 1e-6..=287.0 + 1e-6).contains(&xy[1]),
                "{xy:?} outside the margins"
            );
        }
    }
}

#[test]
fn the_default_kit_is_one_a4_sheet() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_wovenfold"))
        .args(["build", "-o"])
        .arg(dir.path())
        .output()
        .expect("run");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["sheets"]["sheets"], 1, "{}", summary["sheets"]);
    assert_eq!(summary["sheets"]["sheet"], "A4");
    assert_eq!(summary["sheets"]["parts"], 2);
    assert!(dir.path().join("sheet-01.svg").exists());
    assert!(!dir.path().join("sheet-02.svg").exists());
    // The cell is two STL files that importers keep apart.
    assert!(dir.path().join("cell-warp.stl").exists() && dir.path().join("cell-weft.stl").exists());
    assert!(!Path::new(&dir.path().join("cell.stl")).exists());
    let pdf = std::fs::read(dir.path().join("sheets.pdf")).unwrap();
    for t in page_texts(&pdf) {
        assert!(
            t.contains("print at 100 %") && t.contains("100 mm"),
            "{t:?}"
        );
    }
}

/// The etched texts of the `etch` layer of a laser sheet (edge-match numbers and part labels).
fn etch_texts(svg: &str) -> Vec<String> {
    let layer = "inkscape:groupmode=\"layer\"";
    let Some(start) = svg
        .find(&format!(" id=\"etch\" {layer}"))
        .map(|s| s + 10 + layer.len())
    else {
        return Vec::new();
    };
    // The layer ends where the next layer starts.
    let end = svg[start..].find(layer).map_or(svg.len(), |e| start + e);
    svg[start..end]
        .split("<text ")
        .skip(1)
        .filter_map(|t| {
            let t = &t[t.find('>')? + 1..];
            Some(t[..t.find('<')?].to_string())
        })
        .collect()
}

#[test]
fn the_seams_of_a_split_net_are_numbered_on_both_sides() {
    // A 100 mm cell does not fit US Letter in one piece: the new seams must be etched on
    // both of their sides like every other seam, or the folder cannot tell which edges meet.
    let mut req = request(net(100.0), 2, "boxes");
    req.sheet = "Letter".into();
    req.pdf = false;
    let files = make_sheets(&req).expect("sheets");
    let n = &files.nets[0];
    assert!(n.pieces.len() > 1, "split into pieces");
    let max_label = n.cuts.iter().map(|c| c.label).max().unwrap();
    let numbers: Vec<usize> = n.seams.iter().map(|s| s.number).collect();
    assert_eq!(
        numbers,
        (1..=max_label).collect::<Vec<_>>(),
        "every label a seam"
    );
    for s in &n.seams {
        for side in &s.sides {
            assert!(side.iter().all(|&i| n.cuts[i].label == s.number));
        }
    }
    let texts: Vec<String> = files.svgs.iter().flat_map(|s| etch_texts(s)).collect();
    for s in &n.seams {
        let count = texts.iter().filter(|t| **t == s.text).count();
        assert_eq!(
            count,
            2 * 2,
            "seam {} etched {count} times on 2 copies",
            s.text
        );
    }
}
