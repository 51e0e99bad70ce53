//! Composition: nets, material, sheet and colour profile in; one [`Drawing`] per sheet and a
//! report out.
//!
//! Every copy of every piece becomes a part whose outline is the kerf-compensated union of its
//! faces and tabs ([`super::kerf`]); [`nest::nest`] packs the parts (free rotation on). Per part:
//!
//! - outer cut: the compensated outer ring (closed); inner cuts: compensated holes, plus
//!   *slits*, cut edges that the union swallowed because both sides touch (open lines);
//! - folds (net folds and tab hinges, which fold like mountains): on laser profiles real dash
//!   geometry, one open 2-point path per dash ([`dash_intervals`]), mountain and valley on
//!   their own layers (a second colour for valleys; scoring valleys from the back is left to
//!   the operator, who can export the valley layer mirrored); on print profiles one solid
//!   2-point path per fold with [`LineStyle::Dashed`] (valley) or [`LineStyle::DashDot`]
//!   (mountain), and light tab fills;
//! - etch: edge-match numbers on both sides of every glued seam ([`seam_labels`]), inside the
//!   face next to the edge, along it and upright where possible; a part label;
//! - pocket marks ([`marks`], with [`compose_with_pockets`]): a circle of the magnet's
//!   diameter and the pole letter per pocket, on their own layer (moved to the back of the
//!   sheet by `sheets::kit`: the inside of the tile), or for materials thicker than
//!   [`marks::HOLES_ABOVE_MM`] the pocket cut as a kerf-compensated hole (inner cut);
//! - annotation: the reference bar, the job's key parameters and (print) the legend, in a band
//!   below the parts (or in a free spot when a part needs the full height).
//!
//! Print profiles use no kerf (paper is cut by hand). Output is deterministic: inputs are
//! walked in order, no clocks, no hash-order iteration.

mod dashes;
mod draw;
mod fit;
mod footer;
mod labels;
pub mod marks;
mod piece;

pub use dashes::{MIN_DASH_MM, dash_intervals, valley_dash_intervals};
pub use draw::oriented_text;
pub use footer::{BAR_HEIGHT_MM, BAR_LENGTH_MM};
pub use labels::{
    LabelMode, PlacedLabel, Placement, RUN_CORNER_DEG, SeamLabel, match_text, place_labels,
    seam_labels,
};

pub use piece::{FOLD_WEB_MM, FoldLine, MIN_PART_LABEL_MM, fold_webs};

use super::drawing::{Drawing, LineStyle, Operation};
use super::kerf::KerfError;
use super::material::{ColourProfile, Material, SheetSize};
use super::nest::{self, NestError, NestOptions, Part, Placed};
use crate::net::Net;
use draw::draw_part;
use glam::DVec2;
use piece::{PieceGeom, piece_geom};

/// Default font size of edge-match numbers (mm, about 8.5 pt).
pub const DEFAULT_LABEL_MM: f64 = 3.0;
/// Smallest font size of an edge-match number (mm): also the smallest `label_mm` accepted.
pub const MIN_LABEL_MM: f64 = 2.5;
/// Default font size of part labels (mm).
pub const DEFAULT_PART_LABEL_MM: f64 = 4.0;
/// Dash and gap of printed fold lines (mm).
pub const PRINT_DASH_MM: f64 = 3.0;
/// Gap of printed fold lines (mm).
pub const PRINT_GAP_MM: f64 = 1.5;
/// Estimated advance of one character as a fraction of the font size (sans-serif digits and
/// lower case are about 0.55; a little more keeps estimates on the safe side).
pub const TEXT_ADVANCE_EM: f64 = 0.6;
/// Cap height as a fraction of the font size.
pub const CAP_HEIGHT_EM: f64 = 0.72;
/// Gap between an edge and the glyphs of its label, as a fraction of the font size.
pub const LABEL_GAP_EM: f64 = 0.35;
/// A cut side whose midpoint is farther than this (mm) from the union outline lies inside the
/// part and is cut as a slit.
pub const SLIT_TOL_MM: f64 = 1e-4;
/// Gap between the parts and the footer band (mm).
pub const FOOTER_GAP_MM: f64 = 3.0;
/// Most parts (copies times pieces) in one job.
pub const MAX_PARTS: usize = 10_000;

