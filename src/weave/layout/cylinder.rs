//! The cylinder: the rows wrap around the x axis, the columns run along it.
//!
//! `cols` cells along the axis (x), `rows` cells around it. Cell (R, C) spans
//! x in [(C - 1/2), (C + 1/2)] x cell_mm and the angles [(R - 1/2), (R + 1/2)] x 2 pi / rows,
//! measured from +z towards +y (a right-handed turn about -x), so that row R + 1 follows row R
//! in the +y direction of the cell frame. Its inner and outer faces are chords at the distances
//! radius -+ thickness/2 from the axis (the apothems); its side faces lie in planes through the
//! axis; the cube's x maps to the axis, y to the tangential direction, z to the outward radial
//! direction, so the over thread of a cell is on the outside.
//!
//! Corner angles are computed once per boundary index k mod rows, so the last row's upper
//! face is bit for bit the first row's lower face: the ring closes exactly.
//!
//! Cell frame (types are stored in it): origin at the cell centre, x along the axis, y
//! tangential (increasing row), z radially outward.

use super::super::WeaveSpec;
use super::HexCell;
use crate::params::ParamError;
use crate::weave::WeaveError;
use crate::weave::hexa::Hexa;
use glam::{DMat3, DMat4, DVec3};

/// The ring's geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct Ring {
    /// Cells around.
    pub around: usize,
    /// Cell size along the axis (mm).
    pub cell_mm: f64,
    /// Axis to cell centres (mm).
    pub radius_mm: f64,
    /// Radial depth (mm).
    pub thickness_mm: f64,
    /// (sin, cos) of every boundary angle.
    boundary: Vec<(f64, f64)>,
}

impl Ring {
    /// Validates the radius against the thickness and the cells around.
    pub fn new(spec: &WeaveSpec, cell_mm: f64, thickness_mm: f64) -> Result<Self, WeaveError> {
        let around = spec.rows;
        if around < 3 {
            return Err(ParamError::new(
                "cells",
                format!("{}x{}", spec.cols, spec.rows),
                "a cylinder needs at least 3 cells around (H >= 3 in WxH)",
            )
            .into());
        }
        let pr = spec.pattern.period().0;
        if !around.is_multiple_of(pr) {
            return Err(ParamError::new(
                "cells",
                format!("{}x{}", spec.cols, spec.rows),
                &format!(
                    "a number of cells around (H) that the pattern's row period {pr} divides, \
                     so the weave closes (e.g. {}x{})",
                    spec.cols,
                    (around / pr).max(1) * pr
                ),
            )
            .into());
        }
        let half = std::f64::consts::PI / around as f64;
        let default_r = cell_mm / (2.0 * half.tan());
        let radius_mm = spec.radius_mm.unwrap_or(default_r);
        let min = thickness_mm / 2.0;
        if !(radius_mm.is_finite() && radius_mm > min && radius_mm <= 1e6) {
            return Err(ParamError::new(
                "radius",
                radius_mm,
                &format!(
                    "{min} < radius <= 1e6 mm (with thickness {thickness_mm} mm and {around} \
                     cells around the inner faces must stay outside the axis; the default \
                     {default_r:.3} mm makes the cells square)"
                ),
            )
            .into());
        }
        let boundary = (0..around)
            .map(|k| (2.0 * k as f64 - 1.0) * half)
            .map(|a| (a.sin(), a.cos()))
            .collect();
        Ok(Self {
            around,
            cell_mm,
            radius_mm,
            thickness_mm,
            boundary,
        })
    }

    /// Distance of a chord's ends from the axis, for the apothem `a`.
    fn corner_radius(&self, a: f64) -> f64 {
        a / (std::f64::consts::PI / self.around as f64).cos()
    }

    /// Corner (i, j, k) of cell (row, col).
    pub fn corner(&self, row: usize, col: usize, i: usize, j: usize, k: usize) -> DVec3 {
        let x = (col as f64 + i as f64 - 0.5) * self.cell_mm;
        let apothem = self.radius_mm + (k as f64 - 0.5) * self.thickness_mm;
        let rho = self.corner_radius(apothem);
        let (s, c) = self.boundary[(row + j) % self.around];
        DVec3::new(x, rho * s, rho * c)
    }

    /// The cell frame of (row, col): translate(C cell, 0, 0) turn(row) translate(0, 0, radius).
    pub fn frame(&self, row: usize, col: usize) -> DMat4 {
        let a = 2.0 * std::f64::consts::PI * row as f64 / self.around as f64;
        // A turn taking +z towards +y: rotation by -a about x.
        let rot = DMat3::from_rotation_x(-a);
        DMat4::from_cols(
            rot.x_axis.extend(0.0),
            rot.y_axis.extend(0.0),
            rot.z_axis.extend(0.0),
            (DVec3::new(col as f64 * self.cell_mm, 0.0, 0.0) + rot * DVec3::Z * self.radius_mm)
                .extend(1.0),
        )
    }

    /// The volume of the ring: cols x cell x (polygon annulus area).
    pub fn volume(&self, cols: usize) -> f64 {
        let t = (std::f64::consts::PI / self.around as f64).tan();
        cols as f64
            * self.cell_mm
            * self.around as f64
            * 2.0
            * self.radius_mm
            * self.thickness_mm
            * t
    }

    /// Every cell, row by row.
    pub fn cells(&self, spec: &WeaveSpec) -> Result<Vec<HexCell>, WeaveError> {
        let mut out = Vec::with_capacity(spec.rows * spec.cols);
        for row in 0..spec.rows {
            for col in 0..spec.cols {
                let corners = std::array::from_fn(|c| {
                    self.corner(row, col, c & 1, (c >> 1) & 1, (c >> 2) & 1)
                });
                let hexa =
                    Hexa::new(corners).map_err(|source| WeaveError::Cell { row, col, source })?;
                out.push(HexCell {
                    row,
                    col,
                    hexa,
                    frame: self.frame(row, col),
                });
            }
        }
        Ok(out)
    }
}
