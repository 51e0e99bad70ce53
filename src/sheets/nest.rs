//! Nesting: packing part outlines onto as few sheets as possible, inside the margins, at least
//! the spacing apart, turned by quarter turns or (optionally) free angles.
//!
//! Input outlines are simple polygons in net coordinates (mm, y up), counter-clockwise (a
//! clockwise outline is reversed), already kerf-compensated. Output placements map net points
//! to sheet coordinates (mm, origin top-left, y down) by [`Placed::to_sheet`].
//!
//! [`nest`] is a bottom-left fill: parts in decreasing area, each on the first sheet where it
//! fits, at the best of its rotations. Candidate positions come from a conservative raster of
//! the *spacing envelopes* (outlines grown by half the spacing), so a position the raster
//! accepts is collision-free by construction; the chosen one is then slid against its
//! neighbours with an exact triangle test ([`crate::unfold::overlap`]). Two gravities (rows and
//! columns) are tried and the better result kept. Everything is deterministic: no clocks, no
//! randomness, no hash-order iteration. [`row_pack`] is the bounding-box shelf baseline.
//! `docs/nesting.md` explains the choices and gives measured utilisation.

mod raster;
mod row;
mod search;
mod shape;

pub use row::row_pack;

pub use search::SLIDE_MIN_STEP_MM;
pub use shape::{
    ENVELOPE_ARC_STEP_RAD, ENVELOPE_SLACK_MM, FREE_ANGLES, MAX_COORD_MM, MIN_PART_AREA_MM2,
};

use glam::DVec2;
use rayon::prelude::*;
use search::{Frame, Sheet, Strategy};
use shape::{Oriented, Prepared};
use std::collections::HashMap;

/// Default margin between the parts and the sheet edge (mm), as for printed sheets.
pub const DEFAULT_MARGIN_MM: f64 = 10.0;
/// Default spacing between parts (mm): room for a knife or two laser kerfs, *proposed*.
pub const DEFAULT_SPACING_MM: f64 = 2.0;
/// Largest sheet side accepted (mm).
pub const MAX_SHEET_MM: f64 = 10_000.0;
/// Largest spacing accepted (mm).
pub const MAX_SPACING_MM: f64 = 100.0;

/// Raster cells aimed at per sheet: the cell side is `sqrt(sheet area / TARGET_CELLS)` (2 mm
/// on a 600 x 400 mm bed, about 1 mm on A4), unless the smallest part asks for finer cells.
const TARGET_CELLS: f64 = 120_000.0;
/// The cell side is at most the smallest part's smaller extent divided by this.
const CELLS_PER_PART: f64 = 16.0;
/// Smallest raster cell (mm).
const MIN_CELL_MM: f64 = 0.25;
/// Largest number of raster cells per sheet (bounds memory: 8 Mi cells = 1 MiB).
const MAX_CELLS: f64 = 8.0 * 1024.0 * 1024.0;
/// Best raster candidates per part that are slid exactly before the final choice.
const SLIDE_CANDIDATES: usize = 3;
/// Jobs of at most this many parts that need more sheets than their area get a second pass
/// with [`FINE_ANGLES`] rotations.
pub const FINE_MAX_PARTS: usize = 4;
/// Even rotation steps of the fine pass (1 degree).
pub const FINE_ANGLES: usize = 360;

/// A part to nest.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Name used in errors and by the caller (for example `"tile-1/piece-0"`).
    pub id: String,
    /// Simple polygon, counter-clockwise, net coordinates (mm, y up), kerf-compensated.
    pub outline: Vec<DVec2>,
}

/// Sheet size, margins, spacing and rotation freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NestOptions {
    /// Sheet width (mm), `0 < w <= MAX_SHEET_MM`.
    pub sheet_w_mm: f64,
    /// Sheet height (mm), `0 < h <= MAX_SHEET_MM`.
    pub sheet_h_mm: f64,
    /// Margin kept free along every edge (mm), `0 <= margin < min(w, h) / 2`.
    pub margin_mm: f64,
    /// Smallest distance between two parts (mm), `0 <= spacing <= MAX_SPACING_MM`.
    pub spacing_mm: f64,
    /// Also try free angles ([`FREE_ANGLES`] even steps and each part's minimum-area bounding
    /// box), not just the four quarter turns.
    pub free_rotation: bool,
}

