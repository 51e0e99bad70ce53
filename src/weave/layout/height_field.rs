//! The height field: a slab of thickness 2T over z = h(x, y) (paper, section 4.3).
//!
//! Grid corners (i, j), 0 <= i <= cols, 0 <= j <= rows, sit at x = (i - 1/2) cell_mm,
//! y = (j - 1/2) cell_mm (so cell (R, C) is centred over (C, R) x cell_mm, as on a planar slab)
//! with heights h(i, j). Cell (R, C) has the corners (C + i, R + j, h(C + i, R + j) + (2k - 1) T):
//! vertical edges at the grid corners, planar vertical side faces, and top and bottom faces
//! split along the same corner diagonal when they are not planar (see [`crate::weave::hexa`]).
//!
//! Surfaces: `saddle` h = A u v, `dome` h = A (1 - (u^2 + v^2) / 2), `wave` h = A sin(pi u),
//! with u = 2 i / cols - 1 and v = 2 j / rows - 1 in [-1, 1] and A the amplitude (mm); or a CSV
//! of (rows + 1) lines of (cols + 1) heights in mm, the first line being j = 0 (the lowest y).
//!
//! Cell frame (types are stored in it): the cell centre as origin, world axes.

use super::super::WeaveSpec;
use super::HexCell;
use crate::weave::WeaveError;
use crate::weave::hexa::Hexa;
use glam::{DMat4, DVec3};

/// A height-field surface.
#[derive(Debug, Clone, PartialEq)]
pub enum Surface {
    /// h = A u v.
    Saddle {
        /// Amplitude A (mm).
        amplitude_mm: f64,
    },
    /// h = A (1 - (u^2 + v^2) / 2).
    Dome {
        /// Amplitude A (mm).
        amplitude_mm: f64,
    },
    /// h = A sin(pi u).
    Wave {
        /// Amplitude A (mm).
        amplitude_mm: f64,
    },
    /// Heights at the grid corners: `heights[j][i]` (mm), from a CSV file.
    Grid {
        /// Where they came from (for messages and placements.json).
        source: String,
        /// (rows + 1) rows of (cols + 1) heights.
        heights: Vec<Vec<f64>>,
    },
}

/// Largest accepted amplitude or CSV height magnitude (mm).
pub const MAX_HEIGHT_MM: f64 = 1e5;

impl Surface {
    /// A built-in surface by name.
    pub fn builtin(name: &str, amplitude_mm: f64) -> Result<Surface, WeaveError> {
        if !(amplitude_mm.is_finite() && amplitude_mm.abs() <= MAX_HEIGHT_MM) {
            return Err(crate::params::ParamError::new(
                "amplitude",
                amplitude_mm,
                "-100000 <= amplitude <= 100000 (mm)",
            )
            .into());
        }
        match name {
            "saddle" => Ok(Surface::Saddle { amplitude_mm }),
            "dome" => Ok(Surface::Dome { amplitude_mm }),
            "wave" => Ok(Surface::Wave { amplitude_mm }),
            _ => Err(crate::params::ParamError::new(
                "surface",
                name,
                "saddle, dome, wave or a .csv file of heights",
            )
            .into()),
        }
    }

