//! The TOML job that drives `wovenfold build`: tile parameters and one section per stage.
//!
//! Every section and key is optional and has a documented default; unknown keys are errors
//! that name the key (serde `deny_unknown_fields`). The embedded default job is
//! [`DEFAULT_JOB`] (`samples/default.toml`), printed by `wovenfold build --print-default`.
//! `[weave]` adds a weave layout; sections for assembly sheets and lofts will join as those
//! stages land.
//!
//! A job read from a file ([`Job::load`]) remembers its folder: every path in it (a material
//! file, catalogues, and the files later sections name) is relative to the job file, not to
//! the current folder ([`Job::resolve`]). Errors name the key as `section.key`; the command
//! line puts the job file's name in front.

use crate::params::{ParamError, Part, Scheme, Smoothing, TileParams};
use crate::unfold::{DEFAULT_RESTARTS, DEFAULT_SEED, DEFAULT_TAB_MM, UnfoldOptions};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The embedded default job.
pub const DEFAULT_JOB: &str = include_str!("../samples/default.toml");

/// A parsed job.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Job {
    /// The tile.
    #[serde(default)]
    pub tile: TileSection,
    /// Which meshes to write.
    #[serde(default)]
    pub output: OutputSection,
    /// The net (unfolding).
    #[serde(default)]
    pub net: NetSection,
    /// Cut and print sheets.
    #[serde(default)]
    pub sheets: SheetsSection,
    /// A weave layout of the tile (absent: the build is about one tile).
    #[serde(default)]
    pub weave: Option<WeaveSection>,
    /// A Delaunay-loft kit (the thesis' woven tiles): when present, `build` makes a loft kit
    /// (`docs/loft.md`) instead of the congruent tile's.
    #[serde(default)]
    pub loft: Option<LoftSection>,
    /// `[magnets]`: the magnet of a weave build (defaults: 6 x 2 mm, margin 1 mm).
    #[serde(default)]
    pub magnets: MagnetsSection,
    /// The folder of the job file (set by [`Job::load`]): relative paths in the job start here.
    #[serde(skip)]
    pub base_dir: Option<PathBuf>,
}

/// `[weave]`: a weave layout (the tile itself stays in `[tile]`). `build` then writes the
/// layout files, unfolds every tile type and puts `count` copies of each on the sheets.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeaveSection {
    /// The pattern spec (`plain`, `twill-2/1`, `2/2/1`, `(C,2)`, `matrix:10/01`, ...).
    pub pattern: String,
    /// `planar`, `cylinder` or `height-field`.
    #[serde(default = "d_layout")]
    pub layout: String,
    /// `WxH`: columns (warps) x rows (wefts).
    pub cells: String,
    /// Cylinder: axis to cell centres (mm).
    #[serde(default)]
    pub radius_mm: Option<f64>,
    /// Cylinder radial depth or height-field slab thickness (mm).
    #[serde(default)]
    pub thickness_mm: Option<f64>,
    /// Height field: `saddle`, `dome`, `wave` or a CSV path (relative to the job file).
    #[serde(default)]
    pub surface: Option<String>,
    /// Height field: amplitude of a built-in surface (mm).
    #[serde(default)]
    pub amplitude_mm: Option<f64>,
    /// Build a design that falls apart anyway.
    #[serde(default)]
    pub allow_falling_apart: bool,
    /// Write `magnets.json` and mark pockets on the nets (`magnets = false` leaves them out).
    #[serde(default = "d_true")]
    pub magnets: bool,
}

/// `[magnets]`: the magnet discs of a weave build (see docs/magnets.md).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MagnetsSection {
    /// Disc diameter (mm), 0 < d <= 100.
    #[serde(default = "d_mag_dia")]
    pub diameter_mm: f64,
    /// Disc height (mm), 0 < h <= 50.
    #[serde(default = "d_mag_h")]
    pub height_mm: f64,
    /// Clearance to the shared region's edge and between the two pockets (mm), >= 0.
    #[serde(default = "d_mag_margin")]
    pub margin_mm: f64,
    /// Depth of the magnet's outer face behind the tile face (mm), 0 to 0.25.
    #[serde(default)]
    pub recess_mm: f64,
}

