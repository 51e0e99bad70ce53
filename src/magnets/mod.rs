//! Magnets: pockets on the connecting faces of every tile type, with a polarity that attracts
//! at every contact of the layout.
//!
//! Data flow (a consumer of weave layouts, beside the sheets):
//! [`Weave`] -> [`contact::contacts`] (consecutive tiles of one thread, the region they share,
//! exactly from the meshes) -> [`site::sites`] (each type's connecting faces, the region shared
//! in every contact) -> [`fit::choose_d`] (the pair's separation) -> [`polarity::Rule`] (which
//! pole faces out) -> [`MagnetPlan`] (every magnet of the assembled layout), checked by
//! [`verify::check`] (every touching pair N against S) and written as `magnets.json`
//! ([`json`], documented in docs/magnets-format.md).

pub mod contact;
pub mod fit;
pub mod json;
pub mod orient;
pub mod plane;
pub mod polarity;
pub mod site;
pub mod verify;

pub use polarity::Rule;

use crate::params::ParamError;
use crate::weave::Weave;
use glam::{DMat3, DVec2, DVec3};
use site::FaceSite;

/// Default magnet diameter (mm): the common 6 x 2 mm neodymium disc (fabrication.md).
pub const DEFAULT_DIAMETER_MM: f64 = 6.0;
/// Default magnet height (mm).
pub const DEFAULT_HEIGHT_MM: f64 = 2.0;
/// Default clearance (mm) from the pocket to the edge of the shared region and between the
/// two pockets of a pair.
pub const DEFAULT_MARGIN_MM: f64 = 1.0;
/// Largest recess of the magnet's outer face behind the tile face (mm): a cover layer.
pub const MAX_RECESS_MM: f64 = 0.25;

/// The magnet and how it sits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagnetSpec {
    /// Disc diameter (mm).
    pub diameter_mm: f64,
    /// Disc height (mm).
    pub height_mm: f64,
    /// Clearance to the shared region's edge and between the pockets of a pair (mm).
    pub margin_mm: f64,
    /// Depth of the outer face behind the tile face (mm), 0 (flush) to 0.25.
    pub recess_mm: f64,
}

impl Default for MagnetSpec {
    fn default() -> Self {
        Self {
            diameter_mm: DEFAULT_DIAMETER_MM,
            height_mm: DEFAULT_HEIGHT_MM,
            margin_mm: DEFAULT_MARGIN_MM,
            recess_mm: 0.0,
        }
    }
}

impl MagnetSpec {
    /// Checks the ranges; `names` are how the user spells the four values (job keys or flags).
    pub fn validate(&self, names: [&str; 4]) -> Result<(), ParamError> {
        let checks = [
            (
                names[0],
                self.diameter_mm,
                0.0,
                100.0,
                false,
                "0 < diameter <= 100 mm",
            ),
            (
                names[1],
                self.height_mm,
                0.0,
                50.0,
                false,
                "0 < height <= 50 mm",
            ),
            (
                names[2],
                self.margin_mm,
                0.0,
                50.0,
                true,
                "0 <= margin <= 50 mm",
            ),
            (
                names[3],
                self.recess_mm,
                0.0,
                MAX_RECESS_MM,
                true,
                "0 <= recess <= 0.25 mm",
            ),
        ];
        for (name, v, lo, hi, closed, allowed) in checks {
            let ok = v.is_finite() && v <= hi && if closed { v >= lo } else { v > lo };
            if !ok {
                return Err(ParamError::number(name, v, allowed));
            }
        }
        Ok(())
    }

    fn disc(&self) -> fit::Disc {
        fit::Disc {
            radius: self.diameter_mm / 2.0,
            height: self.height_mm,
            margin: self.margin_mm,
            recess: self.recess_mm,
        }
    }
}

/// One magnet of the assembled layout.
#[derive(Debug, Clone, PartialEq)]
pub struct Magnet {
    /// Index into `Weave::tiles`.
    pub tile: usize,
    /// Index of its site.
    pub site: usize,
    /// Centre of the magnet (mm, assembled frame).
    pub position: DVec3,
    /// Unit vector from its S pole to its N pole.
    pub moment: DVec3,
    /// True when its N pole faces out of the tile.
    pub north_out: bool,
}