/// Layout settings, with defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComposeOptions {
    /// Spacing between parts (mm).
    pub spacing_mm: f64,
    /// Allow free rotation angles in nesting (quarter turns are always allowed).
    pub free_rotation: bool,
    /// Font size of edge-match numbers (mm).
    pub label_mm: f64,
    /// Font size of part labels (mm).
    pub part_label_mm: f64,
    /// Where the edge-match numbers go.
    pub labels: LabelMode,
}

impl Default for ComposeOptions {
    fn default() -> Self {
        Self {
            spacing_mm: nest::DEFAULT_SPACING_MM,
            free_rotation: true,
            label_mm: DEFAULT_LABEL_MM,
            part_label_mm: DEFAULT_PART_LABEL_MM,
            labels: LabelMode::Faces,
        }
    }
}

/// A cut-file job.
#[derive(Debug, Clone, PartialEq)]
pub struct ComposeInput {
    /// (tile name, its net, number of copies); names must be unique.
    pub nets: Vec<(String, Net, usize)>,
    /// The material.
    pub material: Material,
    /// The sheet.
    pub sheet: SheetSize,
    /// The colour profile.
    pub profile: ColourProfile,
    /// Title, shown on every sheet.
    pub title: String,
    /// The job's key parameters, one line each (shown on every sheet).
    pub params_text: Vec<String>,
    /// Layout settings.
    pub options: ComposeOptions,
}

/// Where one part went.
#[derive(Debug, Clone, PartialEq)]
pub struct PartReport {
    /// Part id (also its SVG group id suffix).
    pub id: String,
    /// Tile name.
    pub tile: String,
    /// Index into [`ComposeInput::nets`].
    pub net: usize,
    /// Copy number (1-based).
    pub copy: usize,
    /// Piece of the net.
    pub piece: usize,
    /// Sheet (0-based).
    pub sheet: usize,
    /// The placement (net coordinates to sheet coordinates).
    pub placed: Placed,
    /// Area of the compensated outline (mm^2).
    pub area_mm2: f64,
}

/// What composition produced.
#[derive(Debug, Clone, PartialEq)]
pub struct ComposeReport {
    /// Number of sheets.
    pub sheets: usize,
    /// Per sheet: area of the compensated parts / area of the whole sheet (0..1).
    pub utilisation: Vec<f64>,
    /// Every part, in input order (tile, copy, piece).
    pub parts: Vec<PartReport>,
    /// Kerf used for compensation (mm; 0 on print profiles).
    pub kerf_mm: f64,
    /// Folds (per part) too short for any dash (see [`dash_intervals`]).
    pub folds_without_dashes: usize,
    /// Slits cut inside parts (per part).
    pub slits: usize,
    /// Gaps between flaps narrower than the kerf, closed by compensation (per part): the
    /// waste behind is cut as a hole, the flaps stay joined by a sliver to part by hand.
    pub closed_gaps: usize,
    /// Magnet pockets drawn as marks (per part).
    pub pocket_marks: usize,
    /// Magnet pockets cut as holes (per part).
    pub pocket_holes: usize,
    /// Notes for the user (fallbacks taken).
    pub notes: Vec<String>,
}

/// Drawings and report.
#[derive(Debug, Clone, PartialEq)]
pub struct Composition {
    /// One drawing per sheet (a printed sheet without room for its legend is followed by a
    /// page holding it).
    pub drawings: Vec<Drawing>,
    /// The nets as drawn, in input order: the input's, or split to fit the sheet (see
    /// [`ComposeReport::notes`]); part piece numbers refer to these.
    pub nets: Vec<Net>,
    /// The report.
    pub report: ComposeReport,
}

