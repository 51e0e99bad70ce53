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
//! - [`guide`]: the magnet guide (pockets drawn on each folded type with the pole that faces
//!   out, as marked on the nets; the pole check with a test magnet; safety);
//! - [`order`]: the buildable order and its sweep check;
//! - [`page`]: paper, margins, headings, footers (job, parameters, page i / n).
//!
//! Without a weave (a one-tile job) the document is the folding guide: cover and folding.

pub mod cover;
pub mod fold;
pub mod guide;
pub mod map;
pub mod order;
pub mod page;
pub mod steps;
pub mod turn;

use crate::mesh::Mesh;
use crate::net::Net;
use crate::render::Canvas;
use crate::weave::Weave;
use glam::DVec3;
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

impl KitType<'_> {
    /// The name printed on its parts on the cut sheets (before ` #copy`): the net's name (the
    /// label and the tile's parameters, `warp a0.8 b0.5 n0 50mm`), else the label; the same rule
    /// as `sheets::compose::part_label_text`.
    pub fn part_name(&self) -> &str {
        let n = self.net.name.trim();
        if n.is_empty() { &self.label } else { n }
    }
}

/// One magnet pocket of a tile type, in the type's frame (the mesh of `Weave::types`).
#[derive(Debug, Clone, PartialEq)]
pub struct KitPocket {
    /// Index into `Weave::types`.
    pub type_index: usize,
    /// Centre of the pocket's circle on the tile face (mm, type frame).
    pub centre: DVec3,
    /// Outward normal of the face.
    pub normal: DVec3,
    /// True when the magnet's N pole faces out of the tile.
    pub north_out: bool,
}

/// The magnets of the kit, from the same plan `magnets.json` is written from.
#[derive(Debug, Clone, PartialEq)]
pub struct MagnetInfo {
    /// Disc diameter (mm).
    pub diameter_mm: f64,
    /// Disc height (mm).
    pub height_mm: f64,
    /// Magnets in the whole object (the length of `magnets.json`'s list).
    pub count: usize,
    /// Touching magnet pairs (`magnets.json`'s `contacts`).
    pub contacts: usize,
    /// Depth of the magnet's outer face behind the tile face (mm).
    pub recess_mm: f64,
    /// Every pocket of every type.
    pub pockets: Vec<KitPocket>,
}

impl MagnetInfo {
    /// The kit's magnets from a proven plan.
    pub fn from_plan(p: &crate::magnets::MagnetPlan) -> Self {
        Self {
            diameter_mm: p.spec.diameter_mm,
            height_mm: p.spec.height_mm,
            count: p.magnets.len(),
            contacts: p.touching_pairs(),
            recess_mm: p.spec.recess_mm,
            pockets: p
                .pockets
                .iter()
                .map(|k| KitPocket {
                    type_index: k.type_index,
                    centre: k.centre,
                    normal: k.normal,
                    north_out: k.north_out,
                })
                .collect(),
        }
    }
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
    /// The magnets; `None` for a kit made without them (`magnets = false`, `--no-magnets`)
    /// or without a weave.
    pub magnets: Option<MagnetInfo>,
}

/// "planar plain weave, 4 x 4 cells": the layout, pattern and grid of a weave.
pub fn layout_name(w: &Weave) -> String {
    format!(
        "{} {} weave, {} x {} cells",
        w.spec.layout.name(),
        w.spec.pattern.spec,
        w.spec.cols,
        w.spec.rows
    )
}

/// The pages of the instructions.
pub fn pages(kit: &Kit) -> Vec<Canvas> {
    let title = match kit.weave {
        Some(w) => format!("wovenfold assembly: {}", layout_name(w)),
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
        section(&mut doc, "Magnets", &|d| guide::magnet_pages(d, kit, w));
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
