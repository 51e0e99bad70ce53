//! The three layouts and what they share: the request ([`WeaveSpec`]), its validation, and
//! the path from cells to typed, placed tiles.
//!
//! Grid convention (all layouts): `cols` x `rows` cells; column C is warp C (warps run along
//! y), row R is weft R (wefts run along x); cell (R, C) has state `matrix[R mod n][C mod m]`
//! (true = warp over). The cube tile's base cell has the weft over; a warp-over cell is the base
//! cell mirrored in z (tile.md), so per cell the unit tiles are
//! - weft over: warp = W, weft = M W;
//! - warp over: warp = Mz W, weft = Mz M W.
//!
//! - [`planar`]: the slab; every tile is the one congruent tile, placed by an exact motion.
//! - [`cylinder`]: rows wrap around the x axis; cells are chord hexahedra.
//! - [`height_field`]: a slab of thickness 2T over z = h(x, y).

pub mod cylinder;
pub mod height_field;
pub mod planar;

pub use height_field::Surface;

use super::hexa::{Hexa, symmetric};
use super::types::{CONGRUENT_MM, classify, label};
use super::{Placed, Progress, Thread, TileType, Weave, WeaveError, hang, pattern::Pattern};
use crate::params::{ParamError, validate_size};
use crate::tile::{M, Tile};
use glam::{DMat3, DMat4, DVec3};
use rayon::prelude::*;

/// Largest number of cells along one side.
pub const MAX_CELLS_SIDE: usize = 1000;
/// Largest number of cells in a layout (two tiles each).
pub const MAX_CELLS: usize = 10_000;

/// The layout kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LayoutKind {
    /// A flat slab.
    Planar,
    /// Rows wrapped around the x axis.
    Cylinder,
    /// A slab over a height field.
    HeightField,
}

impl LayoutKind {
    /// The name used on the command line, in jobs and in placements.json.
    pub fn name(self) -> &'static str {
        match self {
            LayoutKind::Planar => "planar",
            LayoutKind::Cylinder => "cylinder",
            LayoutKind::HeightField => "height-field",
        }
    }

    /// Parses a layout name.
    pub fn parse(s: &str) -> Result<Self, ParamError> {
        [
            LayoutKind::Planar,
            LayoutKind::Cylinder,
            LayoutKind::HeightField,
        ]
        .into_iter()
        .find(|k| k.name() == s)
        .ok_or_else(|| ParamError::new("layout", s, "one of planar, cylinder, height-field"))
    }
}

/// What to weave.
#[derive(Debug, Clone, PartialEq)]
pub struct WeaveSpec {
    /// The design.
    pub pattern: Pattern,
    /// The layout.
    pub layout: LayoutKind,
    /// Cells along x (warps).
    pub cols: usize,
    /// Cells along y (wefts; around the axis for a cylinder).
    pub rows: usize,
    /// Cylinder: axis to cell centres (mm); default: cells as wide as they are long.
    pub radius_mm: Option<f64>,
    /// Cylinder radial depth or height-field slab thickness 2T (mm); default the cell size.
    pub thickness_mm: Option<f64>,
    /// Height field: the surface.
    pub surface: Option<Surface>,
    /// Build a design that falls apart anyway.
    pub allow_falling_apart: bool,
}

/// Parses `WxH` (columns x rows).
pub fn parse_cells(s: &str) -> Result<(usize, usize), ParamError> {
    let allowed =
        format!("WxH with 1 <= W, H <= {MAX_CELLS_SIDE} and W * H <= {MAX_CELLS} (e.g. 8x6)");
    let bad = || ParamError::new("cells", s, &allowed);
    let (w, h) = s.trim().split_once(['x', 'X']).ok_or_else(bad)?;
    let num = |t: &str| -> Result<usize, ParamError> {
        let t = t.trim();
        if t.is_empty() || t.len() > 7 || !t.bytes().all(|b| b.is_ascii_digit()) {
            return Err(bad());
        }
        t.parse().map_err(|_| bad())
    };
    let (w, h) = (num(w)?, num(h)?);
    check_cells(w, h).map_err(|_| bad())?;
    Ok((w, h))
}