/// Why a job cannot be composed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ComposeError {
    /// No copy of anything.
    #[error("nothing to compose: no net with at least one copy and one piece")]
    Nothing,
    /// Two nets share a name (part ids would clash).
    #[error("tile name {name:?} is used twice (as {id:?} in part ids)")]
    DuplicateTile {
        /// The name.
        name: String,
        /// Its id form.
        id: String,
    },
    /// A net refers to a piece it does not have.
    #[error("net {tile:?}: {what} refers to piece {piece}, but the net has {pieces} pieces")]
    BadNet {
        /// The tile.
        tile: String,
        /// "fold 3", "cut 7".
        what: String,
        /// The piece index.
        piece: usize,
        /// Pieces in the net.
        pieces: usize,
    },
    /// An option is out of range.
    #[error("{name} = {value} is out of range: expected {range}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// The value.
        value: f64,
        /// The range.
        range: &'static str,
    },
    /// The outline of a piece cannot be built or compensated.
    #[error("piece {piece} of tile {tile:?}: {source}")]
    Kerf {
        /// The tile.
        tile: String,
        /// The piece.
        piece: usize,
        /// What went wrong.
        source: KerfError,
    },
    /// A piece does not fit on the sheet.
    #[error(
        "piece {part:?} ({part_w_mm:.1} x {part_h_mm:.1} mm) does not fit on sheet {sheet:?} \
         ({sheet_w_mm} x {sheet_h_mm} mm, {usable_w_mm:.1} x {usable_h_mm:.1} mm inside the \
         margins) in any rotation: choose a larger sheet or a smaller tile"
    )]
    PieceTooLarge {
        /// The part id.
        part: String,
        /// Bounding box width of the compensated outline (mm).
        part_w_mm: f64,
        /// Bounding box height (mm).
        part_h_mm: f64,
        /// The sheet's name.
        sheet: String,
        /// Sheet width (mm).
        sheet_w_mm: f64,
        /// Sheet height (mm).
        sheet_h_mm: f64,
        /// Width inside the margins (mm).
        usable_w_mm: f64,
        /// Height inside the margins (mm).
        usable_h_mm: f64,
    },
    /// Nesting failed otherwise.
    #[error(transparent)]
    Nest(NestError),
}

/// "Warp tile" -> "warp-tile": characters safe in SVG ids.
fn id_form(name: &str) -> String {
    let s: String = name
        .trim()
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    if s.is_empty() { "tile".into() } else { s }
}

/// The part label: the net's name (the tile's label and parameters, `warp a0.8 b0.5 n0 50mm`)
/// or else the tile name, the copy number and, for nets of several pieces, the piece.
pub fn part_label_text(tile: &str, net: &Net, copy: usize, piece: usize, pieces: usize) -> String {
    let name = if net.name.trim().is_empty() {
        tile
    } else {
        net.name.trim()
    };
    let mut label = format!("{name} #{copy}");
    if pieces > 1 {
        label.push_str(&format!(" p{}", piece + 1));
    }
    label
}

/// Shortest decimal form of a length (at most 3 decimals): 0.2 -> "0.2", 0 -> "0".
pub fn fmt_mm(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

fn check_options(o: &ComposeOptions) -> Result<(), ComposeError> {
    let bad = |name, value, range| Err(ComposeError::InvalidOption { name, value, range });
    if !(o.label_mm.is_finite() && (MIN_LABEL_MM..=20.0).contains(&o.label_mm)) {
        return bad("label_mm", o.label_mm, "[2.5, 20] mm");
    }
    if !(o.part_label_mm.is_finite() && (MIN_PART_LABEL_MM..=50.0).contains(&o.part_label_mm)) {
        return bad("part_label_mm", o.part_label_mm, "[1.5, 50] mm");
    }
    Ok(())
}

/// One part to nest, with what it needs to be drawn.
struct Job<'a> {
    id: String,
    label: String,
    tile: &'a str,
    net: usize,
    copy: usize,
    piece: usize,
    geom: &'a PieceGeom,
    marks: &'a [marks::MarkLayout],
}

/// Composes the sheets of a job. Nothing is drawn unless everything fits.
pub fn compose(input: &ComposeInput) -> Result<Composition, ComposeError> {
    compose_with_pockets(input, &[])
}