impl Default for NestOptions {
    /// A4 portrait with the default margin and spacing, free rotation.
    fn default() -> Self {
        Self {
            sheet_w_mm: 210.0,
            sheet_h_mm: 297.0,
            margin_mm: DEFAULT_MARGIN_MM,
            spacing_mm: DEFAULT_SPACING_MM,
            free_rotation: true,
        }
    }
}

/// Where one part went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placed {
    /// Index of the part in the input.
    pub part: usize,
    /// Sheet number (0-based).
    pub sheet: usize,
    /// Rotation on the sheet (radians, clockwise as seen on the y-down sheet).
    pub rotation_rad: f64,
    /// Translation on the sheet (mm), applied after the rotation.
    pub offset: DVec2,
}

impl Placed {
    /// Maps a net point (mm, y up) to the sheet (mm, origin top-left, y down):
    /// `R(rotation) * (p.x, -p.y) + offset`.
    pub fn to_sheet(&self, p: DVec2) -> DVec2 {
        shape::to_sheet(self.rotation_rad, p) + self.offset
    }
}

/// The result of nesting.
#[derive(Debug, Clone, PartialEq)]
pub struct Nesting {
    /// One placement per part, in input order (`placed[i].part == i`).
    pub placed: Vec<Placed>,
    /// Number of sheets used.
    pub sheets: usize,
    /// Per sheet: area of its parts / area of the whole sheet (0..1).
    pub utilisation: Vec<f64>,
}

impl Nesting {
    /// Area of all parts / area of all sheets used (0 for no sheets).
    pub fn total_utilisation(&self) -> f64 {
        if self.sheets == 0 {
            return 0.0;
        }
        self.utilisation.iter().sum::<f64>() / self.sheets as f64
    }
}

/// Why parts cannot be nested.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NestError {
    /// An option is out of its range.
    #[error("{name} = {value} is out of range: expected {range}")]
    InvalidOption {
        /// The option's field name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The valid range.
        range: String,
    },
    /// A part outline is unusable (too few points, non-finite, zero area).
    #[error("part {part:?} cannot be nested: {reason}")]
    InvalidPart {
        /// The part's id.
        part: String,
        /// What is wrong.
        reason: String,
    },
    /// A part fits on the sheet in none of its rotations.
    #[error(
        "part {part:?} ({part_w_mm:.1} x {part_h_mm:.1} mm) fits in no rotation on the \
         {sheet_w_mm:.1} x {sheet_h_mm:.1} mm sheet inside its margins: choose a larger sheet \
         or a smaller tile"
    )]
    PartTooLarge {
        /// The part's id.
        part: String,
        /// Width of the part's bounding box as given (mm).
        part_w_mm: f64,
        /// Height of the part's bounding box as given (mm).
        part_h_mm: f64,
        /// Sheet width (mm).
        sheet_w_mm: f64,
        /// Sheet height (mm).
        sheet_h_mm: f64,
    },
}

/// Checks every option against its range.
fn validate(o: &NestOptions) -> Result<(), NestError> {
    let bad = |name, value, range: String| Err(NestError::InvalidOption { name, value, range });
    for (name, v) in [("sheet_w_mm", o.sheet_w_mm), ("sheet_h_mm", o.sheet_h_mm)] {
        if !(v.is_finite() && v > 0.0 && v <= MAX_SHEET_MM) {
            return bad(name, v, format!("0 < {name} <= {MAX_SHEET_MM} (mm)"));
        }
    }
    let half = o.sheet_w_mm.min(o.sheet_h_mm) / 2.0;
    if !(o.margin_mm.is_finite() && o.margin_mm >= 0.0 && o.margin_mm < half) {
        return bad(
            "margin_mm",
            o.margin_mm,
            format!("0 <= margin_mm < {half} (half the shorter sheet side, mm)"),
        );
    }
    if !(o.spacing_mm.is_finite() && (0.0..=MAX_SPACING_MM).contains(&o.spacing_mm)) {
        return bad(
            "spacing_mm",
            o.spacing_mm,
            format!("0 <= spacing_mm <= {MAX_SPACING_MM} (mm)"),
        );
    }
    Ok(())
}

fn too_large(part: &Part, o: &NestOptions) -> NestError {
    let (lo, hi) = shape::bbox(part.outline.iter().copied());
    NestError::PartTooLarge {
        part: part.id.clone(),
        part_w_mm: hi.x - lo.x,
        part_h_mm: hi.y - lo.y,
        sheet_w_mm: o.sheet_w_mm,
        sheet_h_mm: o.sheet_h_mm,
    }
}