/// Checks a grid size.
pub fn check_cells(w: usize, h: usize) -> Result<(), ParamError> {
    if w == 0 || h == 0 || w > MAX_CELLS_SIDE || h > MAX_CELLS_SIDE || w * h > MAX_CELLS {
        return Err(ParamError::new(
            "cells",
            format!("{w}x{h}"),
            &format!("1 <= W, H <= {MAX_CELLS_SIDE} and W * H <= {MAX_CELLS}"),
        ));
    }
    Ok(())
}

/// The four unit tiles of a cell state: (warp, weft) for weft over and for warp over.
pub struct UnitTiles {
    /// [weft-over cell, warp-over cell] x [warp, weft].
    pub meshes: [[crate::mesh::Mesh; 2]; 2],
}

/// Mirror in z.
pub const MZ: DMat3 = DMat3::from_cols(DVec3::X, DVec3::Y, DVec3::NEG_Z);

impl UnitTiles {
    /// From a tile.
    pub fn new(tile: &Tile) -> Self {
        let w = &tile.warp;
        Self {
            meshes: [
                [w.clone(), symmetric(w, M)],
                [symmetric(w, MZ), symmetric(w, MZ * M)],
            ],
        }
    }

    /// The unit mesh of a thread in a cell of the given state.
    pub fn get(&self, warp_over: bool, thread: Thread) -> &crate::mesh::Mesh {
        &self.meshes[warp_over as usize][(thread == Thread::Weft) as usize]
    }
}

/// A cell of a hexahedral layout.
pub struct HexCell {
    /// Grid row.
    pub row: usize,
    /// Grid column.
    pub col: usize,
    /// Its geometry.
    pub hexa: Hexa,
    /// The cell's frame (a proper rigid motion, local -> world): types are stored in the frame
    /// of their first cell.
    pub frame: DMat4,
}

/// Inverse of a rigid motion.
pub fn rigid_inverse(m: DMat4) -> DMat4 {
    let r = DMat3::from_mat4(m);
    let t = m.w_axis.truncate();
    let ri = r.transpose();
    DMat4::from_cols(
        ri.x_axis.extend(0.0),
        ri.y_axis.extend(0.0),
        ri.z_axis.extend(0.0),
        (-(ri * t)).extend(1.0),
    )
}

/// Applies a rigid motion (or any affine map) to a mesh's positions.
pub fn apply(m: DMat4, mesh: &crate::mesh::Mesh) -> crate::mesh::Mesh {
    let mut out = mesh.clone();
    for p in &mut out.positions {
        *p = m.transform_point3(*p);
    }
    out
}

