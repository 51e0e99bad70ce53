//! Validated loft parameters: the layout, the sampling, the control curves and the size.
//!
//! Every value is checked on construction ([`LoftParams::validate`]); an error names the
//! setting (as the command line or the job spells it, with the prefix the caller gives) and the
//! allowed range. Lengths are relative: the control-line length is in cell sides, the
//! extrusion depth in layer spacings; only `size_mm` is in millimetres.

use crate::params::ParamError;

/// Largest grid side (cells per row).
pub const MAX_CELLS: usize = 64;
/// Largest number of sites per control line.
pub const MAX_SITES: usize = 500;
/// Largest number of layers.
pub const MAX_LAYERS: usize = 1001;
/// Largest total number of sites per layer (lines x sites): bounds the Voronoi work.
pub const MAX_SITES_PER_LAYER: usize = 20_000;
/// Longest control line (cell sides): beyond it lines overlap their neighbours on the top
/// layer already, whatever the rotation.
pub const MAX_LENGTH: f64 = 4.0;
/// Largest ramp control-point count.
pub const MAX_RAMP_POINTS: usize = 1000;
/// Smallest ramp scale: a line shrunk further has all its sites within a hair of its centre.
pub const MIN_RAMP_SCALE: f64 = 0.01;
/// Largest ramp scale.
pub const MAX_RAMP_SCALE: f64 = 4.0;
/// Domain edge range (mm).
pub const SIZE_RANGE_MM: (f64, f64) = (1.0, 5000.0);

/// The 2-way 2-fold pattern of the control lines on the top layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pattern {
    /// Plain weave: one line per cell, horizontal and vertical in a checkerboard.
    Plain,
    /// 2/2 twill: every line spans two cells (a float), the floats step one cell per row.
    Twill,
}

impl Pattern {
    /// Parses `plain` or `twill`.
    pub fn parse(s: &str, name: &str) -> Result<Self, ParamError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "plain" => Ok(Pattern::Plain),
            "twill" => Ok(Pattern::Twill),
            _ => Err(ParamError::new(name, s, "plain, twill")),
        }
    }

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Pattern::Plain => "plain",
            Pattern::Twill => "twill",
        }
    }

    /// The grid side must be a multiple of this for the layout to be periodic.
    pub fn period(self) -> usize {
        match self {
            Pattern::Plain => 2,
            Pattern::Twill => 4,
        }
    }
}

/// How the rotation advances over the layers (it always totals `rotation_deg`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rate {
    /// Even steps per layer (the thesis).
    Uniform,
    /// Smoothstep `3t^2 - 2t^3`: slow at the top and bottom, fastest in the middle.
    Ease,
}

impl Rate {
    /// Parses `uniform` or `ease`.
    pub fn parse(s: &str, name: &str) -> Result<Self, ParamError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "uniform" => Ok(Rate::Uniform),
            "ease" => Ok(Rate::Ease),
            _ => Err(ParamError::new(name, s, "uniform, ease")),
        }
    }

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Rate::Uniform => "uniform",
            Rate::Ease => "ease",
        }
    }

    /// The fraction of the total rotation reached at `t` in [0, 1] (top 0, bottom 1).
    pub fn at(self, t: f64) -> f64 {
        match self {
            Rate::Uniform => t,
            Rate::Ease => t * t * (3.0 - 2.0 * t),
        }
    }
}

/// The sense of rotation, seen from above (from +y in the thesis frame, +z in the mesh frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sense {
    /// Every line counter-clockwise (the thesis).
    Ccw,
    /// Every line clockwise.
    Cw,
    /// Horizontal lines counter-clockwise, vertical lines clockwise.
    Opposite,
}

impl Sense {
    /// Parses `ccw`, `cw` or `opposite`.
    pub fn parse(s: &str, name: &str) -> Result<Self, ParamError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "ccw" => Ok(Sense::Ccw),
            "cw" => Ok(Sense::Cw),
            "opposite" => Ok(Sense::Opposite),
            _ => Err(ParamError::new(name, s, "ccw, cw, opposite")),
        }
    }

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Sense::Ccw => "ccw",
            Sense::Cw => "cw",
            Sense::Opposite => "opposite",
        }
    }

    /// +1 (counter-clockwise) or -1 for a line that starts horizontal or vertical.
    pub fn sign(self, horizontal: bool) -> f64 {
        match (self, horizontal) {
            (Sense::Ccw, _) | (Sense::Opposite, true) => 1.0,
            _ => -1.0,
        }
    }
}

