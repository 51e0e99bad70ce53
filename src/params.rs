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
    pub(crate) fn new(name: &str, value: impl fmt::Display, allowed: &str) -> Self {
        Self {
            name: name.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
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
            return Err(ParamError::new("a", self.a, "0 < a <= 1"));
        }
        if !(self.b.is_finite() && (0.0..=1.0).contains(&self.b)) {
            return Err(ParamError::new("b", self.b, "0 <= b <= 1"));
        }
        validate_size("size", self.size_mm)?;
        Smoothing::new(self.smoothing.scheme, self.smoothing.rounds)?;
        Ok(())
    }
}

/// Checks a length in mm: finite, positive and at most [`MAX_SIZE_MM`].
pub fn validate_size(name: &str, mm: f64) -> Result<(), ParamError> {
    if !(mm.is_finite() && mm > 0.0 && mm <= MAX_SIZE_MM) {
        return Err(ParamError::new(
            name,
            mm,
            &format!("0 < {name} <= {MAX_SIZE_MM} (mm)"),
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
        assert_eq!(Scheme::parse("vertex").unwrap(), Scheme::Vertex);
        assert!(
            Scheme::parse("spline")
                .unwrap_err()
                .to_string()
                .contains("spline")
        );
        assert!(Part::parse("both").is_err());
    }
}
