//! The congruent woven tile: the warp tile as a closed polygon mesh built from the boundary
//! curve, the weft tile as M applied to it, and the whole cell.
//!
//! Construction (unit cell, tile.md steps 5 and 6): the warp tile is the cone from the centre O
//! over the part of the cube surface below the curve. Its faces are
//! - the bottom square (z = -1),
//! - on each side square, the region under the curve, split into separate faces where the
//!   curve touches the bottom edge (a = 1) and omitted where it is empty (a = b = 1 on x faces),
//! - the interface: one planar fan face (O, q_i, edge points..., q_(i+1)) per chord of the
//!   smoothed polygon, consecutive coplanar fans merged.
//!
//! Vertices that lie on a cube edge inside another face's edge are inserted into that face's
//! loop, so the mesh has no T-junctions and is a closed 2-manifold.

use crate::curve::{BoundaryCurve, CurveError};
use crate::mesh::{CellFace, FaceKind, Mesh};
use crate::params::{Part, TileParams};
use crate::tolerance::COPLANAR_MERGE;
use glam::{DMat3, DVec2, DVec3};
use std::collections::HashMap;

/// The linear map M(x, y, z) = (-y, x, -z) as a matrix (determinant -1).
pub const M: DMat3 = DMat3::from_cols(
    DVec3::new(0.0, 1.0, 0.0),
    DVec3::new(-1.0, 0.0, 0.0),
    DVec3::new(0.0, 0.0, -1.0),
);