/// Per-sheet utilisation from placements.
fn utilisation(placed: &[Placed], areas: &[f64], sheets: usize, o: &NestOptions) -> Vec<f64> {
    let mut u = vec![0.0; sheets];
    for p in placed {
        u[p.sheet] += areas[p.part];
    }
    u.iter()
        .map(|a| a / (o.sheet_w_mm * o.sheet_h_mm))
        .collect()
}

/// Nests `parts` onto as few sheets of `opts` as it can (see the module docs).
///
/// Errors: [`NestError::InvalidOption`] for an option out of range,
/// [`NestError::InvalidPart`] for a degenerate outline, [`NestError::PartTooLarge`] when a part
/// fits in no allowed rotation. An empty `parts` gives zero sheets.
pub fn nest(parts: &[Part], opts: &NestOptions) -> Result<Nesting, NestError> {
    validate(opts)?;
    let mut prepared = parts
        .iter()
        .map(|p| shape::prepare(p, opts.spacing_mm, opts.free_rotation))
        .collect::<Result<Vec<Prepared>, _>>()?;
    for i in 0..prepared.len() {
        prepared[i].class = (0..i)
            .find(|&j| parts[j].outline == parts[i].outline)
            .unwrap_or(i);
    }
    let mut best = run(parts, &prepared, opts)?;
    // Small jobs that use more sheets than their area needs: try again with fine rotation
    // steps (a few degrees decide whether two long nets interlock on one sheet), keep the
    // better result.
    let usable =
        (opts.sheet_w_mm - 2.0 * opts.margin_mm) * (opts.sheet_h_mm - 2.0 * opts.margin_mm);
    let area: f64 = prepared.iter().map(|p| p.area).sum();
    let bound = (area / usable - 1e-9).ceil().max(1.0) as usize;
    if opts.free_rotation && parts.len() <= FINE_MAX_PARTS && best.sheets > bound {
        for p in &mut prepared {
            p.angles = shape::rotations(&p.outline, true, FINE_ANGLES);
        }
        let fine = run(parts, &prepared, opts)?;
        if better(&fine, &best) {
            best = fine;
        }
    }
    Ok(best)
}

/// One nesting of prepared parts: every strategy, the best result.
fn run(parts: &[Part], prepared: &[Prepared], opts: &NestOptions) -> Result<Nesting, NestError> {
    let frame = frame_for(prepared, opts);
    // Oriented copies per class (an empty list for parts that are not the first of a class).
    let orients: Vec<Vec<Oriented>> = prepared
        .iter()
        .enumerate()
        .map(|(i, p)| {
            if p.class != i {
                return Vec::new();
            }
            // Only rotations that fit the usable area (this also bounds the rasters' size).
            let (uw, uh) = (frame.w - 2.0 * frame.margin, frame.h - 2.0 * frame.margin);
            p.angles
                .iter()
                .filter(|&&a| shape::fits(p, a, uw, uh))
                .map(|&a| Oriented::new(p, a, frame.cell))
                .collect()
        })
        .collect();
    for (i, p) in prepared.iter().enumerate() {
        if !orients[p.class].iter().any(|o| frame.range(o).is_some()) {
            return Err(too_large(&parts[i], opts));
        }
    }
    let mut order: Vec<usize> = (0..parts.len()).collect();
    order.sort_by(|&a, &b| {
        prepared[b]
            .area
            .total_cmp(&prepared[a].area)
            .then(a.cmp(&b))
    });
    let areas: Vec<f64> = prepared.iter().map(|p| p.area).collect();
    // The gravities are independent searches: run them in parallel, compare them in order.
    let fills: Vec<Vec<Placed>> = Strategy::ALL
        .par_iter()
        .map(|&g| fill(prepared, &orients, &frame, &order, g))
        .collect();
    let mut best: Option<Nesting> = None;
    for placed in fills {
        let sheets = placed.iter().map(|p| p.sheet + 1).max().unwrap_or(0);
        let utilisation = utilisation(&placed, &areas, sheets, opts);
        let cand = Nesting {
            placed,
            sheets,
            utilisation,
        };
        if best.as_ref().is_none_or(|b| better(&cand, b)) {
            best = Some(cand);
        }
    }
    Ok(best.unwrap_or(Nesting {
        placed: Vec::new(),
        sheets: 0,
        utilisation: Vec::new(),
    }))
}

