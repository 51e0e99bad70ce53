//! Validated tile parameters: the two shape parameters (a, b), the smoothing and the cell size.
//!
//! Every constructor validates; an invalid value is reported as a [`ParamError`] naming the
//! parameter, the offending value and the allowed range. Nothing is clamped silently.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Default height parameter a.
pub const DEFAULT_A: f64 = 0.8;
/// Default width parameter b.
pub const DEFAULT_B: f64 = 0.5;
/// Default cell edge in mm.
pub const DEFAULT_SIZE_MM: f64 = 50.0;
/// Largest accepted number of smoothing rounds.
///
/// Each round doubles the point count (8 * 2^n control points). At n = 6 (512 points) a curve
/// chord of the default 50 mm cell is about 0.55 mm long, a few laser kerfs: further rounds
/// add faces no cutter or folder can resolve while the mesh and the net keep doubling.
pub const MAX_SMOOTHING: u32 = 6;
/// Largest accepted cell edge in mm (a 10 m cell is far beyond any sheet or bed).
pub const MAX_SIZE_MM: f64 = 10_000.0;
/// Smallest accepted cell edge in mm. Mesh files keep 9 decimals (1e-6 mm), so at 1 mm the
/// shortest chord of the finest smoothing (about 0.011 mm) still keeps 4 significant digits;
/// far below that the files are degenerate (`--size 1e-9` would write every vertex as 0), and
/// no cutter or printer makes a sub-millimetre tile anyway.
pub const MIN_SIZE_MM: f64 = 1.0;

/// A parameter outside its allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{name} = {value} is out of range: allowed {allowed}")]
pub struct ParamError {
    /// The parameter's name as the user spells it (CLI flag or job key).
    pub name: String,
    /// The rejected value, as written.
    pub value: String,
    /// The allowed range or set, in words.
    pub allowed: String,
}

impl ParamError {
    /// An error for `name = value`, allowed `allowed` (a range or set, in words).
    pub fn new(name: &str, value: impl fmt::Display, allowed: &str) -> Self {
        Self {
            name: name.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }

    /// Like [`ParamError::new`] for a number, shown short ([`show_number`]).
    pub fn number(name: &str, value: f64, allowed: &str) -> Self {
        Self::new(name, show_number(value), allowed)
    }
}

/// A number as it should appear in a message: the shortest text that reads back as the same
/// value, in exponent form from 1e9 up and below 1e-4 (`1e308`, `5e-324`, not 309 digits).
pub fn show_number(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && a != 0.0 && !(1e-4..1e9).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Subdivision scheme used to smooth the control polygon.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Scheme {
    /// Corner cutting (Chaikin; the curve version of Doo-Sabin).
    #[default]
    Corner,
    /// Vertex insertion (cubic B-spline; the curve version of Catmull-Clark).
    Vertex,
    /// Vertex insertion followed by moving every point to its limit position, as the authors'
    /// generator does.
    Limit,
}

impl Scheme {
    /// All schemes, in a fixed order.
    pub const ALL: [Scheme; 3] = [Scheme::Corner, Scheme::Vertex, Scheme::Limit];

    /// The name used on the command line and in jobs.
    pub fn name(self) -> &'static str {
        match self {
            Scheme::Corner => "corner",
            Scheme::Vertex => "vertex",
            Scheme::Limit => "limit",
        }
    }

    /// Parses a scheme name.
    pub fn parse(s: &str) -> Result<Self, ParamError> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| ParamError::new("scheme", s, "one of corner, vertex, limit"))
    }
}

impl fmt::Display for Scheme {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Smoothing: a scheme applied `rounds` times (0 = the control polygon itself).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
pub struct Smoothing {
    /// The subdivision scheme.
    pub scheme: Scheme,
    /// Number of rounds, 0..=[`MAX_SMOOTHING`].
    pub rounds: u32,
}

impl Smoothing {
    /// No smoothing.
    pub const NONE: Smoothing = Smoothing {
        scheme: Scheme::Corner,
        rounds: 0,
    };

    /// Validated smoothing.
    pub fn new(scheme: Scheme, rounds: u32) -> Result<Self, ParamError> {
        if rounds > MAX_SMOOTHING {
            return Err(ParamError::new(
                "smooth",
                rounds,
                &format!(
                    "0..={MAX_SMOOTHING} (each round doubles the point count; see MAX_SMOOTHING)"
                ),
            ));
        }
        Ok(Self { scheme, rounds })
    }
}

/// Which solid of the cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Part {
    /// The tile below the curve (holds the bottom square, runs along y).
    #[default]
    Warp,
    /// M applied to the warp tile (holds the top square, runs along x).
    Weft,
    /// Both tiles: the whole cell, as two closed solids.
    Cell,
}

impl Part {
    /// All parts, in a fixed order.
    pub const ALL: [Part; 3] = [Part::Warp, Part::Weft, Part::Cell];