/// The scaling ramp: the line length factor over the layers, top (t = 0) to bottom (t = 1).
#[derive(Debug, Clone, PartialEq)]
pub enum Ramp {
    /// Control points at even steps from the top to the bottom layer, linearly interpolated
    /// (one point: a constant). The default is `[1]`.
    Points(Vec<f64>),
    /// The built-in inverted bell `1 - (1 - mid) sin^2(pi t)`: 1 at the top and bottom, `mid`
    /// at the middle layer. `None`: the largest `mid` (to 0.01) that keeps the lines apart,
    /// times [`BELL_SAFETY`].
    Bell(Option<f64>),
}

/// The automatic bell's middle scale is the largest clash-free one times this, so that the
/// lines keep a visible distance at the narrowest layer instead of just touching.
pub const BELL_SAFETY: f64 = 0.9;

impl Default for Ramp {
    fn default() -> Self {
        Ramp::Points(vec![1.0])
    }
}

impl Ramp {
    /// Parses `bell`, `bell:MID` or comma-separated scales `1,0.6,1`.
    pub fn parse(s: &str, name: &str) -> Result<Self, ParamError> {
        let t = s.trim();
        let lower = t.to_ascii_lowercase();
        let allowed = "bell, bell:MID or comma-separated scales, each in 0.01..=4 (e.g. 1,0.6,1)";
        if lower == "bell" {
            return Ok(Ramp::Bell(None));
        }
        if let Some(mid) = lower.strip_prefix("bell:") {
            let v: f64 = mid
                .trim()
                .parse()
                .map_err(|_| ParamError::new(name, s, allowed))?;
            check_scale(v, name)?;
            return Ok(Ramp::Bell(Some(v)));
        }
        if t.is_empty() {
            return Err(ParamError::new(name, "\"\" (no points)", allowed));
        }
        let pts = t
            .split(',')
            .map(|p| {
                p.trim()
                    .parse::<f64>()
                    .map_err(|_| ParamError::new(name, s, allowed))
            })
            .collect::<Result<Vec<f64>, _>>()?;
        Self::from_points(pts, name)
    }

    /// A ramp of control points (validated).
    pub fn from_points(pts: Vec<f64>, name: &str) -> Result<Self, ParamError> {
        if pts.is_empty() {
            return Err(ParamError::new(
                name,
                "[] (no points)",
                "1 to 1000 scales, each in 0.01..=4",
            ));
        }
        if pts.len() > MAX_RAMP_POINTS {
            return Err(ParamError::new(
                name,
                format!("{} points", pts.len()),
                "1 to 1000 scales",
            ));
        }
        for &v in &pts {
            check_scale(v, name)?;
        }
        Ok(Ramp::Points(pts))
    }

    /// The scale at `t` in [0, 1] (`mid` is the resolved middle of an automatic bell).
    pub fn at(&self, t: f64, auto_mid: f64) -> f64 {
        match self {
            Ramp::Points(p) if p.len() == 1 => p[0],
            Ramp::Points(p) => {
                let x = t.clamp(0.0, 1.0) * (p.len() - 1) as f64;
                let i = (x.floor() as usize).min(p.len() - 2);
                let f = x - i as f64;
                p[i] * (1.0 - f) + p[i + 1] * f
            }
            Ramp::Bell(mid) => {
                let m = mid.unwrap_or(auto_mid);
                let s = (std::f64::consts::PI * t).sin();
                1.0 - (1.0 - m) * s * s
            }
        }
    }

    /// True for the constant ramp 1 (rotation only).
    pub fn is_identity(&self) -> bool {
        matches!(self, Ramp::Points(p) if p.iter().all(|&v| v == 1.0))
    }

    /// Text form, as parsed.
    pub fn text(&self) -> String {
        match self {
            Ramp::Points(p) => p
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(","),
            Ramp::Bell(None) => "bell".into(),
            Ramp::Bell(Some(m)) => format!("bell:{m}"),
        }
    }
}