fn d_mag_dia() -> f64 {
    crate::magnets::DEFAULT_DIAMETER_MM
}
fn d_mag_h() -> f64 {
    crate::magnets::DEFAULT_HEIGHT_MM
}
fn d_mag_margin() -> f64 {
    crate::magnets::DEFAULT_MARGIN_MM
}

impl Default for MagnetsSection {
    fn default() -> Self {
        Self {
            diameter_mm: d_mag_dia(),
            height_mm: d_mag_h(),
            margin_mm: d_mag_margin(),
            recess_mm: 0.0,
        }
    }
}

impl MagnetsSection {
    /// The validated magnet spec (errors name the job keys).
    pub fn spec(&self) -> Result<crate::magnets::MagnetSpec, ParamError> {
        let s = crate::magnets::MagnetSpec {
            diameter_mm: self.diameter_mm,
            height_mm: self.height_mm,
            margin_mm: self.margin_mm,
            recess_mm: self.recess_mm,
        };
        s.validate([
            "magnets.diameter_mm",
            "magnets.height_mm",
            "magnets.margin_mm",
            "magnets.recess_mm",
        ])?;
        Ok(s)
    }
}

fn d_layout() -> String {
    "planar".into()
}

impl WeaveSection {
    /// The request this section describes.
    pub fn request(&self) -> crate::weave::layout::WeaveRequest {
        crate::weave::layout::WeaveRequest {
            pattern: self.pattern.clone(),
            layout: self.layout.clone(),
            cells: self.cells.clone(),
            radius_mm: self.radius_mm,
            thickness_mm: self.thickness_mm,
            surface: self.surface.clone(),
            amplitude_mm: self.amplitude_mm,
            allow_falling_apart: self.allow_falling_apart,
        }
    }
}

/// A `[loft] ramp`: the built-in bell as text (`"bell"`, `"bell:0.6"`, `"1,0.6,1"`) or the
/// scales as an array (`[1, 0.6, 1]`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum RampValue {
    /// `"bell"`, `"bell:MID"` or comma-separated scales.
    Text(String),
    /// Scales from the top to the bottom layer.
    Points(Vec<f64>),
}

/// `[loft]`: Delaunay-loft woven tiles and their stacked-slice kit (`docs/loft.md`). The keys
/// are the `wovenfold loft` flags; defaults are the same.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoftSection {
    /// `plain` or `twill`.
    #[serde(default = "d_loft_pattern")]
    pub pattern: String,
    /// Grid side N.
    #[serde(default = "d_loft_cells")]
    pub cells: usize,
    /// Sites per control line.
    #[serde(default = "d_loft_sites")]
    pub sites: usize,
    /// Layers.
    #[serde(default = "d_loft_layers")]
    pub layers: usize,
    /// Control-line length in cell sides.
    #[serde(default = "d_loft_length")]
    pub length: f64,
    /// Sites pushed off the line's centre, 0 <= offset < 1.
    #[serde(default)]
    pub offset: f64,
    /// Scaling ramp.
    #[serde(default)]
    pub ramp: Option<RampValue>,
    /// Total rotation (degrees).
    #[serde(default = "d_loft_rotation")]
    pub rotation_deg: f64,
    /// `uniform` or `ease`.
    #[serde(default = "d_loft_rate")]
    pub rate: String,
    /// `ccw`, `cw` or `opposite`.
    #[serde(default = "d_loft_sense")]
    pub sense: String,
    /// Extrusion depth in layer spacings.
    #[serde(default = "d_loft_depth")]
    pub depth: f64,
    /// Domain edge (mm).
    #[serde(default = "d_loft_size")]
    pub size_mm: f64,
    /// Mesh formats: obj, stl.
    #[serde(default = "d_formats")]
    pub formats: Vec<String>,
    /// Write the stacked-slice sheets.
    #[serde(default = "d_true")]
    pub sheets: bool,
    /// Board material (name, or a material file relative to the job file).
    #[serde(default = "d_loft_material")]
    pub material: String,
    /// Board thickness (mm) instead of the material's.
    #[serde(default)]
    pub thickness_mm: Option<f64>,
    /// Sheet name or "WxH".
    #[serde(default = "d_loft_sheet")]
    pub sheet: String,
    /// Colour profile.
    #[serde(default = "d_loft_profile")]
    pub profile: String,
    /// Catalogue files, relative to the job file.
    #[serde(default)]
    pub catalogues: Vec<String>,
    /// Rod diameter (mm).
    #[serde(default = "d_loft_rod")]
    pub rod_mm: f64,
    /// Wall between a hole and the slice's edge (mm).
    #[serde(default = "d_loft_margin")]
    pub margin_mm: f64,
    /// Also write the PDF.
    #[serde(default = "d_true")]
    pub pdf: bool,
}