/// [`compose`] with magnet pockets: `pockets[k]` are the marks of net `k` of the input (from
/// [`marks::pocket_marks`]; missing entries have none). They follow their faces when a piece
/// is split to fit the sheet, and edge-match numbers keep clear of them.
pub fn compose_with_pockets(
    input: &ComposeInput,
    pockets: &[Vec<marks::PocketMark>],
) -> Result<Composition, ComposeError> {
    check_options(&input.options)?;
    let original = input;
    let kerf_mm = if input.profile.print {
        0.0
    } else {
        input.material.kerf_mm
    };
    // Pieces that fit the sheet in no rotation are split along folds first (see [`fit`]);
    // the band is measured with the printed legend, so laser and print split alike.
    let usable_w = input.sheet.width_mm - 2.0 * input.sheet.margin_mm;
    let band = [false, true]
        .map(|print| {
            let kerf = if print { 0.0 } else { input.material.kerf_mm };
            let lines = sheet_lines(input, kerf, 98, 99, print);
            footer::block(&bar_label(kerf), &lines, Some(print_styles()), usable_w).h
        })
        .into_iter()
        .fold(0.0, f64::max);
    let (fitted, split_notes) = fit::fit_nets(input, band + FOOTER_GAP_MM);
    let input = &ComposeInput {
        nets: fitted,
        ..input.clone()
    };
    let holes = !input.profile.print && input.material.thickness_mm > marks::HOLES_ABOVE_MM;
    let layouts: Vec<Vec<marks::MarkLayout>> = input
        .nets
        .iter()
        .enumerate()
        .map(|(k, (_, net, _))| {
            let m = pockets
                .get(k)
                .map(|v| marks::remap(v, &original.nets[k].1, net))
                .unwrap_or_default();
            marks::layout_marks(net, &m, holes)
        })
        .collect();
    // Geometry per (net, piece), shared by the copies.
    let mut ids: Vec<String> = Vec::new();
    let mut geoms: Vec<Vec<PieceGeom>> = Vec::new();
    let mut label_notes: Vec<String> = Vec::new();
    for (ni, (tile, net, copies)) in input.nets.iter().enumerate() {
        let id = id_form(tile);
        if ids.contains(&id) {
            return Err(ComposeError::DuplicateTile {
                name: tile.clone(),
                id,
            });
        }
        ids.push(id);
        let pieces = net.pieces.len();
        let folds = net
            .folds
            .iter()
            .enumerate()
            .map(|(k, f)| ("fold", k, f.piece));
        let cuts = net
            .cuts
            .iter()
            .enumerate()
            .map(|(k, c)| ("cut", k, c.piece));
        if let Some((kind, k, piece)) = folds.chain(cuts).find(|(_, _, p)| *p >= pieces) {
            return Err(ComposeError::BadNet {
                tile: tile.clone(),
                what: format!("{kind} {k}"),
                piece,
                pieces,
            });
        }
        let g = if *copies == 0 {
            Vec::new()
        } else {
            // Part labels first (their longest text): the numbers keep clear of them.
            let o = &input.options;
            let part_labels: Vec<_> = (0..pieces)
                .map(|p| {
                    let text = part_label_text(tile, net, *copies, p, pieces);
                    piece::part_label(&net.pieces[p], &text, o.part_label_mm)
                })
                .collect();
            let mut reserved: Vec<_> = part_labels
                .iter()
                .enumerate()
                .filter_map(|(p, l)| l.map(|l| (p, l.glyph_box)))
                .collect();
            for m in &layouts[ni] {
                reserved.extend(m.bounds().into_iter().map(|b| (m.mark.piece, b)));
            }
            let labels = place_labels(net, seam_labels(net), o.label_mm, o.labels, &reserved);
            if labels.crowded > 0 {
                label_notes.push(format!(
                    "tile {tile:?}: {} edge-match number(s) found no free room of {} mm and are \
                     printed at the middle of their seam",
                    labels.crowded,
                    fmt_mm(MIN_LABEL_MM)
                ));
            }
            (0..pieces)
                .map(|p| piece_geom(net, p, kerf_mm, tile, &labels.labels, part_labels[p]))
                .collect::<Result<_, _>>()?
        };
        geoms.push(g);
    }
    let total: f64 = input
        .nets
        .iter()
        .zip(&geoms)
        .map(|((_, _, copies), g)| *copies as f64 * g.len() as f64)
        .sum();
    if total > MAX_PARTS as f64 {
        return Err(ComposeError::InvalidOption {
            name: "copies x pieces",
            value: total,
            range: "at most 10000 parts per job",
        });
    }
    let mut jobs: Vec<Job> = Vec::new();
    for (ni, (tile, net, copies)) in input.nets.iter().enumerate() {
        let multi = geoms[ni].len() > 1;
        for copy in 1..=*copies {
            for (piece, geom) in geoms[ni].iter().enumerate() {
                let mut id = format!("{}-{copy}", ids[ni]);
                if multi {
                    id.push_str(&format!("-p{}", piece + 1));
                }
                let label = part_label_text(tile, net, copy, piece, geoms[ni].len());
                jobs.push(Job {
                    id,
                    label,
                    tile,
                    net: ni,
                    copy,
                    piece,
                    geom,
                    marks: &layouts[ni],
                });
            }
        }
    }
    if jobs.is_empty() {
        return Err(ComposeError::Nothing);
    }
    let mut notes = split_notes;
    notes.extend(label_notes);
    for ((tile, _, copies), g) in input.nets.iter().zip(&geoms) {
        for (p, geom) in g.iter().enumerate().filter(|_| *copies > 0) {
            notes.extend(small_feature_notes(tile, p, geom, kerf_mm));
            let gaps = &geom.closed_gaps;
            let Some(first) = gaps.first() else {
                continue;
            };
            let by_hand: Vec<_> = gaps.iter().filter(|g| g.slit.is_none()).collect();
            let mut note = format!(
                "tile {tile:?} piece {p}: {} gap(s) between flaps narrower than the kerf {} mm \
                 (first near ({:.1}, {:.1}) in net coordinates): the waste behind is cut as a \
                 hole",
                gaps.len(),
                fmt_mm(kerf_mm),
                first.at.x,
                first.at.y
            );
            if by_hand.is_empty() {
                note.push_str(" and the gap as a slit");
            } else {
                note.push_str(&format!(
                    "; {} gap(s) found no slit and leave the flaps joined by a sliver: part \
                     them by hand",
                    by_hand.len()
                ));
            }
            notes.push(note);
        }
    }
    layout(input, &jobs, kerf_mm, notes)
}

