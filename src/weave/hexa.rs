//! The hexahedral mapping of tile.md ("Beyond the cube"): a cube tile carried into a general
//! hexahedral cell through the cell's eight corners.
//!
//! The map is the trilinear interpolation of the corners: the centre O goes to the mean of the
//! corners, every point of a cube face to the bilinear point of the cell face with the same
//! face coordinates (a cube edge maps linearly onto the cell edge). Faces are kept planar:
//! - a cell face whose four corners are not coplanar is split into two triangles along one
//!   corner diagonal (the shorter one; ties go to the diagonal through the face's first
//!   corner), and a tile face covering that cell face is cut along the same diagonal, which
//!   becomes an edge of the tile;
//! - an interface face (a fan at O) that is no longer planar is split into its fan triangles
//!   at O.
//!
//! Validity: the tiles are cones from the mapped centre over regions of the cell boundary, so
//! they are proper solids exactly when every planar piece of the cell boundary faces away from
//! the centre. [`Hexa::new`] checks that (with the margin [`STAR_MARGIN_REL`]) and refuses a cell
//! that folds over itself.

use crate::mesh::{CellFace, FaceKind, Mesh, metrics};
use crate::tolerance::PLANARITY_REL;
use glam::{DMat3, DVec3};

/// Smallest distance of the cell centre from the plane of any boundary piece, relative to the
/// cell's diameter, for the cell to count as not folded over itself. A cube has 0.29; at 1e-3
/// a 50 mm cell's tiles would be thinner than 0.1 mm near the centre, thinner than any sheet.
pub const STAR_MARGIN_REL: f64 = 1e-3;

/// Corner index of (i, j, k) in {0, 1}^3: i + 2 j + 4 k (i along x, j along y, k along z).
pub fn corner_index(i: usize, j: usize, k: usize) -> usize {
    i + 2 * j + 4 * k
}

/// The unit-cube position (-1 or 1 per axis) of corner `c`.
pub fn corner_unit(c: usize) -> DVec3 {
    DVec3::new(
        if c & 1 == 1 { 1.0 } else { -1.0 },
        if c & 2 == 2 { 1.0 } else { -1.0 },
        if c & 4 == 4 { 1.0 } else { -1.0 },
    )
}

/// The corners of each cell face, counter-clockwise seen from outside.
pub fn face_corners(f: CellFace) -> [usize; 4] {
    match f {
        CellFace::NegZ => [0, 2, 3, 1],
        CellFace::PosZ => [4, 5, 7, 6],
        CellFace::NegX => [0, 4, 6, 2],
        CellFace::PosX => [1, 3, 7, 5],
        CellFace::NegY => [0, 1, 5, 4],
        CellFace::PosY => [2, 6, 7, 3],
    }
}

/// Why a cell cannot carry tiles.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HexaError {
    /// The cell's centre does not see every boundary piece from inside.
    #[error(
        "the cell folds over itself: its centre is {depth:.3} mm from the {face} face's plane \
         (at least {min:.3} mm needed)"
    )]
    Folded {
        /// Signed distance of the centre inside the offending piece's plane (mm).
        depth: f64,
        /// The cell face.
        face: &'static str,
        /// The required distance.
        min: f64,
    },
    /// A tile face on a split cell face does not hold both ends of the diagonal.
    #[error("a tile face on the non-planar {face} cell face does not span its diagonal")]
    PartialSplitFace {
        /// The cell face.
        face: &'static str,
    },
}

/// A hexahedral cell: eight corners and, per cell face, the diagonal it is split along.
#[derive(Debug, Clone, PartialEq)]
pub struct Hexa {
    /// Corners by [`corner_index`].
    pub corners: [DVec3; 8],
    /// For each face of [`CellFace::ALL`]: `None` when planar, else the two corners of the
    /// diagonal (as positions 0/2 or 1/3 of [`face_corners`]).
    pub split: [Option<[usize; 2]>; 6],
}

fn face_slot(f: CellFace) -> usize {
    CellFace::ALL
        .iter()
        .position(|&g| g == f)
        .expect("ALL holds every face")
}

