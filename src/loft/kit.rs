//! The stacked-slice kit: every slice of every tile cut from a sheet of the chosen board,
//! labelled `T<tile>-L<layer>` (etched, on the face that goes up), with two registration holes
//! on rods through the whole tile, kerf-compensated, nested onto sheets and written through
//! the cut-file writers, with a stacking guide page.
//!
//! Registration: the rods of a tile must pass through every slice, so their positions are
//! chosen in the intersection of all its layers' cross-sections, shrunk by the hole radius
//! plus the margin: the two points of that region farthest apart (best against turning). A
//! slice that does not hold both holes with the margin (a tile without such a region, or a
//! piece of a disconnected layer) is flagged: it is placed on the etched outline of itself
//! that the slice below it carries (every slice carries its upper neighbours' outlines).

use super::Loft;
use super::union::{self, Polygon};
use crate::sheets::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use crate::sheets::kerf::{self, Outline};
use crate::sheets::material::{Catalogue, MaterialError};
use crate::sheets::nest::{self, NestError, NestOptions, Part};
use crate::sheets::{kit::hex_rgb, pdf, svg};
use glam::DVec2;
use std::path::PathBuf;

/// Clearance added to the rod diameter for the holes (mm): a slip fit, so slices slide down
/// the rods without forcing (laser holes come out slightly conical).
pub const HOLE_CLEARANCE_MM: f64 = 0.1;
/// Largest deviation of a cut circle's chords from the true circle (mm): below any laser's
/// positioning accuracy.
pub const CIRCLE_SAGITTA_MM: f64 = 0.005;
/// Smallest and largest label size (mm): smaller etched text is unreadable, larger wastes
/// etching time.
pub const LABEL_MM: (f64, f64) = (1.2, 4.0);
/// Label advance per character (em), as the sheet writers' Helvetica estimate.
const ADVANCE_EM: f64 = 0.6;
/// Cap height (em).
const CAP_EM: f64 = 0.7;
/// Above this many parts the kit is packed in bounding-box shelves instead of by the raster
/// nester: hundreds of small slices pack nearly as tightly in shelves, in milliseconds (see
/// `docs/loft.md` for the measurements).
pub const SHELF_PACK_ABOVE: usize = 200;
/// The outline of the slice above is etched only where it runs at least this far (mm) inside
/// the slice: closer to the edge it would only double the cut line.
pub const ETCH_INSET_MM: f64 = 1.0;
/// Spacing between parts on the sheet (mm).
pub const PART_SPACING_MM: f64 = nest::DEFAULT_SPACING_MM;

/// How to make the kit.
#[derive(Debug, Clone, PartialEq)]
pub struct KitOptions {
    /// Material name or file (kerf, and the thickness unless `thickness_mm` is set).
    pub material: String,
    /// Sheet name or "WxH".
    pub sheet: String,
    /// Colour profile name.
    pub profile: String,
    /// Catalogue files merged over the built-in templates.
    pub catalogues: Vec<PathBuf>,
    /// Board thickness (mm) instead of the material's.
    pub thickness_mm: Option<f64>,
    /// Rod diameter (mm).
    pub rod_mm: f64,
    /// Smallest wall between a hole and a slice's edge (mm).
    pub margin_mm: f64,
    /// Also write the PDF.
    pub pdf: bool,
}

/// Defaults: 1 mm greyboard on a 600 x 400 mm bed, 2 mm rods, 1 mm walls.
impl Default for KitOptions {
    fn default() -> Self {
        Self {
            material: "greyboard-1mm".into(),
            sheet: "bed-600x400".into(),
            profile: "bureau".into(),
            catalogues: Vec::new(),
            thickness_mm: None,
            rod_mm: 2.0,
            margin_mm: 1.0,
            pdf: true,
        }
    }
}

