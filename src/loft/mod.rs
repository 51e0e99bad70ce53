//! Woven tiles from unions of Delaunay lofts (the thesis, `docs/loft.md`), made automatic and
//! cuttable. A pipeline beside the congruent tile's, one module per stage:
//!
//! ```text
//! LoftParams -> control lines -> sites per layer -> periodic Voronoi -> unions per line
//!            -> slices (extrusion) -> tile meshes / stacked-slice kit
//! ```
//!
//! - [`params`]: validated settings (pattern, grid, sites, layers, length, offset, ramp, ...).
//! - [`lines`]: the control lines, their sites on every layer (rotation, scaling), the sqrt(2) L
//!   threshold and the crossing check.
//! - [`voronoi`]: the periodic Voronoi decomposition of a layer (spade), clipped to the domain.
//! - [`union`]: each line's polygon on a layer (i_overlay union of its cells).
//! - [`extrude`]: closed shells of slices; [`Loft::tile_mesh`] stacks them into a tile.
//! - [`kit`]: slices cut from sheets (labels, registration holes, nesting, stacking guide).
//! - [`json`]: writes `layers.json`.
//!
//! The layer preview picture is drawn by [`crate::render::loft`] (render consumes the loft,
//! never the other way round); the stacking guide page is part of the cut kit ([`kit`]).
//!
//! ## Frames
//! The thesis frame (x, y, z) has y up; layers lie in the (x, z) plane from y = 1 (top) to
//! y = -1 (bottom) and `layers.json` is written in it. Internally and in every mesh the z-up
//! frame of wovenfold is used: X = x, Y = -z, Z = y (a proper rotation, no mirror), so
//! "counter-clockwise seen from above" is counter-clockwise in (X, Y).

pub mod extrude;
pub mod json;
pub mod kit;
pub mod lines;
pub mod params;
pub mod union;
pub mod voronoi;

pub use lines::{Case, ControlLine, Crossing, LayerState};
pub use params::{LoftParams, Pattern, Ramp, Rate, Sense};
pub use union::Polygon;

use crate::mesh::Mesh;
use crate::params::ParamError;
use glam::DVec2;
use rayon::prelude::*;

/// Domain area (domain units squared): the square [-1, 1]^2.
pub const DOMAIN_AREA: f64 = 4.0;
/// A layer whose line polygons' areas differ from the domain's by more than this (domain
/// units squared, relative 1e-9 of the domain) is reported as not partitioning it. The union
/// engine's grid (about 1e-9 domain units) moves each vertex by far less.
pub const PARTITION_AREA_TOL: f64 = 4e-9;

/// Why a loft cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoftError {
    /// A setting is out of range.
    #[error("{0}")]
    Param(#[from] ParamError),
    /// The lines cross on some layer with the chosen length and ramp.
    #[error(
        "{name} = {length} (case {case}: the threshold is sqrt(2) L = 1.4142 cell sides): lines \
         {a} and {b} cross on layer {layer} of {layers} with the ramp {ramp}; {hint}"
    )]
    Crossing {
        /// The length setting's name.
        name: String,
        /// The length.
        length: f64,
        /// 1 or 2.
        case: u8,
        /// Lines (1-based).
        a: usize,
        /// Lines (1-based).
        b: usize,
        /// Layer (1-based from the top).
        layer: usize,
        /// Number of layers.
        layers: usize,
        /// The ramp as text.
        ramp: String,
        /// What to do.
        hint: String,
    },
    /// The Voronoi decomposition failed.
    #[error("layer {layer}: {source}")]
    Voronoi {
        /// Layer (1-based).
        layer: usize,
        /// Why.
        source: voronoi::VoronoiError,
    },
    /// A slice could not be extruded.
    #[error("tile {line}, layer {layer}: {source}")]
    Extrude {
        /// Line (1-based).
        line: usize,
        /// Layer (1-based).
        layer: usize,
        /// Why.
        source: extrude::ExtrudeError,
    },
}