impl Hexa {
    /// A cell from its corners; decides the face splits and checks that the cell does not fold
    /// over itself.
    pub fn new(corners: [DVec3; 8]) -> Result<Self, HexaError> {
        let mut split = [None; 6];
        for f in CellFace::ALL {
            let q = face_corners(f).map(|c| corners[c]);
            let dev = metrics::planarity_deviation(&q);
            if dev > PLANARITY_REL * metrics::loop_diameter(&q) {
                let d02 = q[0].distance_squared(q[2]);
                let d13 = q[1].distance_squared(q[3]);
                let fc = face_corners(f);
                split[face_slot(f)] = Some(if d13 < d02 * (1.0 - 1e-12) {
                    [fc[1], fc[3]]
                } else {
                    [fc[0], fc[2]]
                });
            }
        }
        let h = Hexa { corners, split };
        h.check_star()?;
        Ok(h)
    }

    /// The centre: the mean of the corners (the image of the cube's centre).
    pub fn centre(&self) -> DVec3 {
        self.corners.iter().copied().sum::<DVec3>() / 8.0
    }

    /// The trilinear image of a unit-cube point `u` in `[-1, 1]^3`.
    pub fn map(&self, u: DVec3) -> DVec3 {
        let t = (u + DVec3::ONE) * 0.5;
        let c = &self.corners;
        // a (1 - s) + b s is exactly a at s = 0 and exactly b at s = 1, so a point of a face
        // shared by two cells comes out bit for bit the same from both.
        let lerp = |a: DVec3, b: DVec3, s: f64| a * (1.0 - s) + b * s;
        let x00 = lerp(c[0], c[1], t.x);
        let x10 = lerp(c[2], c[3], t.x);
        let x01 = lerp(c[4], c[5], t.x);
        let x11 = lerp(c[6], c[7], t.x);
        lerp(lerp(x00, x10, t.y), lerp(x01, x11, t.y), t.z)
    }

    /// The planar pieces of a cell face: the quad, or its two triangles.
    pub fn face_pieces(&self, f: CellFace) -> Vec<Vec<DVec3>> {
        let fc = face_corners(f);
        match self.split[face_slot(f)] {
            None => vec![fc.iter().map(|&c| self.corners[c]).collect()],
            Some([a, b]) => {
                let ia = fc.iter().position(|&c| c == a).expect("diagonal corner");
                let ib = fc.iter().position(|&c| c == b).expect("diagonal corner");
                let half = |from: usize, to: usize| -> Vec<DVec3> {
                    let mut v = Vec::new();
                    let mut k = from;
                    loop {
                        v.push(self.corners[fc[k]]);
                        if k == to {
                            break;
                        }
                        k = (k + 1) % 4;
                    }
                    v
                };
                vec![half(ia, ib), half(ib, ia)]
            }
        }
    }

    /// The cell volume (its planar pieces form a closed polyhedron).
    pub fn volume(&self) -> f64 {
        let c = self.centre();
        CellFace::ALL
            .into_iter()
            .flat_map(|f| self.face_pieces(f))
            .map(|p| {
                (1..p.len() - 1)
                    .map(|i| (p[0] - c).dot((p[i] - c).cross(p[i + 1] - c)) / 6.0)
                    .sum::<f64>()
            })
            .sum()
    }

    fn diameter(&self) -> f64 {
        let lo = self.corners.iter().fold(DVec3::INFINITY, |a, p| a.min(*p));
        let hi = self
            .corners
            .iter()
            .fold(DVec3::NEG_INFINITY, |a, p| a.max(*p));
        (hi - lo).length()
    }

    fn check_star(&self) -> Result<(), HexaError> {
        let c = self.centre();
        let min = STAR_MARGIN_REL * self.diameter();
        for f in CellFace::ALL {
            for piece in self.face_pieces(f) {
                let n = metrics::newell(&piece).normalize_or_zero();
                let depth = (piece[0] - c).dot(n);
                if depth.is_nan() || depth < min {
                    return Err(HexaError::Folded {
                        depth,
                        face: f.name(),
                        min,
                    });
                }
            }
        }
        Ok(())
    }

