//! The assembly instructions (`assembly.pdf`): everything a builder needs to get from a stack
//! of cut parts to the finished object, on A4 or Letter pages at true scale.
//!
//! A consumer of the weave layouts, the nets and the cut-sheet report, drawn with
//! [`crate::render`]:
//! - [`cover`]: the finished object pictured, the job's parameters, the bill of materials
//!   (tiles per type with their labels and the sheets they are cut from, magnets, glue) and
//!   the print-scale check;
//! - [`fold`]: per tile type, the net beside the folded tile, mountain and valley folds, the
//!   seams (edge numbers as on the cut sheets) in gluing order, the last seam that closes it;
//! - [`map`]: the pattern map (top view of the grid, over/under per cell, row and column
//!   numbers, type and orientation glyph per tile);
//! - [`steps`]: the assembly row by row (ring by ring on a cylinder), what is built in grey,
//!   the new tiles in colour with their sliding direction, how each is turned, parts counts;
//! - [`page`]: paper, margins, headings, footers (job, parameters, page i / n).
//!
//! Without a weave (a one-tile job) the document is the folding guide: cover and folding.

pub mod cover;
pub mod fold;
pub mod map;
pub mod order;
pub mod page;
pub mod steps;
pub mod turn;

use crate::mesh::Mesh;
use crate::net::Net;
use crate::render::Canvas;
use crate::weave::Weave;
pub use page::{A4, LETTER, Paper};

/// One tile type of the kit.
#[derive(Debug, Clone)]
pub struct KitType<'a> {
    /// Its label (A, B, ...; "tile" for a one-tile job).
    pub label: String,
    /// The mesh the net's face indices refer to (mm, the type's own frame).
    pub mesh: &'a Mesh,
    /// Its net.
    pub net: &'a Net,
    /// Number of copies to cut and fold.
    pub count: usize,
    /// Sheet numbers (1-based, sorted, distinct) its parts are cut from; empty when no sheets
    /// were made.
    pub sheets: Vec<usize>,
    /// The label of the type whose mirror image it is.
    pub mirror_of: Option<String>,
}

/// Magnets of the kit, as far as they are known.
#[derive(Debug, Clone, PartialEq)]
pub struct MagnetInfo {
    /// Disc diameter (mm).
    pub diameter_mm: f64,
    /// Disc height (mm).
    pub height_mm: f64,
    /// Magnets in the whole object.
    pub count: usize,
}

/// Everything the instructions are made from.
#[derive(Debug, Clone)]
pub struct Kit<'a> {
    /// The job's name (its file name, or "default job").
    pub job: String,
    /// The job's parameters in one line (tile, grid, material).
    pub params: String,
    /// Longer parameter lines for the cover.
    pub params_lines: Vec<String>,
    /// The paper.
    pub paper: Paper,
    /// The material name.
    pub material: String,
    /// The weave, if any.
    pub weave: Option<&'a Weave>,
    /// The tile types.
    pub types: Vec<KitType<'a>>,
    /// Magnets, when computed.
    pub magnets: Option<MagnetInfo>,
}

/// The pages of the instructions.
pub fn pages(kit: &Kit) -> Vec<Canvas> {
    let title = match kit.weave {
        Some(w) => format!(
            "wovenfold assembly: {} {} {} x {}",
            w.spec.layout.name(),
            w.spec.pattern.spec,
            w.spec.cols,
            w.spec.rows
        ),
        None => "wovenfold folding guide".to_string(),
    };
    let mut doc = page::Doc::new(kit.paper, &title, &kit.job, &kit.params);
    // Sections first (page numbers start at 2), the cover with its contents list last.
    let mut contents: Vec<(String, usize, usize)> = Vec::new();
    let mut section = |doc: &mut page::Doc, name: &str, f: &dyn Fn(&mut page::Doc)| {
        let first = doc.pages.len() + 2;
        f(doc);
        let last = doc.pages.len() + 1;
        if last >= first {
            contents.push((name.to_string(), first, last));
        }
    };
    for t in &kit.types {
        section(&mut doc, &format!("Folding tile {}", t.label), &|d| {
            fold::fold_page(d, kit, t)
        });
    }
    if let Some(w) = kit.weave {
        section(&mut doc, "Pattern map", &|d| map::map_page(d, kit, w));
        section(&mut doc, "Assembly, step by step", &|d| {
            steps::step_pages(d, kit, w)
        });
        section(&mut doc, "Magnets", &|d| steps::magnet_page(d, kit));
    }
    let body = std::mem::take(&mut doc.pages);
    cover::cover(&mut doc, kit, &contents);
    doc.pages.extend(body);
    doc.finish()
}

/// `assembly.pdf`: the pages as a deterministic PDF.
pub fn assembly_pdf(kit: &Kit) -> Vec<u8> {
    crate::render::pdf::canvases_pdf(&pages(kit))
}