/// What one layer's checks found.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LayerReport {
    /// Sum of the line polygons' areas in the domain minus the domain's area (domain units^2).
    pub area_error: f64,
    /// True when the line polygons partition the domain (areas add up within
    /// [`PARTITION_AREA_TOL`]; the cells are disjoint by construction, so this is the
    /// disjointness check of the unions).
    pub partition: bool,
    /// Corners shared by three cells of one line (the curve condition; 0 = satisfied).
    pub curve_violations: usize,
    /// Sites that coincide with another site (their cells are counted once).
    pub coincident_sites: usize,
    /// Lines whose polygon (whole tile cross-section) has more than one piece.
    pub disconnected_lines: usize,
    /// Holes over all lines' polygons.
    pub holes: usize,
}

/// One layer.
#[derive(Debug, Clone)]
pub struct Layer {
    /// Its height y in domain units (1 top, -1 bottom).
    pub y: f64,
    /// Rotation and scale.
    pub state: LayerState,
    /// Per line: its polygons clipped to the domain (the partition, periodic pieces included).
    pub domain: Vec<Vec<Polygon>>,
    /// Per line: the union of its own cells, whole (the tile's cross-section, which may reach
    /// over the domain's edge).
    pub tiles: Vec<Vec<Polygon>>,
    /// Checks.
    pub report: LayerReport,
}

/// A built loft.
#[derive(Debug, Clone)]
pub struct Loft {
    /// The settings.
    pub params: LoftParams,
    /// The top layer's control lines.
    pub lines: Vec<ControlLine>,
    /// Case 1 or 2 of the length.
    pub case: Case,
    /// The first crossing with the constant ramp 1 (rotation only), if the lines would cross.
    pub crossing_without_scaling: Option<Crossing>,
    /// The middle scale of the bell ramp (1 for other ramps).
    pub bell_mid: f64,
    /// Layers from the top.
    pub layers: Vec<Layer>,
}

/// Builds every layer. `prefix` names the settings in errors (`"--"` or `"loft."`).
pub fn build(p: &LoftParams, prefix: &str) -> Result<Loft, LoftError> {
    p.validate(prefix)?;
    let lines = lines::layout(p);
    let case = lines::case_of(p.length);
    let one = Ramp::default();
    let crossing_without_scaling = lines::first_crossing(p, &lines, &one, 1.0, p.length);
    let bell_mid = match &p.ramp {
        Ramp::Bell(Some(m)) => *m,
        Ramp::Bell(None) => lines::auto_bell_mid(p, &lines).unwrap_or(params::MIN_RAMP_SCALE),
        Ramp::Points(_) => 1.0,
    };
    if let Some(c) = lines::first_crossing(p, &lines, &p.ramp, bell_mid, p.length) {
        let hint = if p.ramp.is_identity() && crossing_without_scaling.is_some() {
            format!(
                "choose a length below {:.4}, or scale the middle layers down with {prefix}ramp bell",
                safe_length(p, &lines)
            )
        } else {
            "scale the middle layers down further (a smaller ramp value) or shorten the lines"
                .to_string()
        };
        return Err(LoftError::Crossing {
            name: format!("{prefix}length"),
            length: p.length,
            case: case.number(),
            a: c.lines.0 + 1,
            b: c.lines.1 + 1,
            layer: c.layer + 1,
            layers: p.layers,
            ramp: p.ramp.text(),
            hint,
        });
    }
    let layers = (0..p.layers)
        .into_par_iter()
        .map(|i| build_layer(p, &lines, i, bell_mid))
        .collect::<Result<Vec<Layer>, LoftError>>()?;
    Ok(Loft {
        params: p.clone(),
        lines,
        case,
        crossing_without_scaling,
        bell_mid,
        layers,
    })
}