/// Why the kit cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoftKitError {
    /// A material, sheet or profile is unknown or malformed.
    #[error(transparent)]
    Material(#[from] MaterialError),
    /// An option is out of range.
    #[error("{0}")]
    Param(#[from] crate::params::ParamError),
    /// A slice does not fit on the sheet.
    #[error(transparent)]
    Nest(#[from] NestError),
    /// Kerf compensation failed.
    #[error("slice {slice}: {source}")]
    Kerf {
        /// The slice label.
        slice: String,
        /// Why.
        source: kerf::KerfError,
    },
}

/// One slice piece.
#[derive(Debug, Clone)]
pub struct Slice {
    /// Tile (0-based line).
    pub tile: usize,
    /// Layer (0-based from the top).
    pub layer: usize,
    /// Piece of the layer's cross-section (0-based, largest first).
    pub piece: usize,
    /// The label etched on it.
    pub label: String,
    /// Outline in mm (plane coordinates, seen from above).
    pub polygon: Polygon,
    /// True when both rod holes are inside with the margin.
    pub holes: bool,
}

/// The rods of one tile.
#[derive(Debug, Clone, PartialEq)]
pub struct Rods {
    /// Rod centres (mm, plane coordinates), or `None` when no two holes fit in every layer.
    pub at: Option<[DVec2; 2]>,
}

/// The made kit.
#[derive(Debug, Clone)]
pub struct LoftKit {
    /// Slices, tile by tile, layer by layer.
    pub slices: Vec<Slice>,
    /// Per tile.
    pub rods: Vec<Rods>,
    /// SVG per sheet.
    pub svgs: Vec<String>,
    /// The stacking guide as SVG.
    pub guide_svg: String,
    /// The sheets as one PDF.
    pub pdf: Option<Vec<u8>>,
    /// The stacking guide as a one-page PDF (printed in black: the print profile).
    pub guide_pdf: Option<Vec<u8>>,
    /// The report (JSON).
    pub report: serde_json::Value,
}

/// Hole radius (mm).
fn hole_radius(o: &KitOptions) -> f64 {
    0.5 * (o.rod_mm + HOLE_CLEARANCE_MM)
}

/// Rod positions for every tile.
pub fn rods(loft: &Loft, o: &KitOptions) -> Vec<Rods> {
    let mm = loft.params.mm();
    let keep = hole_radius(o) + o.margin_mm;
    (0..loft.lines.len())
        .map(|t| {
            let mut common: Vec<Polygon> = loft.layers[0].tiles[t]
                .iter()
                .map(|p| p.map(|q| q * mm))
                .collect();
            for layer in &loft.layers[1..] {
                let next: Vec<Polygon> = layer.tiles[t].iter().map(|p| p.map(|q| q * mm)).collect();
                common = union::intersection(&common, &next);
                if common.is_empty() {
                    break;
                }
            }
            // A little more than the wall, so the chosen points keep it after rounding.
            let inner = union::offset(&common, -(keep * 1.02 + 1e-3));
            let at = inner.first().and_then(|region| {
                let pts = &region.outer;
                let mut best: Option<(f64, DVec2, DVec2)> = None;
                for i in 0..pts.len() {
                    for j in i + 1..pts.len() {
                        let d = (pts[i] - pts[j]).length_squared();
                        if best.is_none_or(|b| d > b.0) {
                            best = Some((d, pts[i], pts[j]));
                        }
                    }
                }
                let (d2, a, b) = best?;
                // Two holes need a web between them too.
                (d2.sqrt() >= 2.0 * hole_radius(o) + o.margin_mm).then(|| order(a, b))
            });
            Rods { at }
        })
        .collect()
}

fn order(a: DVec2, b: DVec2) -> [DVec2; 2] {
    if (a.x, a.y) <= (b.x, b.y) {
        [a, b]
    } else {
        [b, a]
    }
}

/// True when a hole of radius `r` at `c` lies inside `p` with `margin` to spare (1 um
/// tolerance for the union engine's rounding).
pub fn hole_fits(p: &Polygon, c: DVec2, r: f64, margin: f64) -> bool {
    p.contains(c) && p.boundary_distance(c) >= r + margin - 1e-3
}

/// The slices and their registration.
pub fn slices(loft: &Loft, rods: &[Rods], o: &KitOptions) -> Vec<Slice> {
    let mm = loft.params.mm();
    let r = hole_radius(o);
    let mut out = Vec::new();
    for (t, tile_rods) in rods.iter().enumerate().take(loft.lines.len()) {
        for (i, layer) in loft.layers.iter().enumerate() {
            let n = layer.tiles[t].len();
            for (k, poly) in layer.tiles[t].iter().enumerate() {
                let polygon = poly.map(|q| q * mm);
                let holes = tile_rods
                    .at
                    .is_some_and(|at| at.iter().all(|&c| hole_fits(&polygon, c, r, o.margin_mm)));
                let piece = if n > 1 {
                    ((b'a' + (k % 26) as u8) as char).to_string()
                } else {
                    String::new()
                };
                out.push(Slice {
                    tile: t,
                    layer: i,
                    piece: k,
                    label: format!("T{}-L{}{piece}", t + 1, i + 1),
                    polygon,
                    holes,
                });
            }
        }
    }
    out
}

/// A circle as a counter-clockwise polygon (chords within [`CIRCLE_SAGITTA_MM`]).
pub fn circle(c: DVec2, r: f64) -> Vec<DVec2> {
    let n = ((std::f64::consts::PI / (1.0 - CIRCLE_SAGITTA_MM / r).clamp(-1.0, 1.0).acos()).ceil()
        as usize)
        .clamp(12, 256);
    (0..n)
        .map(|i| c + DVec2::from_angle(i as f64 / n as f64 * std::f64::consts::TAU) * r)
        .collect()
}

/// The label spot of a slice: the grid point with the most room (distance to the edge and to
/// the holes), and the text size that fits there.
fn label_spot(s: &Slice, holes: &[DVec2], r: f64) -> (DVec2, f64) {
    let (lo, hi) = s.polygon.outer.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(a, b), &p| (a.min(p), b.max(p)),
    );
    let step = ((hi - lo).max_element() / 24.0).max(0.2);
    let mut best = (f64::NEG_INFINITY, (lo + hi) * 0.5);
    let mut y = lo.y + 0.5 * step;
    while y < hi.y {
        let mut x = lo.x + 0.5 * step;
        while x < hi.x {
            let p = DVec2::new(x, y);
            if s.polygon.contains(p) {
                let mut room = s.polygon.boundary_distance(p);
                for &h in holes {
                    room = room.min((p - h).length() - r);
                }
                if room > best.0 {
                    best = (room, p);
                }
            }
            x += step;
        }
        y += step;
    }
    let n = s.label.len() as f64;
    let size = best.0 / ((0.5 * ADVANCE_EM * n).powi(2) + (0.5 * CAP_EM).powi(2)).sqrt();
    (best.1, size.clamp(LABEL_MM.0, LABEL_MM.1))
}

/// Makes the kit.
pub fn make_kit(loft: &Loft, o: &KitOptions) -> Result<LoftKit, LoftKitError> {
    use crate::params::ParamError;
    if !(o.rod_mm.is_finite() && o.rod_mm > 0.0 && o.rod_mm <= 20.0) {
        return Err(ParamError::number("rod_mm", o.rod_mm, "0 < rod_mm <= 20 (mm)").into());
    }
    if !(o.margin_mm.is_finite() && (0.0..=20.0).contains(&o.margin_mm)) {
        return Err(ParamError::number("margin_mm", o.margin_mm, "0..=20 (mm)").into());
    }
    let mut cat = Catalogue::builtin();
    for f in &o.catalogues {
        cat.merge_file(f)?;
    }
    let material = cat.material_arg(&o.material)?;
    let sheet = cat.sheet(&o.sheet)?;
    let profile = cat.profile(&o.profile)?.clone();
    let thickness = match o.thickness_mm {
        Some(t)
            if !(t.is_finite() && t > 0.0 && t <= crate::sheets::material::MAX_THICKNESS_MM) =>
        {
            return Err(
                ParamError::number("thickness_mm", t, "0 < thickness_mm <= 50 (mm)").into(),
            );
        }
        Some(t) => t,
        None => material.thickness_mm,
    };
    let kerf_mm = material.kerf_mm;
    let r = hole_radius(o);
    let rods = rods(loft, o);
    let slices = slices(loft, &rods, o);

    // Cut geometry per slice (slice coordinates, mm, y up).
    struct Cut {
        outer: Vec<DVec2>,
        inner: Vec<Vec<DVec2>>,
        etch: Vec<Vec<DVec2>>,
        label: (DVec2, f64),
    }
    let mut cuts = Vec::with_capacity(slices.len());
    for s in &slices {
        let outline = Outline {
            outer: s.polygon.outer.clone(),
            holes: s.polygon.holes.clone(),
        };
        let comp = kerf::compensate(&outline, kerf_mm).map_err(|source| LoftKitError::Kerf {
            slice: s.label.clone(),
            source,
        })?;
        let mut inner = comp.outline.holes.clone();
        let centres: Vec<DVec2> = if s.holes {
            rods[s.tile].at.map(|a| a.to_vec()).unwrap_or_default()
        } else {
            Vec::new()
        };
        for &c in &centres {
            inner.push(circle(c, (r - 0.5 * kerf_mm).max(0.05)));
        }
        // The outline of the slice above (the next layer up, same tile), where it lies on
        // this slice: segments with both ends inside.
        let mut etch = Vec::new();
        if s.layer > 0 {
            for up in &loft.layers[s.layer - 1].tiles[s.tile] {
                let up = up.map(|q| q * loft.params.mm());
                for ring in up.rings() {
                    let mut run: Vec<DVec2> = Vec::new();
                    for j in 0..=ring.len() {
                        let p = ring[j % ring.len()];
                        if s.polygon.contains(p) && s.polygon.boundary_distance(p) > ETCH_INSET_MM {
                            run.push(p);
                        } else {
                            if run.len() >= 2 {
                                etch.push(std::mem::take(&mut run));
                            }
                            run.clear();
                        }
                    }
                    if run.len() >= 2 {
                        etch.push(run);
                    }
                }
            }
        }
        let label = label_spot(s, &centres, r);
        cuts.push(Cut {
            outer: comp.outline.outer,
            inner,
            etch,
            label,
        });
    }

    // Nesting.
    let margin = if o.pdf {
        sheet.margin_mm.max(pdf::FOOTER_MM)
    } else {
        sheet.margin_mm
    };
    let nest_opts = NestOptions {
        sheet_w_mm: sheet.width_mm,
        sheet_h_mm: sheet.height_mm,
        margin_mm: margin,
        spacing_mm: PART_SPACING_MM,
        free_rotation: false,
    };
    let parts: Vec<Part> = slices
        .iter()
        .zip(&cuts)
        .map(|(s, c)| Part {
            id: s.label.clone(),
            outline: c.outer.clone(),
        })
        .collect();
    let nesting = if parts.len() > SHELF_PACK_ABOVE {
        nest::row_pack(&parts, &nest_opts)?
    } else {
        nest::nest(&parts, &nest_opts)?
    };

    // Sheets.
    let title = format!(
        "wovenfold loft {} {}x{}, {} layers: slices",
        loft.params.pattern.name(),
        loft.params.cells,
        loft.params.cells,
        loft.params.layers
    );
    let mut pages: Vec<Drawing> = (0..nesting.sheets)
        .map(|_| Drawing::blank(sheet.width_mm, sheet.height_mm, &title, &profile.name))
        .collect();
    for (pl, (s, c)) in nesting.placed.iter().zip(slices.iter().zip(&cuts)) {
        let d = &mut pages[pl.sheet];
        let map = |ps: &[DVec2]| ps.iter().map(|&p| pl.to_sheet(p)).collect::<Vec<_>>();
        let part = Some(s.label.clone());
        let path = |op, pts, closed| PathItem {
            op,
            points: pts,
            closed,
            filled: false,
            style: LineStyle::Solid,
            part: part.clone(),
        };
        for e in &c.etch {
            d.paths.push(path(Operation::Etch, map(e), false));
        }
        for h in &c.inner {
            d.paths.push(path(Operation::InnerCut, map(h), true));
        }
        d.paths.push(path(Operation::OuterCut, map(&c.outer), true));
        let (spot, size) = c.label;
        // Baseline below the spot by half the cap height, turned with the part.
        let base = spot - DVec2::new(0.0, 0.5 * CAP_EM * size);
        d.texts.push(TextItem {
            op: Operation::Etch,
            pos: pl.to_sheet(base),
            size_mm: size,
            rotate_deg: pl.rotation_rad.to_degrees(),
            anchor: Anchor::Middle,
            text: s.label.clone(),
            part,
        });
    }
    let sheets_n = pages.len();
    for (i, d) in pages.iter_mut().enumerate() {
        d.texts.push(TextItem::note(
            DVec2::new(margin, 0.6 * margin.max(5.0)),
            3.0,
            Anchor::Start,
            &format!(
                "{title}; sheet {} of {sheets_n}; {} board {} mm, kerf {} mm; labels etched on \
                 the face that goes UP",
                i + 1,
                material.name,
                thickness,
                kerf_mm
            ),
        ));
    }
    let guide = guide_page(loft, &rods, &slices, o, thickness);
    let svgs: Vec<String> = pages.iter().map(|d| svg::write_svg(d, &profile)).collect();
    let print = cat
        .profile("print")
        .ok()
        .cloned()
        .unwrap_or_else(|| profile.clone());
    let guide_svg = svg::write_svg(&guide, &print);
    let guide_pdf = o.pdf.then(|| {
        let colours = |op: Operation| hex_rgb(print.colour(op));
        pdf::write_pdf_with(
            std::slice::from_ref(&guide),
            &pdf::PdfOptions {
                colours: &colours,
                stroke_mm: print.stroke_mm,
                legend: false,
                footer: true,
            },
        )
    });
    let pdf = o.pdf.then(|| {
        let colours = |op: Operation| hex_rgb(profile.colour(op));
        pdf::write_pdf_with(
            &pages,
            &pdf::PdfOptions {
                colours: &colours,
                stroke_mm: profile.stroke_mm,
                legend: !profile.print,
                footer: true,
            },
        )
    });
    let flagged: Vec<&str> = slices
        .iter()
        .filter(|s| !s.holes)
        .map(|s| s.label.as_str())
        .collect();
    let spacing_mm = loft.params.spacing() * loft.params.mm();
    let report = serde_json::json!({
        "material": material.name,
        "sheet": sheet.name,
        "profile": profile.name,
        "thickness_mm": thickness,
        "layer_spacing_mm": spacing_mm,
        "vertical_scale": thickness / spacing_mm,
        "stack_height_mm": thickness * loft.params.layers as f64,
        "kerf_mm": kerf_mm,
        "rod_mm": o.rod_mm,
        "hole_mm": 2.0 * r,
        "margin_mm": o.margin_mm,
        "slices": slices.len(),
        "sheets": nesting.sheets,
        "packer": if parts.len() > SHELF_PACK_ABOVE { "shelves" } else { "raster nester" },
        "utilisation": nesting.utilisation,
        "rods": rods.iter().enumerate().map(|(t, r)| serde_json::json!({
            "tile": t + 1,
            "at": r.at.map(|a| a.iter().map(|p| [p.x, -p.y + 0.0]).collect::<Vec<_>>()),
        })).collect::<Vec<_>>(),
        "flagged": flagged,
    });
    Ok(LoftKit {
        slices,
        rods,
        svgs,
        guide_svg,
        pdf,
        guide_pdf,
        report,
    })
}

/// Writes one line of text at `y` and moves `y` down.
fn put(d: &mut Drawing, y: &mut f64, size: f64, text: &str) {
    d.texts.push(TextItem::note(
        DVec2::new(15.0, *y),
        size,
        Anchor::Start,
        text,
    ));
    *y += size * 1.45;
}

/// The stacking guide page (A4 portrait): steps, the rod plan seen from above, rod
/// coordinates and the flagged slices.
fn guide_page(loft: &Loft, rods: &[Rods], slices: &[Slice], o: &KitOptions, t: f64) -> Drawing {
    let p = &loft.params;
    let (w, h) = (210.0, 297.0);
    let mut d = Drawing::blank(w, h, "wovenfold loft: stacking guide", "print");
    let mut y = 18.0;
    put(&mut d, &mut y, 6.0, "Stacking guide");
    put(
        &mut d,
        &mut y,
        3.2,
        &format!(
            "{} {}x{}, {} layers, {} sites per line, length {} L (case {}), ramp {}, {} tiles",
            p.pattern.name(),
            p.cells,
            p.cells,
            p.layers,
            p.sites,
            p.length,
            loft.case.number(),
            p.ramp.text(),
            loft.lines.len()
        ),
    );
    let spacing = p.spacing() * p.mm();
    let steps = [
        "1. Cut every sheet. Each slice is etched T<tile>-L<layer>; the etched face goes UP \
             (a label that reads mirrored: turn the slice over)."
            .to_string(),
        format!(
            "2. Per tile: stand two {} mm rods upright at the holes' spacing (plan below), {:.0} \
             mm long or more.",
            o.rod_mm,
            t * p.layers as f64 + 10.0
        ),
        format!(
            "3. Thread the slices on the rods from L{} (bottom) up to L1 (top), etched face up.",
            p.layers
        ),
        "4. Slices without holes (list below): place each on its etched outline on the slice \
         below it, glue."
            .to_string(),
        format!(
            "Board {t} mm; layer spacing {spacing:.3} mm: the stack is {:.3} x the mesh's height.",
            t / spacing
        ),
    ];
    for s in &steps {
        put(&mut d, &mut y, 3.0, s);
    }
    // Plan: the top layer seen from above, tile numbers and rods.
    let size = p.size_mm;
    let extent = size * 1.4;
    let k = 150.0 / extent;
    let (ox, oy) = (30.0 + 0.2 * size * k, y + 6.0 + 0.2 * size * k);
    let at = |q: DVec2| DVec2::new(ox + (q.x + 0.5 * size) * k, oy + (0.5 * size - q.y) * k);
    let sq = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .iter()
        .map(|&(a, b)| at(DVec2::new(a, b) * 0.5 * size))
        .collect();
    d.paths.push(PathItem {
        style: LineStyle::Dashed {
            dash_mm: 2.0,
            gap_mm: 1.5,
        },
        ..PathItem::note(sq, true)
    });
    let mm = p.mm();
    for (ti, line) in loft.lines.iter().enumerate() {
        for poly in &loft.layers[0].tiles[ti] {
            d.paths.push(PathItem::note(
                poly.outer.iter().map(|&q| at(q * mm)).collect(),
                true,
            ));
        }
        let c = at(line.centre * mm);
        d.texts.push(TextItem {
            anchor: Anchor::Middle,
            ..TextItem::note(
                c + DVec2::new(0.0, 4.0),
                2.6,
                Anchor::Start,
                &format!("T{}", ti + 1),
            )
        });
        if let Some(r) = rods[ti].at {
            for q in r {
                d.paths.push(PathItem::note(
                    circle(at(q), (0.5 * o.rod_mm * k).max(0.6)),
                    true,
                ));
            }
        }
    }
    // The plan reaches 0.2 of the domain beyond every edge (tiles overhang it).
    y = oy + (0.5 + 0.7) * size * k + 8.0;
    put(
        &mut d,
        &mut y,
        3.0,
        "Plan seen from above (top layer; dashed: the domain square). Rod centres, x and z in mm:",
    );
    let mut row = String::new();
    for (ti, r) in rods.iter().enumerate() {
        let cell = match r.at {
            Some([a, b]) => format!(
                "T{}: ({:.1}, {:.1}) ({:.1}, {:.1})",
                ti + 1,
                a.x,
                -a.y + 0.0,
                b.x,
                -b.y + 0.0
            ),
            None => format!("T{}: no room, use the outlines", ti + 1),
        };
        if row.len() + cell.len() > 95 {
            put(&mut d, &mut y, 2.6, &row);
            row.clear();
        }
        if !row.is_empty() {
            row.push_str(";  ");
        }
        row.push_str(&cell);
    }
    if !row.is_empty() {
        put(&mut d, &mut y, 2.6, &row);
    }
    let flagged: Vec<&str> = slices
        .iter()
        .filter(|s| !s.holes)
        .map(|s| s.label.as_str())
        .collect();
    let mut text = format!("Slices without rod holes ({}): ", flagged.len());
    if flagged.is_empty() {
        text.push_str("none.");
    }
    let mut first = true;
    for f in flagged {
        if y > h - 20.0 {
            break;
        }
        if text.len() + f.len() > 100 {
            put(&mut d, &mut y, 2.6, &text);
            text.clear();
        }
        if !first {
            text.push_str(", ");
        }
        first = false;
        text.push_str(f);
    }
    if !text.is_empty() && y <= h - 16.0 {
        put(&mut d, &mut y, 2.6, &text);
    }
    d
}