/// True when `outline` (as [`Part::outline`]) fits an empty sheet of `opts` in one of the
/// rotations [`nest`] tries: the same test [`nest`] uses before it reports
/// [`NestError::PartTooLarge`]. An unusable outline or invalid options give false.
pub fn fits_sheet(outline: &[DVec2], opts: &NestOptions) -> bool {
    if validate(opts).is_err() {
        return false;
    }
    let part = Part {
        id: String::new(),
        outline: outline.to_vec(),
    };
    let Ok(p) = shape::prepare(&part, opts.spacing_mm, opts.free_rotation) else {
        return false;
    };
    let (uw, uh) = (
        opts.sheet_w_mm - 2.0 * opts.margin_mm,
        opts.sheet_h_mm - 2.0 * opts.margin_mm,
    );
    p.angles.iter().any(|&a| shape::fits(&p, a, uw, uh))
}

/// Fewer sheets, then fuller early sheets (lexicographic utilisation).
fn better(a: &Nesting, b: &Nesting) -> bool {
    if a.sheets != b.sheets {
        return a.sheets < b.sheets;
    }
    for (x, y) in a.utilisation.iter().zip(&b.utilisation) {
        if (x - y).abs() > 1e-12 {
            return x > y;
        }
    }
    false
}

/// Raster geometry for these parts on this sheet.
fn frame_for(prepared: &[Prepared], o: &NestOptions) -> Frame {
    let sheet_area = o.sheet_w_mm * o.sheet_h_mm;
    let smallest = prepared
        .iter()
        .map(|p| {
            let (lo, hi) = shape::bbox(p.outline.iter().copied());
            (hi.x - lo.x).min(hi.y - lo.y)
        })
        .fold(f64::INFINITY, f64::min);
    let cell = (sheet_area / TARGET_CELLS)
        .sqrt()
        .min(smallest / CELLS_PER_PART)
        .max(MIN_CELL_MM)
        .max((sheet_area / MAX_CELLS).sqrt());
    let reach = o.spacing_mm / 2.0 / (ENVELOPE_ARC_STEP_RAD / 2.0).cos() + ENVELOPE_SLACK_MM;
    Frame {
        w: o.sheet_w_mm,
        h: o.sheet_h_mm,
        margin: o.margin_mm,
        cell,
        pad: (reach / cell).ceil() as usize + 2,
        grid_cell: (8.0 * cell).max(1.0),
    }
}

/// What has been placed on a sheet, in order: (class, rotation index, translation bits). Two
/// sheets with the same history are in the same state (raster, triangles and boxes), so a
/// search on one gives the answer for the other.
type History = Vec<(usize, usize, [u64; 2])>;

/// A sheet being filled, with its history. Placements are applied to `sheet` (raster and
/// triangles) lazily, only when a search on it misses the memo: a sheet that repeats an earlier
/// one is never rasterised.
struct Open {
    sheet: Sheet,
    history: History,
    /// How many entries of `history` are applied to `sheet`.
    applied: usize,
    /// Area of the parts on it (mm^2), summed in placement order.
    area: f64,
    /// The classes known not to fit on it. A sheet only ever gains parts, so its free space
    /// only shrinks: a class that found no place once never finds one later.
    closed: Vec<usize>,
}

impl Open {
    fn new(frame: &Frame) -> Self {
        Self {
            sheet: Sheet::new(frame),
            history: Vec::new(),
            applied: 0,
            area: 0.0,
            closed: Vec::new(),
        }
    }
}