/// The longest line (bisection to 1e-4 cell sides) that never crosses with the given ramp.
fn safe_length(p: &LoftParams, lines: &[ControlLine]) -> f64 {
    let (mut lo, mut hi) = (0.0, p.length);
    for _ in 0..20 {
        let mid = 0.5 * (lo + hi);
        if lines::first_crossing(p, lines, &p.ramp, 1.0, mid).is_some() {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo
}

fn build_layer(
    p: &LoftParams,
    lines: &[ControlLine],
    i: usize,
    bell_mid: f64,
) -> Result<Layer, LoftError> {
    let sites = lines::layer_sites(p, lines, i, bell_mid);
    let cells = voronoi::decompose(&sites).map_err(|source| LoftError::Voronoi {
        layer: i + 1,
        source,
    })?;
    let n = lines.len();
    let mut own: Vec<Vec<&Vec<DVec2>>> = vec![Vec::new(); n];
    let mut clipped: Vec<Vec<&Vec<DVec2>>> = vec![Vec::new(); n];
    for (s, &(line, _)) in sites.iter().enumerate() {
        if !cells.whole[s].is_empty() {
            own[line].push(&cells.whole[s]);
        }
        clipped[line].extend(cells.clipped[s].iter());
    }
    let tiles: Vec<Vec<Polygon>> = own.iter().map(|c| union::union(c)).collect();
    let domain: Vec<Vec<Polygon>> = clipped.iter().map(|c| union::union(c)).collect();
    let total: f64 = domain.iter().flatten().map(Polygon::area).sum();
    let area_error = total - DOMAIN_AREA;
    let report = LayerReport {
        area_error,
        partition: area_error.abs() <= PARTITION_AREA_TOL,
        curve_violations: cells.curve_violations,
        coincident_sites: cells.coincident.len(),
        disconnected_lines: tiles.iter().filter(|t| t.len() > 1).count(),
        holes: tiles.iter().flatten().map(|t| t.holes.len()).sum(),
    };
    Ok(Layer {
        y: p.y(i),
        state: lines::state(p, i, bell_mid),
        domain,
        tiles,
        report,
    })
}

/// The three extrusion cases of the thesis.
pub fn depth_case(depth: f64) -> &'static str {
    if depth < 1.0 {
        "separate slices (depth < layer spacing)"
    } else if depth > 1.0 {
        "overlapping slices (depth > layer spacing)"
    } else {
        "touching slices (depth = layer spacing)"
    }
}

impl Loft {
    /// The extrusion depth in mm.
    pub fn depth_mm(&self) -> f64 {
        self.params.depth * self.params.spacing() * self.params.mm()
    }

    /// The tile of line `line` (0-based) as a mesh in mm (z up, X = x, Y = -z): one closed
    /// shell per slice, each slice its layer's polygon extruded by the depth, centred on the
    /// layer's height.
    pub fn tile_mesh(&self, line: usize) -> Result<Mesh, LoftError> {
        let mm = self.params.mm();
        let half = 0.5 * self.depth_mm();
        let mut mesh = Mesh::default();
        for (i, layer) in self.layers.iter().enumerate() {
            let z = layer.y * mm;
            for poly in &layer.tiles[line] {
                let p = poly.map(|q| q * mm);
                extrude::extrude_into(&mut mesh, &p, z - half, z + half).map_err(|source| {
                    LoftError::Extrude {
                        line: line + 1,
                        layer: i + 1,
                        source,
                    }
                })?;
            }
        }
        Ok(mesh)
    }

    /// Sum over layers of the tile's cross-section area (mm^2) times the depth (mm): the
    /// volume its mesh must enclose.
    pub fn tile_volume_mm3(&self, line: usize) -> f64 {
        let mm = self.params.mm();
        self.layers
            .iter()
            .map(|l| l.tiles[line].iter().map(Polygon::area).sum::<f64>() * mm * mm)
            .sum::<f64>()
            * self.depth_mm()
    }
}
