//! Face sites: the connecting faces of each tile type, in the type's own frame, with the
//! region shared in every contact they take part in.
//!
//! Every contact is pulled back into the type frames of its two tiles. A site is keyed by
//! (type, face index); its frame's origin (the cell-face centre), normal and thickness axis
//! must agree for every contact it takes part in (otherwise one part could not carry the same
//! pockets everywhere, and that is an error, not a guess). Its region is the intersection of
//! the contacts' shared regions: the part of the face that neighbours share in every state
//! they meet in (for the unsmoothed planar tile, the band of area 2a(1+b) in unit
//! coordinates, tile.md).

use super::contact::Contact;
use super::plane::{self, Frame, Region};
use crate::weave::Weave;
use crate::weave::layout::rigid_inverse;
use glam::{DMat3, DVec2, DVec3};
use std::collections::{BTreeMap, HashSet};

/// Sites of one type agree when their frames' origins are this close (mm): ten times the
/// layouts' vertex accuracy (1e-6 mm), since the origin is a mean of vertices.
pub const SITE_TOL_MM: f64 = 1e-5;

/// A connecting face of a tile type.
#[derive(Debug, Clone, PartialEq)]
pub struct FaceSite {
    /// Index into `Weave::types`.
    pub type_index: usize,
    /// The smallest index of the type's faces in this plane.
    pub face: usize,
    /// Frame in the type's coordinates: origin the cell-face centre, `n` outward, `t` the
    /// thickness axis (the type's z projected into the face, pointing to +z).
    pub frame: Frame,
    /// +1 or -1: the sign of the largest component of the outward normal in the type frame
    /// (the "+y" and "-y" faces of the planar tile).
    pub role: i8,
    /// The region shared in every contact (frame coordinates, mm).
    pub region: Region,
    /// How many contacts the site takes part in.
    pub contacts: usize,
}

/// One side of a contact, as the placement needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Side {
    /// Index of the site.
    pub site: usize,
    /// Where the site's `+t` points in the world: +1 along the contact frame's `t`, -1 against.
    pub flip: i8,
}

/// Why the sites disagree.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SiteError {
    /// Two contacts put the same face of a type in different places.
    #[error(
        "face {face} of tile type {label} meets its neighbours differently at {a} and at {b}; \
         one part cannot carry the same pockets everywhere"
    )]
    Mismatch {
        /// Type label.
        label: String,
        /// Face index.
        face: usize,
        /// One tile.
        a: String,
        /// The other.
        b: String,
    },
}

pub(super) fn role_of(n: DVec3) -> i8 {
    let a = n.abs();
    let c = if a.x >= a.y && a.x >= a.z {
        n.x
    } else if a.y >= a.z {
        n.y
    } else {
        n.z
    };
    if c >= 0.0 { 1 } else { -1 }
}

/// A contact's region in a site's coordinates (through 3D, exactly).
fn pull_back(c: &Contact, inv: &glam::DMat4, frame: &Frame) -> Region {
    c.region
        .iter()
        .map(|ring| {
            ring.iter()
                .map(|&q| frame.to_2d(inv.transform_point3(c.frame.to_3d(q))))
                .collect::<Vec<DVec2>>()
        })
        .collect()
}

fn key_of(r: &Region) -> Vec<(i64, i64)> {
    r.iter()
        .flatten()
        .map(|p| ((p.x * 1e7).round() as i64, (p.y * 1e7).round() as i64))
        .collect()
}

/// The sites and, per contact, its two sides.
/// `eff[i]` is the transform tile `i` carries its pockets by: its placement, or the placement
/// after a symmetry of its type (see [`super::orient`]).
pub fn sites(
    w: &Weave,
    contacts: &[Contact],
    eff: &[glam::DMat4],
) -> Result<(Vec<FaceSite>, Vec<[Side; 2]>), SiteError> {
    let mut index: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut sites: Vec<FaceSite> = Vec::new();
    let mut first_tile: Vec<usize> = Vec::new();
    let mut seen: Vec<HashSet<Vec<(i64, i64)>>> = Vec::new();
    let mut sides = Vec::with_capacity(contacts.len());
    for c in contacts {
        let mut pair = [Side { site: 0, flip: 1 }; 2];
        for (k, (tile, sign)) in [(c.a, 1.0), (c.b, -1.0)].into_iter().enumerate() {
            let placed = &w.tiles[tile];
            let inv = rigid_inverse(eff[tile]);
            let rinv = DMat3::from_mat4(inv);
            let origin = inv.transform_point3(c.frame.origin);
            let n = (rinv * (c.frame.n * sign)).normalize();
            let t0 = rinv * c.frame.t;
            let t = if t0.z < 0.0 { -t0 } else { t0 };
            let flip: i8 = if t0.z < 0.0 { -1 } else { 1 };
            let frame = Frame::new(origin, n, t).expect("t lies in the face");
            let mesh = &w.types[placed.type_index].mesh;
            let face = super::contact::faces_in_plane(mesh, n, n.dot(origin))
                .first()
                .copied()
                .unwrap_or(usize::MAX);
            let key = (placed.type_index, face);
            let s = match index.get(&key) {
                Some(&s) => {
                    let site = &sites[s];
                    if (site.frame.origin - origin).length() > SITE_TOL_MM
                        || site.frame.n.dot(n) < 1.0 - 1e-9
                        || site.frame.t.dot(t) < 1.0 - 1e-9
                    {
                        return Err(SiteError::Mismatch {
                            label: w.types[placed.type_index].label.clone(),
                            face,
                            a: w.tiles[first_tile[s]].object(),
                            b: placed.object(),
                        });
                    }
                    let region = pull_back(c, &inv, &site.frame);
                    if seen[s].insert(key_of(&region)) {
                        let cut = plane::intersect(&sites[s].region, &region);
                        sites[s].region = cut;
                    }
                    sites[s].contacts += 1;
                    s
                }
                None => {
                    let region = pull_back(c, &inv, &frame);
                    index.insert(key, sites.len());
                    first_tile.push(tile);
                    let mut set = HashSet::new();
                    set.insert(key_of(&region));
                    seen.push(set);
                    sites.push(FaceSite {
                        type_index: placed.type_index,
                        face,
                        frame,
                        role: role_of(n),
                        region,
                        contacts: 1,
                    });
                    sites.len() - 1
                }
            };
            pair[k] = Side { site: s, flip };
        }
        sides.push(pair);
    }
    Ok((sites, sides))
}
