//! Materials, sheet sizes and colour profiles: typed, validated data loaded from TOML.
//!
//! The built-in entries are the files in `templates/` (`materials.toml`, `sheets.toml`,
//! `profiles.toml`), embedded with `include_str!`. A user file may hold any of the three kinds
//! of table (`[material.NAME]`, `[sheet.NAME]`, `[profile.NAME]`); an entry replaces a built-in
//! entry of the same name as a whole, other entries are added. Every entry is validated when it
//! is loaded; errors name the file and the key (`material.NAME.kerf_mm`) and the allowed range.
//! Lengths are mm. The file format is documented in `docs/cut-files.md`.

use super::drawing::Operation;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// The built-in materials (`templates/materials.toml`).
pub const BUILTIN_MATERIALS: &str = include_str!("../../templates/materials.toml");
/// The built-in sheet sizes (`templates/sheets.toml`).
pub const BUILTIN_SHEETS: &str = include_str!("../../templates/sheets.toml");
/// The built-in colour profiles (`templates/profiles.toml`).
pub const BUILTIN_PROFILES: &str = include_str!("../../templates/profiles.toml");

/// Default stroke width (mm): a hairline, which laser drivers treat as a vector cut.
pub const DEFAULT_STROKE_MM: f64 = 0.025;
/// Largest stroke width (mm) of a laser profile: some drivers engrave lines 0.2 mm or wider.
pub const MAX_LASER_STROKE_MM: f64 = 0.1;
/// Largest stroke width (mm) of a print profile.
pub const MAX_PRINT_STROKE_MM: f64 = 2.0;
/// Margin (mm) of a sheet given as "WxH".
pub const DEFAULT_CUSTOM_MARGIN_MM: f64 = 5.0;
/// Largest sheet side (mm).
pub const MAX_SHEET_MM: f64 = 10_000.0;
/// Largest material thickness (mm).
pub const MAX_THICKNESS_MM: f64 = 50.0;
/// Largest kerf (mm).
pub const MAX_KERF_MM: f64 = 2.0;
/// Largest dash, gap, bridge or tab length (mm).
pub const MAX_FOLD_LENGTH_MM: f64 = 100.0;
/// Shortest dash or (non-zero) gap (mm): finer patterns are beyond a laser's resolution and
/// would multiply the number of paths without bound.
pub const MIN_DASH_SETTING_MM: f64 = 0.1;

/// How folds are prepared on a laser. Dash geometry is the same for all three (dash, gap and
/// bridge from the material); the treatment tells the operator which power to set for the
/// fold layers and is written into the file's description.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FoldTreatment {
    /// Cut-through dashes (card, thin plastic).
    Perforate,
    /// Partial-depth cut, 1/2 to 2/3 of the thickness (board, polypropylene).
    Score,
    /// A light mark (low power) to crease along by hand (paper).
    Crease,
}

impl FoldTreatment {
    /// Lower-case name, as in the TOML files.
    pub fn name(self) -> &'static str {
        match self {
            FoldTreatment::Perforate => "perforate",
            FoldTreatment::Score => "score",
            FoldTreatment::Crease => "crease",
        }
    }
}

/// A sheet material and how to cut and fold it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// The entry's name (the table key).
    #[serde(skip)]
    pub name: String,
    /// One-line description.
    #[serde(default)]
    pub description: String,
    /// Thickness (mm), in (0, [`MAX_THICKNESS_MM`]].
    pub thickness_mm: f64,
    /// Kerf, the width of the cut (mm), in [0, [`MAX_KERF_MM`]].
    pub kerf_mm: f64,
    /// Fold treatment.
    pub fold: FoldTreatment,
    /// Length of one fold dash (mm), in [[`MIN_DASH_SETTING_MM`], [`MAX_FOLD_LENGTH_MM`]].
    pub dash_mm: f64,
    /// Gap between dashes (mm): 0 (one continuous line between the bridges) or in
    /// [[`MIN_DASH_SETTING_MM`], [`MAX_FOLD_LENGTH_MM`]].
    pub gap_mm: f64,
    /// Uncut length kept at both ends of every fold (mm), in [0, [`MAX_FOLD_LENGTH_MM`]].
    pub bridge_mm: f64,
    /// Default glue-tab width (mm), in (0, [`MAX_FOLD_LENGTH_MM`]].
    pub tab_mm: f64,
}

/// A sheet (paper size or laser bed).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SheetSize {
    /// The entry's name (the table key, or the "WxH" text).
    #[serde(skip)]
    pub name: String,
    /// One-line description.
    #[serde(default)]
    pub description: String,
    /// Width (mm), in (0, [`MAX_SHEET_MM`]].
    pub width_mm: f64,
    /// Height (mm), in (0, [`MAX_SHEET_MM`]].
    pub height_mm: f64,
    /// Margin kept free on every side (mm), at least 0 and under half the shorter side.
    pub margin_mm: f64,
}