    /// Heights from CSV text: lines of comma-separated numbers (mm); blank lines and lines
    /// starting with `#` are skipped; a UTF-8 byte-order mark is ignored.
    pub fn from_csv(source: &str, text: &str) -> Result<Surface, WeaveError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut heights: Vec<Vec<f64>> = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let mut row = Vec::new();
            for (k, cell) in line.split(',').enumerate() {
                let cell = cell.trim();
                let v: f64 = cell.parse().map_err(|_| {
                    WeaveError::Surface(format!(
                        "{source}: line {}, value {}: {:?} is not a number; allowed decimal \
                         heights in mm separated by commas",
                        n + 1,
                        k + 1,
                        shorten(cell)
                    ))
                })?;
                if !(v.is_finite() && v.abs() <= MAX_HEIGHT_MM) {
                    return Err(WeaveError::Surface(format!(
                        "{source}: line {}, value {}: height = {v} is out of range; allowed \
                         -100000 <= height <= 100000 (mm)",
                        n + 1,
                        k + 1
                    )));
                }
                row.push(v);
            }
            heights.push(row);
        }
        Ok(Surface::Grid {
            source: source.to_owned(),
            heights,
        })
    }

    /// The name shown in placements.json: `saddle`, `dome`, `wave` or the CSV's path.
    pub fn name(&self) -> String {
        match self {
            Surface::Saddle { .. } => "saddle".into(),
            Surface::Dome { .. } => "dome".into(),
            Surface::Wave { .. } => "wave".into(),
            Surface::Grid { source, .. } => source.clone(),
        }
    }

    /// The amplitude of a built-in surface.
    pub fn amplitude_mm(&self) -> Option<f64> {
        match self {
            Surface::Saddle { amplitude_mm }
            | Surface::Dome { amplitude_mm }
            | Surface::Wave { amplitude_mm } => Some(*amplitude_mm),
            Surface::Grid { .. } => None,
        }
    }

    /// Heights at every grid corner: `[j][i]`, checked against the grid size.
    pub fn heights(&self, cols: usize, rows: usize) -> Result<Vec<Vec<f64>>, WeaveError> {
        let uv = |i: usize, j: usize| {
            (
                2.0 * i as f64 / cols as f64 - 1.0,
                2.0 * j as f64 / rows as f64 - 1.0,
            )
        };
        let f: Box<dyn Fn(f64, f64) -> f64> = match *self {
            Surface::Saddle { amplitude_mm: a } => Box::new(move |u, v| a * u * v),
            Surface::Dome { amplitude_mm: a } => {
                Box::new(move |u, v| a * (1.0 - 0.5 * (u * u + v * v)))
            }
            Surface::Wave { amplitude_mm: a } => {
                Box::new(move |u, _| a * (std::f64::consts::PI * u).sin())
            }
            Surface::Grid {
                ref source,
                ref heights,
            } => {
                if heights.len() != rows + 1 {
                    return Err(WeaveError::Surface(format!(
                        "{source}: {} rows of heights; allowed exactly rows + 1 = {} (one line \
                         per grid line y, for --cells {cols}x{rows})",
                        heights.len(),
                        rows + 1
                    )));
                }
                if let Some((j, r)) = heights
                    .iter()
                    .enumerate()
                    .find(|(_, r)| r.len() != cols + 1)
                {
                    return Err(WeaveError::Surface(format!(
                        "{source}: row {j} has {} heights; allowed exactly cols + 1 = {} (for \
                         --cells {cols}x{rows})",
                        r.len(),
                        cols + 1
                    )));
                }
                return Ok(heights.clone());
            }
        };
        Ok((0..=rows)
            .map(|j| {
                (0..=cols)
                    .map(|i| {
                        let (u, v) = uv(i, j);
                        f(u, v)
                    })
                    .collect()
            })
            .collect())
    }
}

fn shorten(s: &str) -> String {
    if s.chars().count() > 20 {
        s.chars().take(20).collect::<String>() + "..."
    } else {
        s.to_owned()
    }
}

/// Every cell of the height field, row by row.
pub fn cells(
    spec: &WeaveSpec,
    cell_mm: f64,
    thickness_mm: f64,
) -> Result<Vec<HexCell>, WeaveError> {
    let surface = spec.surface.clone().unwrap_or(Surface::Dome {
        amplitude_mm: cell_mm,
    });
    let h = surface.heights(spec.cols, spec.rows)?;
    let t = 0.5 * thickness_mm;
    let mut out = Vec::with_capacity(spec.rows * spec.cols);
    for row in 0..spec.rows {
        for col in 0..spec.cols {
            let corners: [DVec3; 8] = std::array::from_fn(|c| {
                let (i, j, k) = (c & 1, (c >> 1) & 1, (c >> 2) & 1);
                DVec3::new(
                    (col as f64 + i as f64 - 0.5) * cell_mm,
                    (row as f64 + j as f64 - 0.5) * cell_mm,
                    h[row + j][col + i] + (2.0 * k as f64 - 1.0) * t,
                )
            });
            let hexa =
                Hexa::new(corners).map_err(|source| WeaveError::Cell { row, col, source })?;
            let frame = DMat4::from_translation(hexa.centre());
            out.push(HexCell {
                row,
                col,
                hexa,
                frame,
            });
        }
    }
    Ok(out)
}