/// Maps both tiles of every cell, classifies them and places them.
pub fn assemble_hex(
    spec: &WeaveSpec,
    tile: &Tile,
    cells: &[HexCell],
    progress: &dyn Progress,
) -> Result<(Vec<TileType>, Vec<Placed>), WeaveError> {
    let units = UnitTiles::new(tile);
    progress.start("mapping tiles", cells.len() as u64);
    let world: Vec<Result<[crate::mesh::Mesh; 2], WeaveError>> = cells
        .par_iter()
        .map(|c| {
            let over = spec.pattern.warp_over(c.row, c.col);
            let map = |t| {
                c.hexa
                    .map_mesh(units.get(over, t))
                    .map_err(|source| WeaveError::Cell {
                        row: c.row,
                        col: c.col,
                        source,
                    })
            };
            let r = Ok([map(Thread::Warp)?, map(Thread::Weft)?]);
            progress.advance(1);
            r
        })
        .collect();
    progress.finish();
    let mut meshes = Vec::with_capacity(2 * cells.len());
    for w in world {
        meshes.extend(w?);
    }
    progress.start("recognising tile types", meshes.len() as u64);
    let classes = classify(&meshes, CONGRUENT_MM, &|| progress.advance(1));
    progress.finish();
    let labels: Vec<String> = (0..classes.classes.len()).map(label).collect();
    let types: Vec<TileType> = classes
        .classes
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let frame = cells[c.first / 2].frame;
            let mesh = apply(rigid_inverse(frame), &meshes[c.first]);
            TileType {
                label: labels[k].clone(),
                volume_mm3: mesh.volume(),
                mesh,
                count: c.count,
                mirror_of: c.mirror_of.map(|a| labels[a].clone()),
            }
        })
        .collect();
    let mut tiles = Vec::with_capacity(meshes.len());
    for (i, (k, g)) in classes.members.iter().enumerate() {
        let cell = &cells[i / 2];
        let thread = if i.is_multiple_of(2) {
            Thread::Warp
        } else {
            Thread::Weft
        };
        let over = spec.pattern.warp_over(cell.row, cell.col) == (thread == Thread::Warp);
        let first_frame = cells[classes.classes[*k].first / 2].frame;
        let transform = g.matrix() * first_frame;
        let ty = &types[*k];
        let placed_mesh = crate::mesh::Mesh {
            positions: g.map.iter().map(|&j| meshes[i].positions[j]).collect(),
            faces: ty.mesh.faces.clone(),
            kinds: ty.mesh.kinds.clone(),
        };
        tiles.push(Placed {
            row: cell.row,
            col: cell.col,
            thread,
            over,
            type_index: *k,
            transform,
            mesh: placed_mesh,
        });
    }
    Ok((types, tiles))
}

/// Builds a weave: validates the request, runs the hang-together test and lays out the tiles.
pub fn build(spec: &WeaveSpec, tile: &Tile, progress: &dyn Progress) -> Result<Weave, WeaveError> {
    check_cells(spec.cols, spec.rows)?;
    let verdict = hang::hang_together(&spec.pattern.matrix);
    if let (false, Some(l)) = (spec.allow_falling_apart, &verdict.liftable) {
        return Err(WeaveError::FallsApart {
            spec: spec.pattern.spec.clone(),
            warps: l.warps.clone(),
            wefts: l.wefts.clone(),
        });
    }
    let cell_mm = tile.params.size_mm;
    let thickness_mm = spec.thickness_mm.unwrap_or(cell_mm);
    validate_size("thickness", thickness_mm)?;
    let (types, tiles, radius_mm) = match spec.layout {
        LayoutKind::Planar => {
            let (t, p) = planar::layout(spec, tile);
            (t, p, None)
        }
        LayoutKind::Cylinder => {
            let geo = cylinder::Ring::new(spec, cell_mm, thickness_mm)?;
            let cells = geo.cells(spec)?;
            let (t, p) = assemble_hex(spec, tile, &cells, progress)?;
            (t, p, Some(geo.radius_mm))
        }
        LayoutKind::HeightField => {
            let cells = height_field::cells(spec, cell_mm, thickness_mm)?;
            let (t, p) = assemble_hex(spec, tile, &cells, progress)?;
            (t, p, None)
        }
    };
    Ok(Weave {
        spec: spec.clone(),
        cell_mm,
        thickness_mm,
        radius_mm,
        verdict,
        types,
        tiles,
    })
}

/// A weave request as users write it (command-line flags or the `[weave]` job section).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WeaveRequest {
    /// The pattern spec.
    pub pattern: String,
    /// `planar`, `cylinder` or `height-field`.
    pub layout: String,
    /// `WxH`.
    pub cells: String,
    /// Cylinder only.
    pub radius_mm: Option<f64>,
    /// Cylinder and height field only.
    pub thickness_mm: Option<f64>,
    /// Height field only: `saddle`, `dome`, `wave` or a path ending in `.csv`.
    pub surface: Option<String>,
    /// Height field with a built-in surface only.
    pub amplitude_mm: Option<f64>,
    /// Build a design that falls apart anyway.
    pub allow_falling_apart: bool,
}