fn d_loft_pattern() -> String {
    "plain".into()
}
fn d_loft_cells() -> usize {
    crate::loft::params::DEFAULT_CELLS
}
fn d_loft_sites() -> usize {
    crate::loft::params::DEFAULT_SITES
}
fn d_loft_layers() -> usize {
    crate::loft::params::DEFAULT_LAYERS
}
fn d_loft_length() -> f64 {
    crate::loft::params::DEFAULT_LENGTH
}
fn d_loft_rotation() -> f64 {
    90.0
}
fn d_loft_rate() -> String {
    "uniform".into()
}
fn d_loft_sense() -> String {
    "ccw".into()
}
fn d_loft_depth() -> f64 {
    1.0
}
fn d_loft_size() -> f64 {
    crate::loft::params::DEFAULT_SIZE_MM
}
fn d_loft_material() -> String {
    "greyboard-1mm".into()
}
fn d_loft_sheet() -> String {
    "bed-600x400".into()
}
fn d_loft_profile() -> String {
    "bureau".into()
}
fn d_loft_rod() -> f64 {
    2.0
}
fn d_loft_margin() -> f64 {
    1.0
}

impl LoftSection {
    /// The loft parameters (validated, errors name `loft.KEY`).
    pub fn params(&self) -> Result<crate::loft::LoftParams, ParamError> {
        use crate::loft::{LoftParams, Pattern, Ramp, Rate, Sense};
        let ramp = match &self.ramp {
            None => Ramp::default(),
            Some(RampValue::Text(t)) => Ramp::parse(t, "loft.ramp")?,
            Some(RampValue::Points(p)) => Ramp::from_points(p.clone(), "loft.ramp")?,
        };
        let p = LoftParams {
            pattern: Pattern::parse(&self.pattern, "loft.pattern")?,
            cells: self.cells,
            sites: self.sites,
            layers: self.layers,
            length: self.length,
            offset: self.offset,
            ramp,
            rotation_deg: self.rotation_deg,
            rate: Rate::parse(&self.rate, "loft.rate")?,
            sense: Sense::parse(&self.sense, "loft.sense")?,
            depth: self.depth,
            size_mm: self.size_mm,
        };
        p.validate("loft.").map_err(|mut e| {
            // The job spells two keys with their unit.
            if e.name == "loft.size" {
                e.name = "loft.size_mm".into();
            } else if e.name == "loft.rotation" {
                e.name = "loft.rotation_deg".into();
            }
            e
        })?;
        Ok(p)
    }
}

/// `[tile]`: the congruent woven tile.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TileSection {
    /// Height parameter, 0 < a <= 1.
    #[serde(default = "d_a")]
    pub a: f64,
    /// Width parameter, 0 <= b <= 1.
    #[serde(default = "d_b")]
    pub b: f64,
    /// Smoothing rounds, 0..=6.
    #[serde(default)]
    pub smooth: u32,
    /// Smoothing scheme: corner, vertex or limit.
    #[serde(default = "d_scheme")]
    pub scheme: String,
    /// Cell edge in mm.
    #[serde(default = "d_size")]
    pub size_mm: f64,
}