/// Why a tile could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TileError {
    /// Invalid parameters.
    #[error(transparent)]
    Param(#[from] crate::params::ParamError),
    /// The boundary curve could not be built.
    #[error(transparent)]
    Curve(#[from] CurveError),
}

/// One congruent woven tile: its parameters, boundary curve and warp-tile mesh (unit cell).
#[derive(Debug, Clone, PartialEq)]
pub struct Tile {
    /// The parameters it was built from.
    pub params: TileParams,
    /// The boundary curve on the unit cube.
    pub curve: BoundaryCurve,
    /// The warp tile on the unit cell `[-1, 1]^3`.
    pub warp: Mesh,
    /// Index of the centre O in `warp.positions`.
    pub centre: usize,
}

impl Tile {
    /// Builds the tile for the given parameters (validated here).
    pub fn new(params: &TileParams) -> Result<Self, TileError> {
        params.validate()?;
        let curve = BoundaryCurve::new(params)?;
        let warp = build_warp(&curve);
        Ok(Self {
            params: *params,
            curve,
            warp,
            centre: 0,
        })
    }

    /// The weft tile on the unit cell: M applied to the warp tile (faces re-oriented outward).
    pub fn weft(&self) -> Mesh {
        let mut m = self.warp.transformed(M);
        for k in &mut m.kinds {
            if let FaceKind::Boundary(f) = *k {
                *k = FaceKind::Boundary(
                    CellFace::from_normal(M * f.normal()).expect("M maps axes to axes"),
                );
            }
        }
        m
    }

    /// The named solids of a part on the unit cell: one for warp or weft, two for the cell.
    pub fn part_unit(&self, part: Part) -> Vec<(&'static str, Mesh)> {
        match part {
            Part::Warp => vec![("warp", self.warp.clone())],
            Part::Weft => vec![("weft", self.weft())],
            Part::Cell => vec![("warp", self.warp.clone()), ("weft", self.weft())],
        }
    }

    /// The named solids of a part in mm (cell edge = `params.size_mm`, centred at the origin).
    pub fn part_mm(&self, part: Part) -> Vec<(&'static str, Mesh)> {
        let s = self.mm_per_unit();
        self.part_unit(part)
            .into_iter()
            .map(|(n, m)| (n, m.scaled(s)))
            .collect()
    }

    /// Millimetres per unit-cell unit (half the cell edge).
    pub fn mm_per_unit(&self) -> f64 {
        0.5 * self.params.size_mm
    }

    /// The warp tile in mm.
    pub fn scaled(&self) -> Mesh {
        self.warp.scaled(self.mm_per_unit())
    }

    /// Sum of the interface face angles at the centre O (radians).
    pub fn centre_angle_sum(&self) -> f64 {
        self.warp.angle_sums()[self.centre]
    }
}

/// Exact-position vertex pool: equal coordinates give the same index.
struct Pool {
    positions: Vec<DVec3>,
    index: HashMap<[u64; 3], usize>,
}

impl Pool {
    fn get(&mut self, p: DVec3) -> usize {
        // Normalise -0.0 to 0.0 so that equal values hash equally.
        let key = [p.x + 0.0, p.y + 0.0, p.z + 0.0].map(f64::to_bits);
        *self.index.entry(key).or_insert_with(|| {
            self.positions.push(p);
            self.positions.len() - 1
        })
    }
}

/// Side square k's point at local (u, v); see [`crate::curve`] for the frame.
fn side_point(k: usize, uv: DVec2) -> DVec3 {
    let (u, v) = (uv.x, uv.y);
    match k {
        0 => DVec3::new(1.0, u, v),
        1 => DVec3::new(-u, 1.0, v),
        2 => DVec3::new(-1.0, -u, v),
        _ => DVec3::new(u, -1.0, v),
    }
}

const SIDE_FACES: [CellFace; 4] = [
    CellFace::PosX,
    CellFace::PosY,
    CellFace::NegX,
    CellFace::NegY,
];

fn build_warp(curve: &BoundaryCurve) -> Mesh {
    let mut pool = Pool {
        positions: Vec::new(),
        index: HashMap::new(),
    };
    let centre = pool.get(DVec3::ZERO);
    let cv: Vec<usize> = curve.positions().map(|p| pool.get(p)).collect();
    let mut faces: Vec<Vec<usize>> = Vec::new();
    let mut kinds: Vec<FaceKind> = Vec::new();

    // Bottom square, counter-clockwise seen from below.
    let bottom = [(-1.0, -1.0), (-1.0, 1.0), (1.0, 1.0), (1.0, -1.0)]
        .map(|(x, y)| pool.get(DVec3::new(x, y, -1.0)));
    faces.push(bottom.to_vec());
    kinds.push(FaceKind::Boundary(CellFace::NegZ));

    // Regions under the curve on the side squares.
    for (k, square) in curve.squares.iter().enumerate() {
        let corner_l = pool.get(side_point(k, DVec2::new(-1.0, -1.0)));
        let corner_r = pool.get(side_point(k, DVec2::new(1.0, -1.0)));
        let on_bottom = |i: usize| curve.points[i].pos.z == -1.0;
        let last = square.len() - 1;
        let mut s = 0;
        for e in 1..=last {
            if !(on_bottom(square[e]) || e == last) {
                continue;
            }
            let piece = &square[s..=e];
            if piece.iter().any(|&i| !on_bottom(i)) {
                let mut loop_ = Vec::with_capacity(piece.len() + 2);
                if !on_bottom(piece[0]) {
                    loop_.push(corner_l);
                }
                if !on_bottom(piece[piece.len() - 1]) {
                    loop_.push(corner_r);
                }
                loop_.extend(piece.iter().rev().map(|&i| cv[i]));
                // A curve end on a bottom corner coincides with the corner vertex.
                loop_.dedup();
                if loop_.len() > 1 && loop_[0] == loop_[loop_.len() - 1] {
                    loop_.pop();
                }
                if loop_.len() >= 3 {
                    faces.push(loop_);
                    kinds.push(FaceKind::Boundary(SIDE_FACES[k]));
                }
            }
            s = e;
        }
    }

    // Interface fans, one per chord, coplanar neighbours merged.
    for fan in interface_fans(curve, &pool.positions, &cv) {
        let mut loop_ = vec![centre];
        loop_.extend(fan);
        faces.push(loop_);
        kinds.push(FaceKind::Interface);
    }

    let positions = pool.positions;
    insert_edge_vertices(&positions, &mut faces);
    Mesh {
        positions,
        faces,
        kinds,
    }
}

/// The interface's fan faces, as runs of curve vertex indices (the centre is prepended later).
fn interface_fans(curve: &BoundaryCurve, positions: &[DVec3], cv: &[usize]) -> Vec<Vec<usize>> {
    let n = curve.points.len();
    let first = (0..n)
        .find(|&i| !curve.points[i].inserted)
        .expect("a curve has original points");
    // One run per chord: from an original point over inserted points to the next original.
    let mut chords: Vec<Vec<usize>> = Vec::new();
    let mut cur = vec![cv[first]];
    for step in 1..=n {
        let i = (first + step) % n;
        cur.push(cv[i]);
        if !curve.points[i].inserted {
            chords.push(std::mem::replace(&mut cur, vec![cv[i]]));
        }
    }
    // Merge consecutive coplanar chords (through the centre) while the fan stays below pi.
    let coplanar = |a: &[usize], b: &[usize]| -> bool {
        let p0 = positions[a[0]];
        let p1 = positions[a[a.len() - 1]];
        let Some(nrm) = p0.cross(p1).try_normalize() else {
            return false;
        };
        let span = p0.angle_between(positions[b[b.len() - 1]]);
        b.iter()
            .all(|&v| positions[v].dot(nrm).abs() <= COPLANAR_MERGE)
            && span + 1e-9 < std::f64::consts::PI
            && p0.cross(positions[b[b.len() - 1]]).dot(nrm) > 0.0
    };
    let mut fans: Vec<Vec<usize>> = Vec::new();
    for c in chords {
        if let Some(last) = fans.last_mut()
            && coplanar(last, &c)
        {
            last.extend_from_slice(&c[1..]);
            continue;
        }
        fans.push(c);
    }
    if fans.len() > 1 && coplanar(&fans[fans.len() - 1], &fans[0]) {
        let mut tail = fans.pop().expect("len > 1");
        tail.extend_from_slice(&fans[0][1..]);
        fans[0] = tail;
    }
    fans
}

/// Inserts, into every face edge running along a cube edge, the vertices lying strictly inside
/// it (exact test: a cube-edge point has two coordinates equal to +-1).
fn insert_edge_vertices(positions: &[DVec3], faces: &mut [Vec<usize>]) {
    // Axis of the cube edge a point lies on, if any (the free coordinate).
    let edge_axis = |p: DVec3| -> Option<usize> {
        let on = p.to_array().map(|c| c.abs() == 1.0);
        match on {
            [false, true, true] => Some(0),
            [true, false, true] => Some(1),
            [true, true, false] => Some(2),
            _ => None,
        }
    };
    let candidates: Vec<usize> = (0..positions.len())
        .filter(|&v| positions[v].abs().max_element() == 1.0)
        .collect();
    for face in faces.iter_mut() {
        let n = face.len();
        let mut out = Vec::with_capacity(n);
        for c in 0..n {
            let (a, b) = (face[c], face[(c + 1) % n]);
            out.push(a);
            let (pa, pb) = (positions[a], positions[b]);
            let d = pb - pa;
            let axis = [0, 1, 2]
                .into_iter()
                .find(|&ax| d[ax] != 0.0 && (0..3).all(|o| o == ax || d[o] == 0.0));
            let Some(ax) = axis else { continue };
            if (0..3).any(|o| o != ax && pa[o].abs() != 1.0) {
                continue; // an axis-parallel segment, but not on a cube edge
            }
            let mut inside: Vec<(f64, usize)> = candidates
                .iter()
                .filter(|&&v| v != a && v != b)
                .filter(|&&v| {
                    let p = positions[v];
                    (edge_axis(p) == Some(ax) || p.abs().min_element() == 1.0)
                        && (0..3).all(|o| o == ax || p[o] == pa[o])
                        && (p[ax] - pa[ax]) * (p[ax] - pb[ax]) < 0.0
                })
                .map(|&v| ((positions[v][ax] - pa[ax]) / d[ax], v))
                .collect();
            inside.sort_by(|x, y| x.0.total_cmp(&y.0));
            out.extend(inside.into_iter().map(|(_, v)| v));
        }
        *face = out;
    }
}