    /// The name used on the command line and in jobs.
    pub fn name(self) -> &'static str {
        match self {
            Part::Warp => "warp",
            Part::Weft => "weft",
            Part::Cell => "cell",
        }
    }

    /// Parses a part name.
    pub fn parse(s: &str) -> Result<Self, ParamError> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| ParamError::new("part", s, "one of warp, weft, cell"))
    }
}

/// The parameters of one congruent woven tile.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TileParams {
    /// Height parameter, 0 < a <= 1.
    pub a: f64,
    /// Width parameter, 0 <= b <= 1.
    pub b: f64,
    /// Smoothing of the control polygon.
    pub smoothing: Smoothing,
    /// Cell edge in mm, 0 < size <= [`MAX_SIZE_MM`].
    pub size_mm: f64,
}

impl Default for TileParams {
    fn default() -> Self {
        Self {
            a: DEFAULT_A,
            b: DEFAULT_B,
            smoothing: Smoothing::NONE,
            size_mm: DEFAULT_SIZE_MM,
        }
    }
}

impl TileParams {
    /// Validated parameters.
    pub fn new(a: f64, b: f64, smoothing: Smoothing, size_mm: f64) -> Result<Self, ParamError> {
        let p = Self {
            a,
            b,
            smoothing,
            size_mm,
        };
        p.validate()?;
        Ok(p)
    }

    /// Unsmoothed parameters at the default size.
    pub fn unit(a: f64, b: f64) -> Result<Self, ParamError> {
        Self::new(a, b, Smoothing::NONE, DEFAULT_SIZE_MM)
    }

    /// Checks every field against its range.
    pub fn validate(&self) -> Result<(), ParamError> {
        if !(self.a.is_finite() && self.a > 0.0 && self.a <= 1.0) {
            return Err(ParamError::number("a", self.a, "0 < a <= 1"));
        }
        if !(self.b.is_finite() && (0.0..=1.0).contains(&self.b)) {
            return Err(ParamError::number("b", self.b, "0 <= b <= 1"));
        }
        validate_size("size", self.size_mm)?;
        Smoothing::new(self.smoothing.scheme, self.smoothing.rounds)?;
        Ok(())
    }
}

/// Checks a cell edge or mesh size in mm: finite, in [`MIN_SIZE_MM`]..=[`MAX_SIZE_MM`].
pub fn validate_size(name: &str, mm: f64) -> Result<(), ParamError> {
    if !(mm.is_finite() && (MIN_SIZE_MM..=MAX_SIZE_MM).contains(&mm)) {
        return Err(ParamError::number(
            name,
            mm,
            &format!("{MIN_SIZE_MM} <= {name} <= {MAX_SIZE_MM} (mm)"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_enforced() {
        assert!(TileParams::unit(1.0, 0.0).is_ok());
        assert!(TileParams::unit(1.0, 1.0).is_ok());
        for (a, b) in [
            (0.0, 0.5),
            (1.01, 0.5),
            (0.5, -0.1),
            (0.5, 1.1),
            (f64::NAN, 0.5),
        ] {
            assert!(TileParams::unit(a, b).is_err(), "{a} {b}");
        }
        let e = TileParams::unit(0.5, f64::INFINITY).unwrap_err();
        assert_eq!(e.name, "b");
        assert!(Smoothing::new(Scheme::Limit, MAX_SMOOTHING + 1).is_err());
        assert!(TileParams::new(0.5, 0.5, Smoothing::NONE, 0.0).is_err());
        assert!(TileParams::new(0.5, 0.5, Smoothing::NONE, -3.0).is_err());
        for tiny_or_huge in [1e-9, 5e-324, 0.999, 10_000.5, 1e308] {
            assert!(TileParams::new(0.5, 0.5, Smoothing::NONE, tiny_or_huge).is_err());
        }
        assert!(TileParams::new(0.5, 0.5, Smoothing::NONE, MIN_SIZE_MM).is_ok());
        assert_eq!(Scheme::parse("vertex").unwrap(), Scheme::Vertex);
        assert!(
            Scheme::parse("spline")
                .unwrap_err()
                .to_string()
                .contains("spline")
        );
        assert!(Part::parse("both").is_err());
    }

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(show_number(1e308), "1e308");
        assert_eq!(show_number(5e-324), "5e-324");
        assert_eq!(show_number(-1e-3), "-0.001");
        assert_eq!(show_number(0.8), "0.8");
        assert_eq!(show_number(f64::NEG_INFINITY), "-inf");
        assert_eq!(show_number(f64::NAN), "NaN");
        assert_eq!(show_number(0.0), "0");
        let e = TileParams::unit(1e308, 0.5).unwrap_err().to_string();
        assert_eq!(e, "a = 1e308 is out of range: allowed 0 < a <= 1");
    }
}