fn d_a() -> f64 {
    crate::params::DEFAULT_A
}
fn d_b() -> f64 {
    crate::params::DEFAULT_B
}
fn d_scheme() -> String {
    "limit".into()
}
fn d_size() -> f64 {
    crate::params::DEFAULT_SIZE_MM
}

impl Default for TileSection {
    fn default() -> Self {
        Self {
            a: d_a(),
            b: d_b(),
            smooth: 0,
            scheme: d_scheme(),
            size_mm: d_size(),
        }
    }
}

/// `[output]`: meshes written by the build.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSection {
    /// Parts to write: warp, weft, cell.
    #[serde(default = "d_parts")]
    pub parts: Vec<String>,
    /// Mesh formats: obj, stl.
    #[serde(default = "d_formats")]
    pub formats: Vec<String>,
}

fn d_parts() -> Vec<String> {
    vec!["warp".into(), "weft".into(), "cell".into()]
}
fn d_formats() -> Vec<String> {
    vec!["obj".into(), "stl".into()]
}

impl Default for OutputSection {
    fn default() -> Self {
        Self {
            parts: d_parts(),
            formats: d_formats(),
        }
    }
}

/// `[net]`: the unfolding of the tile.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetSection {
    /// Write the net at all.
    #[serde(default = "d_true")]
    pub enabled: bool,
    /// Glue-tab width in mm (0 = none).
    #[serde(default = "d_tab")]
    pub tabs_mm: f64,
    /// Seed of the general search.
    #[serde(default = "d_seed")]
    pub seed: u64,
    /// Restarts of the general search.
    #[serde(default = "d_restarts")]
    pub restarts: usize,
}

fn d_true() -> bool {
    true
}
fn d_tab() -> f64 {
    DEFAULT_TAB_MM
}
fn d_seed() -> u64 {
    DEFAULT_SEED
}
fn d_restarts() -> usize {
    DEFAULT_RESTARTS
}

impl Default for NetSection {
    fn default() -> Self {
        Self {
            enabled: true,
            tabs_mm: d_tab(),
            seed: d_seed(),
            restarts: d_restarts(),
        }
    }
}

/// `[sheets]`: cut and print sheets of the net.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SheetsSection {
    /// Write sheets at all.
    #[serde(default = "d_true")]
    pub enabled: bool,
    /// Material name (see `wovenfold sheets --list`) or a path to a material TOML file.
    #[serde(default = "d_material")]
    pub material: String,
    /// Sheet name (A4, Letter, A3, bed-600x400, ...) or "WxH" in mm.
    #[serde(default = "d_sheet")]
    pub sheet: String,
    /// Colour profile name.
    #[serde(default = "d_profile")]
    pub profile: String,
    /// Copies of each tile's net (a cell needs 2: warp and weft are the same part).
    #[serde(default = "d_copies")]
    pub copies: usize,
    /// Also write a PDF of the sheets.
    #[serde(default = "d_true")]
    pub pdf: bool,
    /// Laser profiles: valley folds on mirrored back sheets, scored from the back.
    #[serde(default)]
    pub valleys_back: bool,
    /// Catalogue files (materials, sheets, profiles) merged over the built-in templates,
    /// relative to the job file.
    #[serde(default)]
    pub catalogues: Vec<String>,
    /// Where the edge-match numbers go: "faces", "tabs" or "none".
    #[serde(default = "d_labels")]
    pub labels: String,
    /// Font size of the edge-match numbers (mm), at least 2.5.
    #[serde(default = "d_label_mm")]
    pub label_mm: f64,
}

fn d_labels() -> String {
    "faces".into()
}
fn d_label_mm() -> f64 {
    crate::sheets::compose::DEFAULT_LABEL_MM
}

impl SheetsSection {
    /// The layout settings of the sheets (call after [`Job::parse`] validated them).
    pub fn compose_options(&self) -> crate::sheets::compose::ComposeOptions {
        crate::sheets::compose::ComposeOptions {
            labels: crate::sheets::compose::LabelMode::parse(&self.labels).unwrap_or_default(),
            label_mm: self.label_mm,
            ..Default::default()
        }
    }
}

