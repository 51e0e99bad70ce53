//! The baseline packer: bounding boxes in shelves, for comparison with [`super::nest`].

use super::{
    NestError, NestOptions, Nesting, Part, Placed, search, shape, too_large, utilisation, validate,
};
use glam::DVec2;
use shape::Prepared;

/// The baseline: each part's axis-aligned bounding box, landscape when it fits (else turned a
/// quarter), left to right in shelves top to bottom, a new sheet when a shelf does not fit.
/// Same errors as [`super::nest`].
pub fn row_pack(parts: &[Part], opts: &NestOptions) -> Result<Nesting, NestError> {
    validate(opts)?;
    let prepared = parts
        .iter()
        .map(|p| shape::prepare(p, 0.0, false))
        .collect::<Result<Vec<Prepared>, _>>()?;
    let (m, s) = (opts.margin_mm, opts.spacing_mm);
    let (uw, uh) = (opts.sheet_w_mm - 2.0 * m, opts.sheet_h_mm - 2.0 * m);
    let (mut sheet, mut x, mut y, mut shelf) = (0usize, m, m, 0.0f64);
    let mut placed = Vec::with_capacity(parts.len());
    for (i, p) in prepared.iter().enumerate() {
        let dims = |a: f64| {
            let (lo, hi) = shape::bbox(p.outline.iter().map(|&q| shape::to_sheet(a, q)));
            (a, lo, hi - lo)
        };
        let flat = dims(0.0);
        let turned = dims(std::f64::consts::FRAC_PI_2);
        let (first, second) = if flat.2.y <= turned.2.y {
            (flat, turned)
        } else {
            (turned, flat)
        };
        let fits =
            |d: &DVec2| d.x <= uw + search::CONTAIN_EPS_MM && d.y <= uh + search::CONTAIN_EPS_MM;
        let (angle, lo, size) = [first, second]
            .into_iter()
            .find(|c| fits(&c.2))
            .ok_or_else(|| too_large(&parts[i], opts))?;
        if x + size.x > opts.sheet_w_mm - m + search::CONTAIN_EPS_MM {
            (x, y, shelf) = (m, y + shelf + s, 0.0);
        }
        if y + size.y > opts.sheet_h_mm - m + search::CONTAIN_EPS_MM {
            (sheet, x, y, shelf) = (sheet + 1, m, m, 0.0);
        }
        placed.push(Placed {
            part: i,
            sheet,
            rotation_rad: angle,
            offset: DVec2::new(x, y) - lo,
        });
        x += size.x + s;
        shelf = shelf.max(size.y);
    }
    let sheets = if placed.is_empty() { 0 } else { sheet + 1 };
    let areas: Vec<f64> = prepared.iter().map(|p| p.area).collect();
    let utilisation = utilisation(&placed, &areas, sheets, opts);
    Ok(Nesting {
        placed,
        sheets,
        utilisation,
    })
}