    /// Maps a unit-cell tile mesh into the cell, keeping faces planar (see the module doc).
    /// Face kinds are kept; split faces give several faces of the same kind.
    pub fn map_mesh(&self, unit: &Mesh) -> Result<Mesh, HexaError> {
        let positions: Vec<DVec3> = unit.positions.iter().map(|&p| self.map(p)).collect();
        let mut faces: Vec<Vec<usize>> = Vec::with_capacity(unit.faces.len() + 8);
        let mut kinds: Vec<FaceKind> = Vec::with_capacity(unit.faces.len() + 8);
        for (loop_, &kind) in unit.faces.iter().zip(&unit.kinds) {
            let split = match kind {
                FaceKind::Boundary(f) => self.split[face_slot(f)].map(|d| (f, d)),
                _ => None,
            };
            if let Some((f, [a, b])) = split {
                let at = |c: usize| {
                    loop_
                        .iter()
                        .position(|&v| unit.positions[v] == corner_unit(c))
                };
                let (Some(ia), Some(ib)) = (at(a), at(b)) else {
                    return Err(HexaError::PartialSplitFace { face: f.name() });
                };
                for (from, to) in [(ia, ib), (ib, ia)] {
                    let mut piece = Vec::new();
                    let mut k = from;
                    loop {
                        piece.push(loop_[k]);
                        if k == to {
                            break;
                        }
                        k = (k + 1) % loop_.len();
                    }
                    faces.push(piece);
                    kinds.push(kind);
                }
                continue;
            }
            let pts: Vec<DVec3> = loop_.iter().map(|&v| positions[v]).collect();
            let planar =
                metrics::planarity_deviation(&pts) <= PLANARITY_REL * metrics::loop_diameter(&pts);
            if planar || loop_.len() == 3 {
                faces.push(loop_.clone());
                kinds.push(kind);
            } else {
                // A fan at the loop's first vertex (the centre O for interface faces).
                for i in 1..loop_.len() - 1 {
                    faces.push(vec![loop_[0], loop_[i], loop_[i + 1]]);
                    kinds.push(kind);
                }
            }
        }
        Ok(Mesh {
            positions,
            faces,
            kinds,
        })
    }
}

/// A unit-cell tile mesh under a cube symmetry `s` (a signed permutation matrix): positions
/// mapped, loops reversed when `s` is improper (and rotated so that a loop through the centre
/// O still starts at O, as interface fans do), boundary kinds moved to the image faces.
pub fn symmetric(unit: &Mesh, s: DMat3) -> Mesh {
    let mut m = unit.transformed(s);
    for f in &mut m.faces {
        if let Some(k) = f.iter().position(|&v| m.positions[v] == DVec3::ZERO) {
            f.rotate_left(k);
        }
    }
    for k in &mut m.kinds {
        if let FaceKind::Boundary(f) = *k {
            *k = FaceKind::Boundary(
                CellFace::from_normal(s * f.normal()).expect("a cube symmetry maps axes to axes"),
            );
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Tile, TileParams};

    fn cube(s: f64) -> [DVec3; 8] {
        std::array::from_fn(|c| corner_unit(c) * s)
    }

    #[test]
    fn cube_cell_maps_exactly() {
        let h = Hexa::new(cube(25.0)).unwrap();
        assert!(h.split.iter().all(Option::is_none));
        assert_eq!(
            h.map(DVec3::new(0.5, -1.0, 0.25)),
            DVec3::new(12.5, -25.0, 6.25)
        );
        assert!((h.volume() - 125_000.0).abs() < 1e-6);
        let t = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
        let m = h.map_mesh(&t.warp).unwrap();
        assert_eq!(m.faces.len(), t.warp.faces.len());
        assert!((m.volume() - 62_500.0).abs() < 1e-6);
    }

    #[test]
    fn twisted_cell_splits_and_keeps_volume() {
        let mut c = cube(1.0);
        c[7].z += 0.3; // lift one top corner: the top face is no longer planar
        c[3].z += 0.3; // and keep the vertical edge straight
        let h = Hexa::new(c).unwrap();
        assert!(h.split[face_slot(CellFace::PosZ)].is_some());
        assert!(h.split[face_slot(CellFace::NegZ)].is_some());
        let t = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
        let w = h.map_mesh(&t.warp).unwrap();
        let f = h.map_mesh(&symmetric(&t.warp, crate::tile::M)).unwrap();
        assert!((w.volume() + f.volume() - h.volume()).abs() < 1e-12);
        for m in [&w, &f] {
            for k in 0..m.faces.len() {
                let p = m.face_points(k);
                assert!(metrics::planarity_deviation(&p) < 1e-12);
            }
        }
    }

    #[test]
    fn folded_cell_is_refused() {
        let mut c = cube(1.0);
        // Twist 5 against a half-thickness of 1: more than 4 T, the top dips below the centre.
        c[7].z -= 5.0;
        c[3].z -= 5.0;
        assert!(matches!(Hexa::new(c), Err(HexaError::Folded { .. })));
    }
}