fn d_material() -> String {
    "cardstock-300gsm".into()
}
fn d_sheet() -> String {
    "A4".into()
}
fn d_profile() -> String {
    "boxes".into()
}
fn d_copies() -> usize {
    2
}

impl Default for SheetsSection {
    fn default() -> Self {
        Self {
            enabled: true,
            material: d_material(),
            sheet: d_sheet(),
            profile: d_profile(),
            copies: d_copies(),
            pdf: true,
            valleys_back: false,
            catalogues: Vec::new(),
            labels: d_labels(),
            label_mm: d_label_mm(),
        }
    }
}

/// Largest accepted number of copies in a job.
pub const MAX_COPIES: usize = 1000;

/// A job that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum JobError {
    /// The TOML is malformed or has an unknown key.
    #[error("{0}")]
    Toml(String),
    /// A value is out of range.
    #[error("{0}")]
    Param(#[from] ParamError),
    /// The `[weave]` section is invalid.
    #[error("{0}")]
    Weave(#[from] crate::weave::WeaveError),
    /// Two settings contradict each other.
    #[error("{0}")]
    Conflict(String),
    /// The job file cannot be read.
    #[error("cannot read the job: {0}")]
    Io(String),
}

impl Job {
    /// Reads, parses and validates a job file; relative paths in it are resolved against its
    /// folder (see [`Job::resolve`]).
    pub fn load(path: &Path) -> Result<Self, JobError> {
        let bytes = std::fs::read(path).map_err(|e| JobError::Io(e.to_string()))?;
        let text = String::from_utf8(bytes)
            .map_err(|e| JobError::Toml(format!("the file is not UTF-8 text ({e})")))?;
        let mut job = Self::parse(&text)?;
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
        job.base_dir = Some(dir.map_or_else(|| PathBuf::from("."), Path::to_path_buf));
        Ok(job)
    }

    /// A path written in the job, as the program must open it: relative to the job file's
    /// folder (an absolute path, or any path of a job without a file, stays as written).
    pub fn resolve(&self, path: &str) -> PathBuf {
        match &self.base_dir {
            Some(dir) if Path::new(path).is_relative() => dir.join(path),
            _ => PathBuf::from(path),
        }
    }

    /// The `[sheets] material` value to look up: a material file relative to the job file
    /// when there is one of that name, else the name itself.
    pub fn material_arg(&self) -> String {
        let m = &self.sheets.material;
        let p = self.resolve(m);
        if self.base_dir.is_some() && p.is_file() {
            p.to_string_lossy().into_owned()
        } else {
            m.clone()
        }
    }

    /// The `[sheets] catalogues` files, resolved.
    pub fn catalogue_paths(&self) -> Vec<PathBuf> {
        self.sheets
            .catalogues
            .iter()
            .map(|c| self.resolve(c))
            .collect()
    }

    /// Parses and validates a job (a leading byte order mark and CR or CR LF line endings are
    /// accepted).
    pub fn parse(text: &str) -> Result<Self, JobError> {
        let text = &*crate::text::normalize(text);
        let job: Job = toml::from_str(text).map_err(|e| {
            // One line: the location, the section, toml's message.
            let msg = e.message().trim().replace('\n', " ");
            let at = e
                .span()
                .map(|s| {
                    let before = &text[..s.start.min(text.len())];
                    let line = before.matches('\n').count() + 1;
                    let section = before
                        .lines()
                        .rev()
                        .map(str::trim)
                        .find(|l| l.starts_with('[') && l.contains(']'))
                        .map(|l| format!(" in {}", &l[..=l.find(']').unwrap_or(0)]))
                        .unwrap_or_default();
                    format!("line {line}{section}: ")
                })
                .unwrap_or_default();
            JobError::Toml(format!("{at}{msg}"))
        })?;
        job.tile_params()?;
        job.parts()?;
        for f in &job.output.formats {
            if f != "obj" && f != "stl" {
                return Err(ParamError::new("output.formats", f, "obj, stl").into());
            }
        }
        if !(job.net.tabs_mm.is_finite() && (0.0..=100.0).contains(&job.net.tabs_mm)) {
            return Err(ParamError::number("net.tabs_mm", job.net.tabs_mm, "0..=100 (mm)").into());
        }
        if job.net.restarts == 0 || job.net.restarts > 10_000 {
            return Err(ParamError::new("net.restarts", job.net.restarts, "1..=10000").into());
        }
        if let Some(w) = &job.weave {
            // Everything but a CSV surface (read by the build, relative to the job file).
            let mut req = w.request();
            if req
                .surface
                .as_deref()
                .is_some_and(|s| s.to_ascii_lowercase().ends_with(".csv"))
            {
                req.surface = None;
            }
            let size = job.tile_params()?.size_mm;
            crate::weave::WeaveSpec::from_request(&req, "weave.", size, &|_| {
                Err("not read".into())
            })?;
        }
        if let Some(l) = &job.loft {
            l.params()?;
            for f in &l.formats {
                if f != "obj" && f != "stl" {
                    return Err(ParamError::new("loft.formats", f, "obj, stl").into());
                }
            }
        }
        if job.sheets.copies == 0 || job.sheets.copies > MAX_COPIES {
            return Err(ParamError::new(
                "sheets.copies",
                job.sheets.copies,
                &format!("1..={MAX_COPIES}"),
            )
            .into());
        }
        if crate::sheets::compose::LabelMode::parse(&job.sheets.labels).is_none() {
            return Err(ParamError::new(
                "sheets.labels",
                format!("{:?}", job.sheets.labels),
                "one of \"faces\", \"tabs\", \"none\"",
            )
            .into());
        }
        let lmm = job.sheets.label_mm;
        if !(lmm.is_finite() && (crate::sheets::compose::MIN_LABEL_MM..=20.0).contains(&lmm)) {
            return Err(ParamError::number("sheets.label_mm", lmm, "2.5..=20 mm").into());
        }
        if job.sheets.enabled && !job.net.enabled {
            return Err(JobError::Conflict(
                "net.enabled = false but sheets.enabled = true: the sheets are cut from the \
                 net; set [sheets] enabled = false as well, or enable the net"
                    .into(),
            ));
        }
        Ok(job)
    }

    /// The embedded default job.
    pub fn default_job() -> Self {
        Self::parse(DEFAULT_JOB).expect("the embedded default job is valid")
    }

    /// Validated tile parameters.
    pub fn tile_params(&self) -> Result<TileParams, ParamError> {
        let t = &self.tile;
        let scheme = Scheme::parse(&t.scheme).map_err(|mut e| {
            e.name = "tile.scheme".into();
            e
        })?;
        let smoothing = Smoothing::new(scheme, t.smooth).map_err(|mut e| {
            e.name = "tile.smooth".into();
            e
        })?;
        TileParams::new(t.a, t.b, smoothing, t.size_mm).map_err(|mut e| {
            e.name = format!(
                "tile.{}",
                if e.name == "size" { "size_mm" } else { &e.name }
            );
            e
        })
    }

    /// Validated output parts.
    pub fn parts(&self) -> Result<Vec<Part>, ParamError> {
        self.output
            .parts
            .iter()
            .map(|p| {
                Part::parse(p).map_err(|mut e| {
                    e.name = "output.parts".into();
                    e
                })
            })
            .collect()
    }

    /// Unfolder options of the `[net]` section.
    pub fn unfold_options(&self) -> UnfoldOptions {
        UnfoldOptions {
            seed: self.net.seed,
            restarts: self.net.restarts,
            tab_mm: self.net.tabs_mm,
            ..UnfoldOptions::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_job_parses() {
        let j = Job::default_job();
        assert_eq!(j.tile_params().unwrap().a, 0.8);
    }

    #[test]
    fn unknown_keys_are_named() {
        let e = Job::parse("[tile]\nheight = 3\n").unwrap_err().to_string();
        assert!(e.contains("height"), "{e}");
        let e = Job::parse("[weeve]\n").unwrap_err().to_string();
        assert!(e.contains("weeve"), "{e}");
    }

    #[test]
    fn bad_values_are_named() {
        let e = Job::parse("[tile]\na = 1.5\n").unwrap_err().to_string();
        assert!(e.contains("tile.a") && e.contains("1.5"), "{e}");
        let e = Job::parse("[tile]\nsize_mm = -1\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("tile.size_mm"), "{e}");
        let e = Job::parse("[output]\nparts = [\"both\"]\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("both"), "{e}");
        let e = Job::parse("[tile]\nsmooth = 9\n").unwrap_err().to_string();
        assert!(e.contains("tile.smooth"), "{e}");
        let e = Job::parse("[tile]\na = 1e308\n").unwrap_err().to_string();
        assert_eq!(e, "tile.a = 1e308 is out of range: allowed 0 < a <= 1");
        let e = Job::parse("[net]\ntabs_mm = 1e300\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("1e300") && e.len() < 80, "{e}");
    }

    #[test]
    fn toml_errors_give_line_and_section() {
        let e = Job::parse("# c\n[tile]\na = 0.7\nwidth = 0.2\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("line 4 in [tile]: "), "{e}");
        assert!(e.contains("width") && !e.contains('\n'), "{e}");
    }

    #[test]
    fn bom_and_cr_line_endings_are_read() {
        let lf = "[tile]\na = 0.7\nb = 0.2\n";
        for text in [
            format!("\u{feff}{lf}"),
            lf.replace('\n', "\r"),
            lf.replace('\n', "\r\n"),
        ] {
            let j = Job::parse(&text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            assert_eq!((j.tile.a, j.tile.b), (0.7, 0.2), "{text:?}");
        }
    }

    #[test]
    fn a_disabled_net_with_sheets_is_a_conflict() {
        let e = Job::parse("[net]\nenabled = false\n").unwrap_err();
        assert!(matches!(e, JobError::Conflict(_)), "{e}");
        assert!(e.to_string().contains("sheets.enabled"), "{e}");
        let j = Job::parse("[net]\nenabled = false\n[sheets]\nenabled = false\n").unwrap();
        assert!(!j.net.enabled && !j.sheets.enabled);
    }

    #[test]
    fn paths_resolve_against_the_job_folder() {
        let dir = tempfile::tempdir().unwrap();
        let sub = dir.path().join("jobs");
        std::fs::create_dir(&sub).unwrap();
        std::fs::write(sub.join("mat.toml"), "x").unwrap();
        let job = sub.join("j.toml");
        std::fs::write(
            &job,
            "[sheets]\nmaterial = \"mat.toml\"\ncatalogues = [\"c.toml\", \"/abs/d.toml\"]\n",
        )
        .unwrap();
        let j = Job::load(&job).unwrap();
        assert_eq!(j.material_arg(), sub.join("mat.toml").to_string_lossy());
        assert_eq!(
            j.catalogue_paths(),
            vec![sub.join("c.toml"), PathBuf::from("/abs/d.toml")]
        );
        // A name that is not a file beside the job stays a name.
        let j = Job::parse("[sheets]\nmaterial = \"mat.toml\"\n").unwrap();
        assert_eq!(j.material_arg(), "mat.toml");
    }
}

#[cfg(test)]
mod fuzz {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 512, failure_persistence: None, ..ProptestConfig::default() })]

        /// Arbitrary text never panics the job parser.
        #[test]
        fn arbitrary_text_never_panics(s in "\\PC{0,200}") {
            let _ = Job::parse(&s);
        }

        /// Job-like text with random keys and values never panics and errors name something.
        #[test]
        fn job_like_text_never_panics(
            section in prop::sample::select(vec!["tile", "net", "sheets", "output", "weave", ""]),
            key in "[a-z_]{1,10}",
            value in prop::sample::select(vec!["1", "-1", "0.5", "1e308", "nan", "inf", "\"x\"", "[]", "true", "{}"]),
        ) {
            let text = format!("[{section}]\n{key} = {value}\n");
            if let Err(e) = Job::parse(&text) {
                prop_assert!(!e.to_string().is_empty());
                prop_assert!(!e.to_string().contains('\n'));
            }
        }
    }
}