fn check_scale(v: f64, name: &str) -> Result<(), ParamError> {
    if v.is_finite() && (MIN_RAMP_SCALE..=MAX_RAMP_SCALE).contains(&v) {
        Ok(())
    } else {
        Err(ParamError::number(
            name,
            v,
            "every scale in 0.01..=4 (a negative or zero scale has no line)",
        ))
    }
}

/// All loft settings.
#[derive(Debug, Clone, PartialEq)]
pub struct LoftParams {
    /// The top layer's pattern.
    pub pattern: Pattern,
    /// Grid side N (N x N cells), a multiple of the pattern's period.
    pub cells: usize,
    /// Voronoi sites per control line.
    pub sites: usize,
    /// Layers M from the top (y = 1) to the bottom (y = -1).
    pub layers: usize,
    /// Control-line length in cell sides (the thesis' l / L).
    pub length: f64,
    /// Sites pushed away from the line's centre: 0 uniform, up to < 1 (the fraction of the
    /// line left free around the centre).
    pub offset: f64,
    /// The scaling ramp.
    pub ramp: Ramp,
    /// Total rotation from the top to the bottom layer (degrees).
    pub rotation_deg: f64,
    /// How the rotation advances.
    pub rate: Rate,
    /// Sense of rotation.
    pub sense: Sense,
    /// Extrusion depth of every layer in layer spacings (1: the layers touch).
    pub depth: f64,
    /// Domain edge (mm): the N x N grid is `size_mm` square.
    pub size_mm: f64,
}

/// Default grid side.
pub const DEFAULT_CELLS: usize = 4;
/// Default sites per line (the thesis).
pub const DEFAULT_SITES: usize = 20;
/// Default layers (the thesis).
pub const DEFAULT_LAYERS: usize = 41;
/// Default line length (cell sides): case 1.
pub const DEFAULT_LENGTH: f64 = 1.2;
/// Default domain edge (mm).
pub const DEFAULT_SIZE_MM: f64 = 100.0;

impl Default for LoftParams {
    fn default() -> Self {
        Self {
            pattern: Pattern::Plain,
            cells: DEFAULT_CELLS,
            sites: DEFAULT_SITES,
            layers: DEFAULT_LAYERS,
            length: DEFAULT_LENGTH,
            offset: 0.0,
            ramp: Ramp::default(),
            rotation_deg: 90.0,
            rate: Rate::Uniform,
            sense: Sense::Ccw,
            depth: 1.0,
            size_mm: DEFAULT_SIZE_MM,
        }
    }
}

impl LoftParams {
    /// Checks every value; `prefix` goes before each setting's name in errors (`"--"` for
    /// flags, `"loft."` for a job).
    pub fn validate(&self, prefix: &str) -> Result<(), ParamError> {
        let n = |k: &str| format!("{prefix}{k}");
        let period = self.pattern.period();
        if self.cells == 0 || self.cells > MAX_CELLS || !self.cells.is_multiple_of(period) {
            return Err(ParamError::new(
                &n("cells"),
                self.cells,
                &format!(
                    "a multiple of {period} in {period}..={MAX_CELLS} for a periodic {} layout",
                    self.pattern.name()
                ),
            ));
        }
        if self.sites == 0 || self.sites > MAX_SITES {
            return Err(ParamError::new(
                &n("sites"),
                self.sites,
                &format!("1..={MAX_SITES}"),
            ));
        }
        let lines = self.line_count();
        if lines * self.sites > MAX_SITES_PER_LAYER {
            return Err(ParamError::new(
                &n("sites"),
                self.sites,
                &format!("at most {MAX_SITES_PER_LAYER} sites per layer ({lines} lines x sites)"),
            ));
        }
        if self.layers < 2 || self.layers > MAX_LAYERS {
            return Err(ParamError::new(
                &n("layers"),
                self.layers,
                &format!("2..={MAX_LAYERS}"),
            ));
        }
        if !(self.length.is_finite() && self.length > 0.0 && self.length <= MAX_LENGTH) {
            return Err(ParamError::number(
                &n("length"),
                self.length,
                "0 < length <= 4 (cell sides)",
            ));
        }
        if !(self.offset.is_finite() && (0.0..1.0).contains(&self.offset)) {
            return Err(ParamError::number(
                &n("offset"),
                self.offset,
                "0 <= offset < 1",
            ));
        }
        if !(self.rotation_deg.is_finite() && self.rotation_deg.abs() <= 360.0) {
            return Err(ParamError::number(
                &n("rotation"),
                self.rotation_deg,
                "-360..=360 (degrees)",
            ));
        }
        if !(self.depth.is_finite() && self.depth > 0.0 && self.depth <= 4.0) {
            return Err(ParamError::number(
                &n("depth"),
                self.depth,
                "0 < depth <= 4 (layer spacings)",
            ));
        }
        let (lo, hi) = SIZE_RANGE_MM;
        if !(self.size_mm.is_finite() && (lo..=hi).contains(&self.size_mm)) {
            return Err(ParamError::number(
                &n("size"),
                self.size_mm,
                &format!("{lo}..={hi} (mm)"),
            ));
        }
        Ok(())
    }

