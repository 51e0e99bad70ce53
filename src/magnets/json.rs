//! `magnets.json`: every magnet of the assembled layout (docs/magnets-format.md).
//!
//! `{"magnet": {"diameter_mm", "height_mm"}, "magnets": [{"tile", "position", "moment"}],
//! "contacts": N}`: `tile` is the object name in `assembly.obj`, `position` the magnet's centre
//! (mm, assembled frame), `moment` the unit vector from its S pole to its N pole, `contacts`
//! the number of touching magnet pairs. Numbers are rounded to 9 decimals (like the OBJ
//! files), one magnet per line, so the file is byte-identical across runs.

use super::MagnetPlan;
use super::verify::Pole;
use crate::weave::Weave;
use glam::DVec3;

fn num(v: f64) -> String {
    let r = (v * 1e9).round() / 1e9;
    let r = if r == 0.0 { 0.0 } else { r };
    serde_json::to_string(&r).expect("finite")
}

fn vec3(v: DVec3) -> String {
    format!("[{}, {}, {}]", num(v.x), num(v.y), num(v.z))
}

/// The text of `magnets.json`.
pub fn to_json(plan: &MagnetPlan, w: &Weave) -> String {
    let mut s = String::new();
    s.push_str("{\n");
    s.push_str(&format!(
        "  \"magnet\": {{\"diameter_mm\": {}, \"height_mm\": {}}},\n",
        num(plan.spec.diameter_mm),
        num(plan.spec.height_mm)
    ));
    s.push_str("  \"magnets\": [\n");
    for (i, m) in plan.magnets.iter().enumerate() {
        s.push_str(&format!(
            "    {{\"tile\": {}, \"position\": {}, \"moment\": {}}}{}\n",
            serde_json::to_string(&w.tiles[m.tile].object()).expect("a string"),
            vec3(m.position),
            vec3(m.moment),
            if i + 1 < plan.magnets.len() { "," } else { "" }
        ));
    }
    s.push_str("  ],\n");
    s.push_str(&format!("  \"contacts\": {}\n}}\n", plan.touching_pairs()));
    s
}

/// What a `magnets.json` holds.
#[derive(Debug, Clone, PartialEq)]
pub struct MagnetsFile {
    /// Diameter (mm).
    pub diameter_mm: f64,
    /// Height (mm).
    pub height_mm: f64,
    /// Every magnet.
    pub magnets: Vec<Pole>,
    /// Touching pairs, as the file states.
    pub contacts: usize,
}

/// Reads a `magnets.json`.
pub fn parse(text: &str) -> Result<MagnetsFile, String> {
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    let f = |x: &serde_json::Value, k: &str| {
        x[k].as_f64()
            .ok_or_else(|| format!("magnets.json: {k} is not a number"))
    };
    let v3 = |x: &serde_json::Value, k: &str| -> Result<DVec3, String> {
        let a = x[k]
            .as_array()
            .filter(|a| a.len() == 3)
            .ok_or_else(|| format!("magnets.json: {k} is not [x, y, z]"))?;
        let c: Option<Vec<f64>> = a.iter().map(|n| n.as_f64()).collect();
        let c = c.ok_or_else(|| format!("magnets.json: {k} is not [x, y, z]"))?;
        Ok(DVec3::new(c[0], c[1], c[2]))
    };
    let mut magnets = Vec::new();
    for m in v["magnets"]
        .as_array()
        .ok_or("magnets.json: magnets is not an array")?
    {
        magnets.push(Pole {
            tile: m["tile"]
                .as_str()
                .ok_or("magnets.json: tile is not a string")?
                .to_string(),
            position: v3(m, "position")?,
            moment: v3(m, "moment")?,
        });
    }
    Ok(MagnetsFile {
        diameter_mm: f(&v["magnet"], "diameter_mm")?,
        height_mm: f(&v["magnet"], "height_mm")?,
        magnets,
        contacts: v["contacts"]
            .as_u64()
            .ok_or("magnets.json: contacts is not a count")? as usize,
    })
}