/// Notes on features smaller than the kerf (see [`super::kerf::compensate`]).
fn small_feature_notes(tile: &str, p: usize, geom: &PieceGeom, kerf_mm: f64) -> Vec<String> {
    let mut notes = Vec::new();
    if let Some(first) = geom.narrow_holes.first() {
        let inset = geom
            .narrow_holes
            .iter()
            .map(|h| h.inset_mm)
            .fold(f64::INFINITY, f64::min);
        notes.push(format!(
            "tile {tile:?} piece {p}: {} hole(s) narrower than the kerf {} mm (first near \
             ({:.1}, {:.1}) in net coordinates) are cut {} mm inside their edge: the beam takes \
             up to {} mm from the faces around them",
            geom.narrow_holes.len(),
            fmt_mm(kerf_mm),
            first.at.x,
            first.at.y,
            fmt_mm(inset),
            fmt_mm(0.5 * kerf_mm - inset)
        ));
    }
    if let Some(f) = &geom.filled {
        let open = f.notches - f.slits.len();
        let mut note = format!(
            "tile {tile:?} piece {p}: {} notch(es) narrower than the kerf {} mm (seams meeting \
             at a sharp angle; first near ({:.1}, {:.1}) in net coordinates)",
            f.notches,
            fmt_mm(kerf_mm),
            f.at.x,
            f.at.y
        );
        if f.slits.len() == f.notches {
            note.push_str(" are cut as slits to their ends");
        } else {
            note.push_str(&format!(
                ": {} cut as slits, {open} found no slit and keep up to {} mm of material: \
                 part them by hand",
                f.slits.len(),
                fmt_mm(f.depth_mm)
            ));
        }
        notes.push(note);
    }
    notes
}

/// The (valley, mountain) line styles of printed folds, as drawn and in the legend.
fn print_styles() -> (LineStyle, LineStyle) {
    let (dash_mm, gap_mm) = (PRINT_DASH_MM, PRINT_GAP_MM);
    (
        LineStyle::Dashed { dash_mm, gap_mm },
        LineStyle::DashDot { dash_mm, gap_mm },
    )
}

/// The reference bar's label.
fn bar_label(kerf_mm: f64) -> String {
    format!("{} mm, kerf {} mm", fmt_mm(BAR_LENGTH_MM), fmt_mm(kerf_mm))
}