/// The colour of every layer, as `#RRGGBB`.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct LayerColours {
    /// Etch / engrave (labels, edge-match numbers).
    pub etch: String,
    /// Mountain folds.
    pub fold_mountain: String,
    /// Valley folds.
    pub fold_valley: String,
    /// Inner cuts (holes).
    pub inner_cut: String,
    /// Outer cuts.
    pub outer_cut: String,
    /// Never-cut annotations.
    pub annotation: String,
    /// Tab fill (print only).
    pub tab_fill: String,
    /// Glue-tab hinges; a profile without it scores them with the mountain folds.
    #[serde(default)]
    pub tab_hinge: Option<String>,
    /// Magnet pocket marks; a profile without it etches them with the etch colour (they are
    /// on the back sheet, a job of their own).
    #[serde(default)]
    pub pocket_mark: Option<String>,
}

/// A named mapping of layers to colours, and how lines are drawn.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ColourProfile {
    /// The entry's name (the table key).
    #[serde(skip)]
    pub name: String,
    /// One-line description (written into every file that uses the profile).
    #[serde(default)]
    pub description: String,
    /// True for a printed net, false for a laser file.
    #[serde(default)]
    pub print: bool,
    /// Stroke width (mm), independent of the kerf.
    #[serde(default = "default_stroke")]
    pub stroke_mm: f64,
    /// Layer colours.
    pub colours: LayerColours,
}

fn default_stroke() -> f64 {
    DEFAULT_STROKE_MM
}

impl ColourProfile {
    /// The colour (`#RRGGBB`) of a layer.
    pub fn colour(&self, op: Operation) -> &str {
        let c = &self.colours;
        match op {
            Operation::Etch => &c.etch,
            Operation::FoldMountain => &c.fold_mountain,
            Operation::FoldValley => &c.fold_valley,
            Operation::InnerCut => &c.inner_cut,
            Operation::OuterCut => &c.outer_cut,
            Operation::Annotation => &c.annotation,
            Operation::TabFill => &c.tab_fill,
            Operation::TabHinge => c.tab_hinge.as_deref().unwrap_or(&c.fold_mountain),
            Operation::PocketMark => c.pocket_mark.as_deref().unwrap_or(&c.etch),
        }
    }
}

/// What went wrong loading or looking up materials, sheets and profiles.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MaterialError {
    /// The file cannot be read.
    #[error("{file}: cannot read: {message}")]
    Io {
        /// The file.
        file: String,
        /// The system's message.
        message: String,
    },
    /// The file is not valid TOML or does not have the expected keys and types.
    #[error("{file}:{line}: {key}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// The line (1-based; 0 when unknown).
        line: usize,
        /// The dotted key the error is at (as far as it can be told).
        key: String,
        /// The parser's message.
        message: String,
    },
    /// A value is out of its allowed range.
    #[error("{file}: {key} = {value}: {allowed}")]
    Invalid {
        /// The file.
        file: String,
        /// The dotted key (`material.NAME.kerf_mm`).
        key: String,
        /// The value found.
        value: String,
        /// The rule it breaks ("must be in (0, 2] mm").
        allowed: String,
    },
    /// No entry of that name.
    #[error("unknown {kind} {name:?}; available: {}{hint}", available.join(", "))]
    Unknown {
        /// "material", "sheet" or "profile".
        kind: &'static str,
        /// The name asked for.
        name: String,
        /// The names there are.
        available: Vec<String>,
        /// Extra advice (for sheets: the "WxH" form).
        hint: &'static str,
    },
}

/// One TOML file: any of the three kinds of table.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct CatalogueFile {
    #[serde(default)]
    material: BTreeMap<String, Material>,
    #[serde(default)]
    sheet: BTreeMap<String, SheetSize>,
    #[serde(default)]
    profile: BTreeMap<String, ColourProfile>,
}

/// All known materials, sheets and profiles, by name (iteration in name order).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Catalogue {
    /// Materials by name.
    pub materials: BTreeMap<String, Material>,
    /// Sheet sizes by name.
    pub sheets: BTreeMap<String, SheetSize>,
    /// Colour profiles by name.
    pub profiles: BTreeMap<String, ColourProfile>,
}

impl Catalogue {
    /// The built-in entries of `templates/`.
    pub fn builtin() -> Self {
        let mut c = Catalogue::default();
        for (text, file) in [
            (BUILTIN_MATERIALS, "templates/materials.toml"),
            (BUILTIN_SHEETS, "templates/sheets.toml"),
            (BUILTIN_PROFILES, "templates/profiles.toml"),
        ] {
            // The templates are checked by the unit tests below.
            c.merge_str(text, file)
                .unwrap_or_else(|e| panic!("built-in template is invalid: {e}"));
        }
        c
    }