/// A pocket of a tile type, in the type's frame (what the nets mark).
#[derive(Debug, Clone, PartialEq)]
pub struct Pocket {
    /// Index into `Weave::types`.
    pub type_index: usize,
    /// The type's face (the smallest face index of the site's plane).
    pub face: usize,
    /// Centre of the pocket's outer circle on the tile face (mm, type frame).
    pub centre: DVec3,
    /// Outward normal of the face.
    pub normal: DVec3,
    /// True when N faces out.
    pub north_out: bool,
}

/// Every magnet of a layout.
#[derive(Debug, Clone, PartialEq)]
pub struct MagnetPlan {
    /// The magnet.
    pub spec: MagnetSpec,
    /// The polarity rule used.
    pub rule: Rule,
    /// Half the separation of a pair's centres (mm); 0 for [`Rule::Single`].
    pub offset_mm: f64,
    /// Every contact (consecutive tiles of one thread).
    pub contacts: Vec<contact::Contact>,
    /// The connecting faces of the types.
    pub sites: Vec<FaceSite>,
    /// Pockets per type (type frame).
    pub pockets: Vec<Pocket>,
    /// Every magnet, tile by tile in `Weave::tiles` order.
    pub magnets: Vec<Magnet>,
}

/// Why magnets could not be placed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MagnetError {
    /// A value out of range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// No two tiles of one thread touch.
    #[error(
        "magnets: the {layout} layout of {cols}x{rows} cells has no contact between tiles of \
         one thread; allowed: at least 2 cells along a thread, or no magnets (--no-magnets / \
         magnets = false)"
    )]
    NoContacts {
        /// Layout name.
        layout: String,
        /// Columns.
        cols: usize,
        /// Rows.
        rows: usize,
    },
    /// The magnets do not fit.
    #[error(
        "magnets {diameter} x {height} mm (margin {margin} mm) do not fit the region the tiles \
         share; {largest}"
    )]
    DoesNotFit {
        /// Diameter asked for.
        diameter: f64,
        /// Height asked for.
        height: f64,
        /// Margin asked for.
        margin: f64,
        /// What would fit, in words.
        largest: String,
    },
    /// The layout's contacts are broken.
    #[error(transparent)]
    Contact(#[from] contact::ContactError),
    /// A type's face meets its neighbours in different places.
    #[error(transparent)]
    Site(#[from] site::SiteError),
    /// No pattern of opposite-pole pairs attracts at every contact.
    #[error(
        "magnets: no pole pattern of a pair per face attracts at every contact (the contact of \
         {a} and {b} closes an odd cycle)"
    )]
    NoPolarity {
        /// One tile.
        a: String,
        /// The other.
        b: String,
    },
    /// The enumeration did not find two touching pairs per contact.
    #[error(
        "magnets: found {found} touching pairs where the {expected} pockets of the contact faces          should meet; the pockets of neighbours do not line up"
    )]
    Unpaired {
        /// Pairs found.
        found: usize,
        /// Pairs expected.
        expected: usize,
    },
    /// The enumeration found repelling pairs (the rule does not hold for this layout).
    #[error(
        "magnets: {repelling} of {pairs} touching pairs repel ({first}); the polarity rule does \
         not hold for this layout"
    )]
    Repels {
        /// Repelling pairs.
        repelling: usize,
        /// All pairs.
        pairs: usize,
        /// The first one, in words.
        first: String,
    },
}

/// Places the magnets with the pair rule ([`Rule::Solved`]: fabrication.md's pattern on slabs)
/// and proves it by enumeration: an error
/// unless every touching pair attracts and every contact has its two pairs.
pub fn plan(w: &Weave, spec: &MagnetSpec) -> Result<MagnetPlan, MagnetError> {
    let p = plan_with_rule(w, spec, Rule::Solved)?;
    let poles = p.poles(w);
    let c = verify::check(&poles, spec.height_mm);
    if let Some(&(i, j)) = c.repelling.first() {
        return Err(MagnetError::Repels {
            repelling: c.repelling.len(),
            pairs: c.pairs.len(),
            first: format!("{} and {}", poles[i].tile, poles[j].tile),
        });
    }
    if c.pairs.len() != p.touching_pairs() || c.crowded > 0 {
        return Err(MagnetError::Unpaired {
            found: c.pairs.len(),
            expected: p.touching_pairs(),
        });
    }
    Ok(p)
}