/// The footer's text lines of sheet `sheet` (0-based) of `sheets`.
fn sheet_lines(
    input: &ComposeInput,
    kerf_mm: f64,
    sheet: usize,
    sheets: usize,
    print: bool,
) -> Vec<String> {
    let (s, mat, prof) = (&input.sheet, &input.material, &input.profile);
    let mut l = vec![format!("{} - sheet {} of {sheets}", input.title, sheet + 1)];
    if print {
        l[0].push_str(" - print at 100 % / actual size");
        l.push(format!(
            "material {}: valley folds dashed, mountain folds dash-dot",
            mat.name
        ));
    } else {
        l.push(format!(
            "material {}: kerf {} mm, folds {} {}/{} mm, bridge {} mm",
            mat.name,
            fmt_mm(kerf_mm),
            mat.fold.name(),
            fmt_mm(mat.dash_mm),
            fmt_mm(mat.gap_mm),
            fmt_mm(mat.bridge_mm)
        ));
    }
    l.push(format!(
        "sheet {} {} x {} mm, colour profile {}",
        s.name,
        fmt_mm(s.width_mm),
        fmt_mm(s.height_mm),
        prof.name
    ));
    l.extend(input.params_text.iter().cloned());
    l
}

/// Nesting, footer placement and drawing.
fn layout(
    input: &ComposeInput,
    jobs: &[Job],
    kerf_mm: f64,
    mut notes: Vec<String>,
) -> Result<Composition, ComposeError> {
    let s = &input.sheet;
    let (m, prof) = (s.margin_mm, &input.profile);
    let parts: Vec<Part> = jobs
        .iter()
        .map(|j| Part {
            id: j.id.clone(),
            outline: j.geom.cut.outer.clone(),
        })
        .collect();
    let usable = DVec2::new(s.width_mm - 2.0 * m, s.height_mm - 2.0 * m);
    let legend = prof.print.then(print_styles);
    let bar_label = bar_label(kerf_mm);
    let lines_for =
        |sheet: usize, sheets: usize| sheet_lines(input, kerf_mm, sheet, sheets, prof.print);
    // The block's size does not depend on the sheet number's digits much; measure with a
    // two-digit count.
    let probe = footer::block(&bar_label, &lines_for(98, 99), legend, usable.x);
    let opts = NestOptions {
        sheet_w_mm: s.width_mm,
        sheet_h_mm: s.height_mm,
        margin_mm: m,
        spacing_mm: input.options.spacing_mm,
        free_rotation: input.options.free_rotation,
    };
    let band = probe.h + FOOTER_GAP_MM;
    let fits_band = probe.w <= usable.x && band < usable.y;
    let too_large = |e: NestError| match e {
        NestError::PartTooLarge {
            part,
            part_w_mm,
            part_h_mm,
            ..
        } => ComposeError::PieceTooLarge {
            part,
            part_w_mm,
            part_h_mm,
            sheet: s.name.clone(),
            sheet_w_mm: s.width_mm,
            sheet_h_mm: s.height_mm,
            usable_w_mm: usable.x,
            usable_h_mm: usable.y,
        },
        e => ComposeError::Nest(e),
    };
    let banded = if fits_band {
        let mut o = opts;
        o.sheet_h_mm -= band;
        match nest::nest(&parts, &o) {
            Ok(n) => Some(n),
            Err(NestError::PartTooLarge { .. }) => None,
            Err(e) => return Err(ComposeError::Nest(e)),
        }
    } else {
        None
    };
    // The band costs sheet height: when it leads to several sheets, nesting on the full
    // height may need fewer (the footer then goes into a free spot).
    let (nesting, in_band) = match banded {
        Some(n) if n.sheets <= 1 => (n, true),
        Some(n) => match nest::nest(&parts, &opts) {
            Ok(full) if full.sheets < n.sheets => (full, false),
            _ => (n, true),
        },
        None => (nest::nest(&parts, &opts).map_err(too_large)?, false),
    };
    let sheets = nesting.sheets;
    let mut drawings: Vec<Drawing> = (0..sheets)
        .map(|_| Drawing {
            width_mm: s.width_mm,
            height_mm: s.height_mm,
            title: input.title.clone(),
            profile: prof.name.clone(),
            paths: Vec::new(),
            texts: Vec::new(),
        })
        .collect();
    let (mut undashed, mut slits, mut closed_gaps) = (0, 0, 0);
    let (mut pocket_marks, mut pocket_holes) = (0, 0);
    let mut reports = Vec::with_capacity(jobs.len());
    let mut area = vec![0.0; sheets];
    for (j, pl) in jobs.iter().zip(&nesting.placed) {
        undashed += draw_part(&mut drawings[pl.sheet], j.geom, pl, &j.id, &j.label, input);
        let mine = || j.marks.iter().filter(|m| m.mark.piece == j.piece);
        marks::draw_marks(&mut drawings[pl.sheet], mine(), pl, &j.id, kerf_mm);
        pocket_holes += mine().filter(|m| m.hole).count();
        pocket_marks += mine().filter(|m| !m.hole).count();
        slits += j.geom.slits.len();
        closed_gaps += j.geom.closed_gaps.len();
        let a = j.geom.cut.area();
        area[pl.sheet] += a;
        reports.push(PartReport {
            id: j.id.clone(),
            tile: j.tile.to_string(),
            net: j.net,
            copy: j.copy,
            piece: j.piece,
            sheet: pl.sheet,
            placed: *pl,
            area_mm2: a,
        });
    }
    let mut furniture_pages = Vec::new();
    for (k, d) in drawings.iter_mut().enumerate() {
        let b = footer::block(&bar_label, &lines_for(k, sheets), legend, usable.x);
        let obstacles: Vec<Vec<DVec2>> = d
            .paths
            .iter()
            .filter(|p| p.op == Operation::OuterCut)
            .map(|p| p.points.clone())
            .collect();
        let (lo, hi) = (DVec2::splat(m), DVec2::new(s.width_mm - m, s.height_mm - m));
        let spot = if in_band {
            Some((DVec2::new(m, s.height_mm - m - b.h), false))
        } else {
            footer::find_spot(b.w, b.h, lo, hi, &obstacles, input.options.spacing_mm)
        };
        // No room for the block whole: its pieces (bar, legend, lines) in separate spots.
        let scattered = || {
            let lines = lines_for(k, sheets);
            let gap = input.options.spacing_mm;
            footer::scatter(&bar_label, &lines, legend, lo, hi, &obstacles, gap)
        };
        match spot {
            Some((origin, turned)) => {
                let (p, t) = footer::place(&b, origin, turned);
                d.paths.extend(p);
                d.texts.extend(t);
            }
            None => match scattered() {
                Some((p, t)) => {
                    d.paths.extend(p);
                    d.texts.extend(t);
                }
                None if prof.print => furniture_pages.push((k, b)),
                None => notes.push(format!(
                    "sheet {}: no free room for the reference bar and parameters",
                    k + 1
                )),
            },
        }
    }
    // A printed sheet without room for its block gets a page of its own for it, right after.
    for (k, b) in furniture_pages.into_iter().rev() {
        let mut page = drawings[k].clone();
        page.title = format!("{} (legend of sheet {})", input.title, k + 1);
        page.paths.clear();
        page.texts.clear();
        let turned = b.w > usable.x;
        let origin = if turned {
            DVec2::new(m, m + b.w)
        } else {
            DVec2::new(m, m)
        };
        let (p, t) = footer::place(&b, origin, turned);
        page.paths.extend(p);
        page.texts.extend(t);
        drawings.insert(k + 1, page);
        notes.push(format!(
            "sheet {}: no free room for the legend and reference bar: they are on a page of \
             their own after it",
            k + 1
        ));
    }
    if undashed > 0 {
        notes.push(format!(
            "{undashed} fold(s) too short for a dash of {} mm between their bridges and webs: \
             crease them by hand",
            fmt_mm(MIN_DASH_MM)
        ));
    }
    let sheet_area = s.width_mm * s.height_mm;
    Ok(Composition {
        drawings,
        nets: input.nets.iter().map(|(_, n, _)| n.clone()).collect(),
        report: ComposeReport {
            sheets,
            utilisation: area.iter().map(|a| a / sheet_area).collect(),
            parts: reports,
            kerf_mm,
            folds_without_dashes: undashed,
            slits,
            closed_gaps,
            pocket_marks,
            pocket_holes,
            notes,
        },
    })
}
