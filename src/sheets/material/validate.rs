//! Validation of loaded entries and the naming of parse errors: every rule names the file, the
//! dotted key and the allowed range.

use super::{
    ColourProfile, MAX_FOLD_LENGTH_MM, MAX_KERF_MM, MAX_LASER_STROKE_MM, MAX_PRINT_STROKE_MM,
    MAX_SHEET_MM, MAX_THICKNESS_MM, MIN_DASH_SETTING_MM, Material, MaterialError, SheetSize,
};
use crate::sheets::drawing::Operation;

/// A parse error with the dotted key at the error's position: the nearest `[table]` header
/// before it plus the key on its line.
pub(super) fn parse_error(text: &str, file: &str, e: &toml::de::Error) -> MaterialError {
    let mut key = String::from("(top level)");
    let mut line_no = 0;
    if let Some(span) = e.span() {
        let before = text.get(..span.start).unwrap_or(text);
        line_no = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let line_end = text[line_start..]
            .find('\n')
            .map_or(text.len(), |i| line_start + i);
        let line = text[line_start..line_end].trim();
        let table = before[..line_start]
            .lines()
            .rev()
            .map(str::trim)
            .find(|l| l.starts_with('[') && l.ends_with(']'))
            .map(header_name);
        key = if line.starts_with('[') {
            header_name(line)
        } else {
            let k = line.split('=').next().unwrap_or("").trim();
            match table {
                Some(t) if !k.is_empty() => format!("{t}.{k}"),
                Some(t) => t,
                None if !k.is_empty() => k.to_string(),
                None => key,
            }
        };
    }
    MaterialError::Parse {
        file: file.to_string(),
        line: line_no,
        key,
        message: e.message().trim().to_string(),
    }
}

/// `[material."pp-0.5mm"]` -> `material.pp-0.5mm`.
fn header_name(line: &str) -> String {
    line.trim_matches(|c| c == '[' || c == ']')
        .trim()
        .replace('"', "")
}

/// Checks `lo <(=) v <= hi`; `lo_open` excludes `lo`.
fn check(
    file: &str,
    key: String,
    v: f64,
    lo: f64,
    lo_open: bool,
    hi: f64,
) -> Result<(), MaterialError> {
    let ok = v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi;
    if ok {
        return Ok(());
    }
    let open = if lo_open { '(' } else { '[' };
    Err(MaterialError::Invalid {
        file: file.to_string(),
        key,
        value: v.to_string(),
        allowed: format!("must be a number in {open}{lo}, {hi}] mm"),
    })
}

pub(super) fn validate_material(m: &Material, file: &str) -> Result<(), MaterialError> {
    let k = |f: &str| format!("material.{}.{f}", m.name);
    check(
        file,
        k("thickness_mm"),
        m.thickness_mm,
        0.0,
        true,
        MAX_THICKNESS_MM,
    )?;
    check(file, k("kerf_mm"), m.kerf_mm, 0.0, false, MAX_KERF_MM)?;
    check(
        file,
        k("dash_mm"),
        m.dash_mm,
        MIN_DASH_SETTING_MM,
        false,
        MAX_FOLD_LENGTH_MM,
    )?;
    if m.gap_mm != 0.0 {
        let allowed = format!(
            "must be 0 (continuous) or a number in [{MIN_DASH_SETTING_MM}, {MAX_FOLD_LENGTH_MM}] mm"
        );
        check(
            file,
            k("gap_mm"),
            m.gap_mm,
            MIN_DASH_SETTING_MM,
            false,
            MAX_FOLD_LENGTH_MM,
        )
        .map_err(|e| match e {
            MaterialError::Invalid {
                file, key, value, ..
            } => MaterialError::Invalid {
                file,
                key,
                value,
                allowed,
            },
            e => e,
        })?;
    }
    check(
        file,
        k("bridge_mm"),
        m.bridge_mm,
        0.0,
        false,
        MAX_FOLD_LENGTH_MM,
    )?;
    check(file, k("tab_mm"), m.tab_mm, 0.0, true, MAX_FOLD_LENGTH_MM)
}

pub(super) fn validate_sheet(s: &SheetSize, file: &str, key: &str) -> Result<(), MaterialError> {
    check(
        file,
        format!("{key}.width_mm"),
        s.width_mm,
        0.0,
        true,
        MAX_SHEET_MM,
    )?;
    check(
        file,
        format!("{key}.height_mm"),
        s.height_mm,
        0.0,
        true,
        MAX_SHEET_MM,
    )?;
    let half = 0.5 * s.width_mm.min(s.height_mm);
    if !(s.margin_mm.is_finite() && s.margin_mm >= 0.0 && s.margin_mm < half) {
        return Err(MaterialError::Invalid {
            file: file.to_string(),
            key: format!("{key}.margin_mm"),
            value: s.margin_mm.to_string(),
            allowed: format!("must be at least 0 and under half the shorter side ({half} mm)"),
        });
    }
    Ok(())
}

/// True for `#RRGGBB`; with `pure`, every channel is 00 or FF as well.
fn is_colour(c: &str, pure: bool) -> bool {
    let Some(hex) = c.strip_prefix('#') else {
        return false;
    };
    let digits = hex.len() == 6 && hex.bytes().all(|b| b.is_ascii_hexdigit());
    digits
        && (!pure
            || (0..3).all(|i| matches!(&hex[2 * i..2 * i + 2], "00" | "ff" | "FF" | "Ff" | "fF")))
}

pub(super) fn validate_profile(p: &ColourProfile, file: &str) -> Result<(), MaterialError> {
    let key = |f: &str| format!("profile.{}.{f}", p.name);
    let max = if p.print {
        MAX_PRINT_STROKE_MM
    } else {
        MAX_LASER_STROKE_MM
    };
    check(file, key("stroke_mm"), p.stroke_mm, 0.0, true, max)?;
    let invalid = |k: String, v: &str, allowed: &str| MaterialError::Invalid {
        file: file.to_string(),
        key: k,
        value: v.to_string(),
        allowed: allowed.to_string(),
    };
    for op in Operation::ORDER {
        let c = p.colour(op);
        if !is_colour(c, !p.print && op != Operation::TabFill) {
            let rule = if p.print {
                "must be #RRGGBB"
            } else {
                "must be a pure RGB colour #RRGGBB with every channel 00 or FF"
            };
            return Err(invalid(key(&format!("colours.{}", op.id())), c, rule));
        }
    }
    if p.print {
        return Ok(());
    }
    let c = &p.colours;
    if c.fold_mountain.eq_ignore_ascii_case(&c.fold_valley) {
        return Err(invalid(
            key("colours.fold-valley"),
            &c.fold_valley,
            "must differ from fold-mountain (mountain and valley folds are separate layers)",
        ));
    }
    for op in [
        Operation::Etch,
        Operation::PocketMark,
        Operation::FoldMountain,
        Operation::FoldValley,
        Operation::TabHinge,
        Operation::InnerCut,
        Operation::OuterCut,
    ] {
        if p.colour(op).eq_ignore_ascii_case(&c.annotation) {
            return Err(invalid(
                key("colours.annotation"),
                &c.annotation,
                &format!(
                    "must differ from {} (annotations must never be cut)",
                    op.id()
                ),
            ));
        }
    }
    Ok(())
}