/// Places the magnets with a given rule, without the proof (the counter-examples use it).
pub fn plan_with_rule(w: &Weave, spec: &MagnetSpec, rule: Rule) -> Result<MagnetPlan, MagnetError> {
    let contacts = contact::contacts(w)?;
    if contacts.is_empty() {
        return Err(MagnetError::NoContacts {
            layout: w.spec.layout.name().to_string(),
            cols: w.spec.cols,
            rows: w.spec.rows,
        });
    }
    let eff = orient::carriers(w, &contacts);
    let (sites, sides) = site::sites(w, &contacts, &eff)?;
    let solved = if rule == Rule::Solved {
        Some(polarity::solve(&sites, &sides).map_err(|k| {
            let c = &contacts[k];
            MagnetError::NoPolarity {
                a: w.tiles[c.a].object(),
                b: w.tiles[c.b].object(),
            }
        })?)
    } else {
        None
    };
    let disc = spec.disc();
    let meshes: Vec<&crate::mesh::Mesh> =
        sites.iter().map(|s| &w.types[s.type_index].mesh).collect();
    let offset_mm = if rule == Rule::Single {
        0.0
    } else {
        match fit::choose_d(&sites, &meshes, &disc) {
            Some(d) => d,
            None => {
                let largest = match fit::largest_diameter(&sites, &meshes, &disc) {
                    Some(dia) => format!(
                        "the largest diameter that fits at height {} mm and margin {} mm is {dia} mm",
                        spec.height_mm, spec.margin_mm
                    ),
                    None => format!(
                        "no diameter fits at height {} mm and margin {} mm (a larger a, a \
                         smaller margin or a thinner magnet)",
                        spec.height_mm, spec.margin_mm
                    ),
                };
                return Err(MagnetError::DoesNotFit {
                    diameter: spec.diameter_mm,
                    height: spec.height_mm,
                    margin: spec.margin_mm,
                    largest,
                });
            }
        }
    };
    // Pockets per type, in the type frame.
    let mut pockets = Vec::new();
    let mut by_type: Vec<Vec<(usize, usize)>> = vec![Vec::new(); w.types.len()];
    for (si, s) in sites.iter().enumerate() {
        for (u, north) in rule.pockets(s, solved.as_ref().map(|v| v[si])) {
            by_type[s.type_index].push((si, pockets.len()));
            pockets.push(Pocket {
                type_index: s.type_index,
                face: s.face,
                centre: s.frame.to_3d(DVec2::new(u * offset_mm, 0.0)),
                normal: s.frame.n,
                north_out: north,
            });
        }
    }
    let depth = spec.recess_mm + spec.height_mm / 2.0;
    let mut magnets = Vec::new();
    for (ti, t) in w.tiles.iter().enumerate() {
        let r = DMat3::from_mat4(eff[ti]);
        for &(si, pi) in &by_type[t.type_index] {
            let pk = &pockets[pi];
            let m = if pk.north_out { pk.normal } else { -pk.normal };
            magnets.push(Magnet {
                tile: ti,
                site: si,
                position: eff[ti].transform_point3(pk.centre - pk.normal * depth),
                moment: (r * m).normalize(),
                north_out: pk.north_out,
            });
        }
    }
    Ok(MagnetPlan {
        spec: *spec,
        rule,
        offset_mm,
        contacts,
        sites,
        pockets,
        magnets,
    })
}

impl MagnetPlan {
    /// Touching magnet pairs the rule makes: one per pocket of a contact face.
    pub fn touching_pairs(&self) -> usize {
        let per_face = if self.rule == Rule::Single { 1 } else { 2 };
        per_face * self.contacts.len()
    }

    /// The magnets as the enumeration sees them.
    pub fn poles(&self, w: &Weave) -> Vec<verify::Pole> {
        self.magnets
            .iter()
            .map(|m| verify::Pole {
                tile: w.tiles[m.tile].object(),
                position: m.position,
                moment: m.moment,
            })
            .collect()
    }

    /// A JSON summary for reports: magnet, rule, separation, counts, shared areas.
    pub fn summary_json(&self) -> serde_json::Value {
        let areas: Vec<f64> = self.sites.iter().map(|s| plane::area(&s.region)).collect();
        serde_json::json!({
            "diameter_mm": self.spec.diameter_mm,
            "height_mm": self.spec.height_mm,
            "margin_mm": self.spec.margin_mm,
            "recess_mm": self.spec.recess_mm,
            "rule": self.rule.name(),
            "pair_spacing_mm": 2.0 * self.offset_mm,
            "magnets": self.magnets.len(),
            "tile_contacts": self.contacts.len(),
            "touching_pairs": self.touching_pairs(),
            "smallest_shared_area_mm2": areas.iter().copied().fold(f64::INFINITY, f64::min),
        })
    }
}