    /// Adds or replaces the entries of a TOML text; `file` names it in errors. On error the
    /// catalogue is unchanged.
    pub fn merge_str(&mut self, text: &str, file: &str) -> Result<(), MaterialError> {
        let parsed: CatalogueFile =
            toml::from_str(text).map_err(|e| parse_error(text, file, &e))?;
        let mut next = self.clone();
        for (name, mut m) in parsed.material {
            m.name.clone_from(&name);
            validate_material(&m, file)?;
            next.materials.insert(name, m);
        }
        for (name, mut s) in parsed.sheet {
            s.name.clone_from(&name);
            validate_sheet(&s, file, &format!("sheet.{name}"))?;
            next.sheets.insert(name, s);
        }
        for (name, mut p) in parsed.profile {
            p.name.clone_from(&name);
            validate_profile(&p, file)?;
            next.profiles.insert(name, p);
        }
        *self = next;
        Ok(())
    }

    /// Adds or replaces the entries of a user TOML file.
    pub fn merge_file(&mut self, path: &Path) -> Result<(), MaterialError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| MaterialError::Io {
            file: file.clone(),
            message: e.to_string(),
        })?;
        self.merge_str(&text, &file)
    }

    /// The material of that name (exact, else the only case-insensitive match).
    pub fn material(&self, name: &str) -> Result<&Material, MaterialError> {
        lookup(&self.materials, name, "material", "")
    }

    /// The colour profile of that name (exact, else the only case-insensitive match).
    pub fn profile(&self, name: &str) -> Result<&ColourProfile, MaterialError> {
        lookup(&self.profiles, name, "profile", "")
    }

    /// The sheet of that name, or a "WxH" size in mm ("450x300", "450 x 300 mm") with a
    /// [`DEFAULT_CUSTOM_MARGIN_MM`] margin.
    pub fn sheet(&self, name: &str) -> Result<SheetSize, MaterialError> {
        const HINT: &str = ", or WIDTHxHEIGHT in mm (for example 450x300)";
        match lookup(&self.sheets, name, "sheet", HINT) {
            Ok(s) => Ok(s.clone()),
            Err(unknown) => match parse_wxh(name) {
                Some((w, h)) => {
                    let s = SheetSize {
                        name: name.trim().to_string(),
                        description: format!("custom sheet {w} x {h} mm"),
                        width_mm: w,
                        height_mm: h,
                        margin_mm: DEFAULT_CUSTOM_MARGIN_MM,
                    };
                    validate_sheet(&s, "--sheet", name)?;
                    Ok(s)
                }
                None => Err(unknown),
            },
        }
    }

    /// A `--material NAME|FILE` argument: an existing file is merged and, if it defines
    /// exactly one material, that material is returned; anything else is looked up by name.
    pub fn material_arg(&mut self, arg: &str) -> Result<Material, MaterialError> {
        let path = Path::new(arg);
        if path.is_file() {
            let file = path.display().to_string();
            let text = std::fs::read_to_string(path).map_err(|e| MaterialError::Io {
                file: file.clone(),
                message: e.to_string(),
            })?;
            let parsed: CatalogueFile =
                toml::from_str(&text).map_err(|e| parse_error(&text, &file, &e))?;
            self.merge_str(&text, &file)?;
            if parsed.material.len() == 1 {
                let name = parsed.material.keys().next().cloned().unwrap_or_default();
                return self.material(&name).cloned();
            }
            return Err(MaterialError::Invalid {
                file,
                key: "material".into(),
                value: format!("{} entries", parsed.material.len()),
                allowed: "a material file given as --material must define exactly one \
                          [material.NAME] table"
                    .into(),
            });
        }
        self.material(arg).cloned()
    }
}

fn lookup<'a, T>(
    map: &'a BTreeMap<String, T>,
    name: &str,
    kind: &'static str,
    hint: &'static str,
) -> Result<&'a T, MaterialError> {
    if let Some(v) = map.get(name) {
        return Ok(v);
    }
    let mut ci = map
        .iter()
        .filter(|(k, _)| k.eq_ignore_ascii_case(name.trim()));
    match (ci.next(), ci.next()) {
        (Some((_, v)), None) => Ok(v),
        _ => Err(MaterialError::Unknown {
            kind,
            name: name.to_string(),
            available: map.keys().cloned().collect(),
            hint,
        }),
    }
}

/// "600x400", "600 X 400 mm" -> (600, 400); `None` if it is not of that form.
fn parse_wxh(text: &str) -> Option<(f64, f64)> {
    let t = text.trim().to_ascii_lowercase();
    let t = t.strip_suffix("mm").unwrap_or(&t);
    let (w, h) = t.split_once('x')?;
    Some((w.trim().parse().ok()?, h.trim().parse().ok()?))
}

mod validate;
use validate::{parse_error, validate_material, validate_profile, validate_sheet};

#[cfg(test)]
mod tests;