/// One bottom-left fill pass in `order` with gravity `g`; placements in input order.
///
/// [`best_on`] is a pure function of a sheet's history and the class searched for (the scan
/// cursors only skip positions already known to be taken), so its answers are memoised: a kit
/// of many copies of a few nets fills its later sheets exactly as its first ones without
/// searching again, with byte-identical placements.
fn fill(
    prepared: &[Prepared],
    orients: &[Vec<Oriented>],
    frame: &Frame,
    order: &[usize],
    g: Strategy,
) -> Vec<Placed> {
    let usable = (frame.w - 2.0 * frame.margin) * (frame.h - 2.0 * frame.margin);
    let mut sheets: Vec<Open> = Vec::new();
    let mut memo: HashMap<(History, usize), Option<(usize, DVec2)>> = HashMap::new();
    let mut search = |open: &mut Open, class: usize| {
        let key = (open.history.clone(), class);
        if let Some(&hit) = memo.get(&key) {
            return hit;
        }
        for &(c, ri, [x, y]) in &open.history[open.applied..] {
            let p = DVec2::new(f64::from_bits(x), f64::from_bits(y));
            open.sheet.place(frame, &orients[c][ri], p);
        }
        open.applied = open.history.len();
        let found = best_on(&mut open.sheet, frame, &orients[class], class, g);
        memo.insert(key, found);
        found
    };
    let mut placed: Vec<Option<Placed>> = vec![None; prepared.len()];
    for &pi in order {
        let part = &prepared[pi];
        let class = part.class;
        let mut spot = None;
        for (s, open) in sheets.iter_mut().enumerate() {
            if usable - open.area < part.area || open.closed.contains(&class) {
                continue;
            }
            if let Some(found) = search(open, class) {
                spot = Some((s, found));
                break;
            }
            open.closed.push(class);
        }
        let (s, (ri, p)) = match spot {
            Some(x) => x,
            None => {
                let mut open = Open::new(frame);
                // Always succeeds: the part was checked to fit an empty sheet.
                let Some(found) = search(&mut open, class) else {
                    continue;
                };
                sheets.push(open);
                (sheets.len() - 1, found)
            }
        };
        let o = &orients[class][ri];
        let open = &mut sheets[s];
        open.area += part.area;
        open.history
            .push((class, ri, [p.x.to_bits(), p.y.to_bits()]));
        placed[pi] = Some(Placed {
            part: pi,
            sheet: s,
            rotation_rad: o.angle,
            offset: o.t0 + p,
        });
    }
    placed.into_iter().flatten().collect()
}

/// The best (rotation index, translation) for a part of class `class` on `sheet`.
fn best_on(
    sheet: &mut Sheet,
    frame: &Frame,
    orients: &[Oriented],
    class: usize,
    g: Strategy,
) -> Option<(usize, DVec2)> {
    let mut cands: Vec<((f64, f64), usize, DVec2)> = orients
        .iter()
        .enumerate()
        .filter_map(|(ri, o)| {
            let p = sheet.scan(frame, o, (class, ri), g)?;
            Some((g.score(o, p), ri, p))
        })
        .collect();
    cands.sort_by(|a, b| cmp_score(a.0, b.0).then(a.1.cmp(&b.1)));
    let empty = sheet.len() == 0;
    cands
        .into_iter()
        .take(SLIDE_CANDIDATES)
        .map(|(_, ri, p)| {
            let o = &orients[ri];
            let p = if empty {
                p
            } else {
                sheet.slide(frame, o, p, g)
            };
            (g.score(o, p), ri, p)
        })
        .min_by(|a, b| cmp_score(a.0, b.0).then(a.1.cmp(&b.1)))
        .map(|(_, ri, p)| (ri, p))
}

fn cmp_score(a: (f64, f64), b: (f64, f64)) -> std::cmp::Ordering {
    a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(id: &str, w: f64, h: f64) -> Part {
        Part {
            id: id.into(),
            outline: vec![
                DVec2::ZERO,
                DVec2::new(w, 0.0),
                DVec2::new(w, h),
                DVec2::new(0.0, h),
            ],
        }
    }

    #[test]
    fn too_large_names_part_and_sizes() {
        let e = nest(&[rect("big", 300.0, 250.0)], &NestOptions::default()).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("\"big\"")
                && msg.contains("300.0 x 250.0")
                && msg.contains("210.0 x 297.0"),
            "{msg}"
        );
        assert_eq!(
            row_pack(&[rect("big", 300.0, 250.0)], &NestOptions::default()).unwrap_err(),
            e
        );
    }

    #[test]
    fn invalid_options_name_the_value() {
        let o = NestOptions {
            spacing_mm: -1.0,
            ..NestOptions::default()
        };
        let msg = nest(&[], &o).unwrap_err().to_string();
        assert!(msg.starts_with("spacing_mm = -1 is out of range"), "{msg}");
    }

    #[test]
    fn squares_fill_a_sheet() {
        let parts: Vec<Part> = (0..20)
            .map(|i| rect(&format!("s{i}"), 40.0, 40.0))
            .collect();
        let o = NestOptions {
            sheet_w_mm: 200.0,
            sheet_h_mm: 200.0,
            margin_mm: 10.0,
            spacing_mm: 4.0,
            free_rotation: false,
        };
        let n = nest(&parts, &o).unwrap();
        // 180 mm usable: 4 x 4 squares of 40 mm with 4 mm gaps (4 * 40 + 3 * 4 = 172).
        assert_eq!(n.sheets, 2);
        assert_eq!(n.placed.iter().filter(|p| p.sheet == 0).count(), 16);
        assert_eq!(row_pack(&parts, &o).unwrap().sheets, 2);
    }
}
