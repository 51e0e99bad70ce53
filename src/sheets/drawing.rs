//! The drawing model shared by every sheet writer: a sheet is a page of a given size in mm
//! holding paths and texts, each on a named operation layer. SVG and PDF writers render a
//! [`Drawing`]; they never look at nets.
//!
//! Coordinates are mm with the origin at the sheet's top-left corner and y pointing DOWN (the
//! SVG convention); the PDF writer flips y.

use glam::DVec2;
use serde::Serialize;

/// What a layer is for. Laser software maps each to an operation through its colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Operation {
    /// Engraving / etching of labels and numbers (done first).
    Etch,
    /// Magnet pocket marks (a circle and the pole letter, etched or printed), on the side of
    /// the sheet that ends inside the tile: the mirrored back sheet (see `sheets::kit`).
    PocketMark,
    /// Score or perforation of mountain folds.
    FoldMountain,
    /// Score or perforation of valley folds.
    FoldValley,
    /// Score or perforation of glue-tab hinges (they fold like mountains, on their own layer).
    TabHinge,
    /// Holes and inner outlines (cut before the outer outlines).
    InnerCut,
    /// Outer outlines of parts, tabs included (cut last, parts drop out).
    OuterCut,
    /// Information that must never be cut or engraved (legend, reference bar label, notes).
    Annotation,
    /// Light fill of glue tabs (print profile only).
    TabFill,
}

impl Operation {
    /// All operations in cut order (etch and score first, inner cuts, outer cuts last), then
    /// the never-cut layers.
    pub const ORDER: [Operation; 9] = [
        Operation::Etch,
        Operation::PocketMark,
        Operation::FoldMountain,
        Operation::FoldValley,
        Operation::TabHinge,
        Operation::InnerCut,
        Operation::OuterCut,
        Operation::TabFill,
        Operation::Annotation,
    ];

    /// Stable id used for SVG groups.
    pub fn id(self) -> &'static str {
        match self {
            Operation::Etch => "etch",
            Operation::PocketMark => "pocket-mark",
            Operation::FoldMountain => "fold-mountain",
            Operation::FoldValley => "fold-valley",
            Operation::TabHinge => "tab-hinge",
            Operation::InnerCut => "inner-cut",
            Operation::OuterCut => "outer-cut",
            Operation::Annotation => "annotation",
            Operation::TabFill => "tab-fill",
        }
    }
}

/// Line style of a path (the writer turns it into stroke attributes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum LineStyle {
    /// A solid line.
    Solid,
    /// A printed dashed line (print profile only; laser profiles use real dash geometry).
    Dashed { dash_mm: f64, gap_mm: f64 },
    /// A printed dash-dot line (print profile only).
    DashDot { dash_mm: f64, gap_mm: f64 },
}

/// A polyline or polygon on a layer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PathItem {
    /// The layer.
    pub op: Operation,
    /// Points in mm (sheet coordinates, y down).
    pub points: Vec<DVec2>,
    /// True for a closed outline.
    pub closed: bool,
    /// Filled (only tab fills and the reference bar in print; never in laser cut layers).
    pub filled: bool,
    /// Line style.
    pub style: LineStyle,
    /// The part it belongs to (for grouping), if any.
    pub part: Option<String>,
}

impl PathItem {
    /// A path that belongs to no part (sheet furniture: footer, legend, reference bar).
    pub fn sheet(
        op: Operation,
        points: Vec<DVec2>,
        closed: bool,
        filled: bool,
        style: LineStyle,
    ) -> Self {
        Self {
            op,
            points,
            closed,
            filled,
            style,
            part: None,
        }
    }

    /// A solid, unfilled path on the annotation layer (never cut) that belongs to no part.
    pub fn note(points: Vec<DVec2>, closed: bool) -> Self {
        Self::sheet(
            Operation::Annotation,
            points,
            closed,
            false,
            LineStyle::Solid,
        )
    }
}

/// Horizontal anchoring of a text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Anchor {
    /// Text starts at the position.
    Start,
    /// Text is centred on the position.
    Middle,
}

/// A text on a layer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TextItem {
    /// The layer.
    pub op: Operation,
    /// Baseline anchor position in mm (y down).
    pub pos: DVec2,
    /// Font size (cap height about 0.7 of it) in mm.
    pub size_mm: f64,
    /// Rotation in degrees, clockwise on the sheet (y down).
    pub rotate_deg: f64,
    /// Anchoring.
    pub anchor: Anchor,
    /// The text (ASCII; PDF built-in fonts cannot show other characters).
    pub text: String,
    /// The part it belongs to, if any.
    pub part: Option<String>,
}

impl TextItem {
    /// An upright note on the annotation layer that belongs to no part.
    pub fn note(pos: DVec2, size_mm: f64, anchor: Anchor, text: &str) -> Self {
        Self {
            op: Operation::Annotation,
            pos,
            size_mm,
            rotate_deg: 0.0,
            anchor,
            text: text.to_string(),
            part: None,
        }
    }
}

/// One sheet (page) of the output.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Drawing {
    /// Sheet width in mm.
    pub width_mm: f64,
    /// Sheet height in mm.
    pub height_mm: f64,
    /// Title (document title, shown in the file's metadata).
    pub title: String,
    /// Name of the colour profile the layers are to be coloured with.
    pub profile: String,
    /// Paths, in drawing order.
    pub paths: Vec<PathItem>,
    /// Texts, in drawing order.
    pub texts: Vec<TextItem>,
}

impl Drawing {
    /// An empty sheet of `width_mm` x `height_mm` with its title and colour profile.
    pub fn blank(width_mm: f64, height_mm: f64, title: &str, profile: &str) -> Self {
        Self {
            width_mm,
            height_mm,
            title: title.to_string(),
            profile: profile.to_string(),
            paths: Vec::new(),
            texts: Vec::new(),
        }
    }
}