    /// Number of control lines on a layer.
    pub fn line_count(&self) -> usize {
        match self.pattern {
            Pattern::Plain => self.cells * self.cells,
            Pattern::Twill => self.cells * self.cells / 2,
        }
    }

    /// The cell side in domain units (the domain is 2 wide).
    pub fn cell(&self) -> f64 {
        2.0 / self.cells as f64
    }

    /// The layer spacing in domain units.
    pub fn spacing(&self) -> f64 {
        2.0 / (self.layers - 1) as f64
    }

    /// Millimetres per domain unit.
    pub fn mm(&self) -> f64 {
        self.size_mm / 2.0
    }

    /// `t` in [0, 1] of layer `i` (0 top).
    pub fn t(&self, i: usize) -> f64 {
        i as f64 / (self.layers - 1) as f64
    }

    /// The height y (domain units) of layer `i`: 1 at the top, -1 at the bottom.
    pub fn y(&self, i: usize) -> f64 {
        1.0 - 2.0 * self.t(i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramps_parse_and_interpolate() {
        let r = Ramp::parse("1,0.5,1", "ramp").unwrap();
        assert_eq!(r.at(0.0, 0.0), 1.0);
        assert_eq!(r.at(0.5, 0.0), 0.5);
        assert!((r.at(0.25, 0.0) - 0.75).abs() < 1e-15);
        let b = Ramp::parse("bell:0.6", "ramp").unwrap();
        assert_eq!(b.at(0.0, 0.0), 1.0);
        assert!((b.at(0.5, 0.0) - 0.6).abs() < 1e-15);
        assert!((b.at(1.0, 0.0) - 1.0).abs() < 1e-15);
        for bad in ["", "1,-0.5", "x", "bell:0", "1,,2", "nan"] {
            assert!(Ramp::parse(bad, "--ramp").is_err(), "{bad}");
        }
        let e = Ramp::parse("1,-0.5", "--ramp").unwrap_err().to_string();
        assert!(e.contains("--ramp") && e.contains("-0.5"), "{e}");
        assert!(Ramp::from_points(vec![], "loft.ramp").is_err());
    }

    #[test]
    fn counts_are_checked() {
        let ok = LoftParams::default();
        ok.validate("--").unwrap();
        for (p, key) in [
            (
                LoftParams {
                    cells: 0,
                    ..ok.clone()
                },
                "--cells",
            ),
            (
                LoftParams {
                    cells: 3,
                    ..ok.clone()
                },
                "--cells",
            ),
            (
                LoftParams {
                    sites: 0,
                    ..ok.clone()
                },
                "--sites",
            ),
            (
                LoftParams {
                    layers: 1,
                    ..ok.clone()
                },
                "--layers",
            ),
            (
                LoftParams {
                    layers: 1_000_000,
                    ..ok.clone()
                },
                "--layers",
            ),
            (
                LoftParams {
                    length: -1.0,
                    ..ok.clone()
                },
                "--length",
            ),
            (
                LoftParams {
                    offset: 1.0,
                    ..ok.clone()
                },
                "--offset",
            ),
            (
                LoftParams {
                    pattern: Pattern::Twill,
                    cells: 6,
                    ..ok.clone()
                },
                "--cells",
            ),
        ] {
            let e = p.validate("--").unwrap_err().to_string();
            assert!(e.starts_with(key), "{e}");
        }
    }
}