impl WeaveSpec {
    /// Validates a request for tiles of `cell_mm`. `read_csv` reads a surface file (its error is reported as is).
    /// `key` prefixes value names in messages (`""` for flags, `"weave."` for a job).
    pub fn from_request(
        r: &WeaveRequest,
        key: &str,
        cell_mm: f64,
        read_csv: &dyn Fn(&str) -> Result<String, String>,
    ) -> Result<WeaveSpec, WeaveError> {
        // Job keys carry their unit (radius_mm); flags do not (--radius).
        let named = |mut e: ParamError| {
            let unit =
                !key.is_empty() && ["radius", "thickness", "amplitude"].contains(&e.name.as_str());
            e.name = format!("{key}{}{}", e.name, if unit { "_mm" } else { "" });
            e
        };
        let pattern = Pattern::parse(&r.pattern)?;
        let layout = LayoutKind::parse(&r.layout).map_err(named)?;
        let (cols, rows) = parse_cells(&r.cells).map_err(named)?;
        let only = |name: &str, set: bool, ok: bool, allowed: &str| -> Result<(), WeaveError> {
            if set && !ok {
                return Err(named(ParamError::new(
                    name,
                    format!("given with layout {}", layout.name()),
                    allowed,
                ))
                .into());
            }
            Ok(())
        };
        let cyl = layout == LayoutKind::Cylinder;
        let hf = layout == LayoutKind::HeightField;
        only(
            "radius",
            r.radius_mm.is_some(),
            cyl,
            "only with layout cylinder",
        )?;
        only(
            "thickness",
            r.thickness_mm.is_some(),
            cyl || hf,
            "only with layout cylinder or height-field (a planar slab is one cell thick)",
        )?;
        only(
            "surface",
            r.surface.is_some(),
            hf,
            "only with layout height-field",
        )?;
        only(
            "amplitude",
            r.amplitude_mm.is_some(),
            hf && !r.surface.as_deref().is_some_and(|s| s.ends_with(".csv")),
            "only with layout height-field and a built-in surface (saddle, dome, wave)",
        )?;
        if let Some(t) = r.thickness_mm {
            validate_size("thickness", t).map_err(named)?;
        }
        if let Some(x) = r.radius_mm
            && !(x.is_finite() && x > 0.0)
        {
            return Err(named(ParamError::new("radius", x, "0 < radius <= 1e6 (mm)")).into());
        }
        let surface = if hf {
            let name = r.surface.as_deref().unwrap_or("dome");
            Some(if name.to_ascii_lowercase().ends_with(".csv") {
                let text = read_csv(name).map_err(WeaveError::Surface)?;
                Surface::from_csv(name, &text)?
            } else {
                Surface::builtin(name, r.amplitude_mm.unwrap_or(cell_mm)).map_err(|e| match e {
                    WeaveError::Param(p) => WeaveError::Param(named(p)),
                    e => e,
                })?
            })
        } else {
            None
        };
        Ok(WeaveSpec {
            pattern,
            layout,
            cols,
            rows,
            radius_mm: r.radius_mm,
            thickness_mm: r.thickness_mm,
            surface,
            allow_falling_apart: r.allow_falling_apart,
        })
    }
}

#[cfg(test)]
mod fuzz {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 512, failure_persistence: None, ..ProptestConfig::default() })]

        /// Grid sizes: never a panic, accepted values are in range, errors are one line.
        #[test]
        fn cells_parser(s in "\\PC{0,12}|[0-9]{0,6}[xX][0-9]{0,6}") {
            match parse_cells(&s) {
                Ok((w, h)) => prop_assert!(w >= 1 && h >= 1 && w * h <= MAX_CELLS),
                Err(e) => prop_assert!(!e.to_string().contains('\n')),
            }
        }

        /// Height CSVs: never a panic; errors are one line.
        #[test]
        fn csv_parser(s in "\\PC{0,80}|([-0-9.eE, ]{0,12}\n){0,5}") {
            match Surface::from_csv("f.csv", &s) {
                Ok(surface) => {
                    if let Err(e) = surface.heights(2, 2) {
                        prop_assert!(!e.to_string().contains('\n'));
                    }
                }
                Err(e) => prop_assert!(!e.to_string().contains('\n')),
            }
        }
    }
}
