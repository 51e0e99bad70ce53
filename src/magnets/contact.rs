//! Contacts: pairs of consecutive tiles of one thread and the face region they share.
//!
//! A warp tile touches the next warp tile of its column (row R + 1, wrapping around a
//! cylinder), a weft tile the next weft tile of its row (column C + 1). The shared face is
//! found from the meshes alone: the plane in which a face of one tile and a face of the other
//! lie with opposite normals. The shared region is the intersection of the two tiles' regions
//! in that plane (union of each tile's faces there), computed exactly by polygon booleans.
//!
//! Each contact carries a [`Frame`] on the shared plane: its origin is the centre of the cell
//! face (the mean of the corners of the quad both cells share, which the hexahedral mapping
//! sends the cube face centre to), `n` is the outward normal of the first tile's face and `t`
//! the thickness axis (the first tile's type-frame z, projected into the plane).

use super::plane::{self, Frame, Region};
use crate::mesh::Mesh;
use crate::weave::{LayoutKind, Thread, Weave};
use glam::{DMat3, DVec2, DVec3};
use std::collections::HashMap;

/// Two faces are in one plane when every vertex is this close to it (mm): the layouts place
/// vertices within 1e-6 mm of their exact positions (docs/layout-format.md).
pub const PLANE_TOL_MM: f64 = 1e-6;
/// Two unit normals are opposite (or equal) when their dot product is within this of -1 (+1).
pub const NORMAL_TOL: f64 = 1e-9;

/// Two consecutive tiles of one thread touching across a cell face.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// Index (into `Weave::tiles`) of the earlier tile along the thread.
    pub a: usize,
    /// Index of its successor.
    pub b: usize,
    /// The frame on the shared plane (origin: cell-face centre; `n`: outward from `a`).
    pub frame: Frame,
    /// The smallest index of `a`'s faces in the shared plane (names the type's face).
    pub face_a: usize,
    /// The smallest index of `b`'s faces in the shared plane.
    pub face_b: usize,
    /// The shared region, in frame coordinates (mm).
    pub region: Region,
}

/// Why contacts could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContactError {
    /// Two consecutive tiles of a thread share no face (a broken layout).
    #[error("tiles {a} and {b} are consecutive along their thread but share no face")]
    NoSharedFace {
        /// First tile's object name.
        a: String,
        /// Second tile's object name.
        b: String,
    },
}

/// Unit normal and plane offset of a face; `None` when degenerate.
fn plane_of(mesh: &Mesh, f: usize) -> Option<(DVec3, f64)> {
    let n = mesh.face_normal(f)?;
    let n = n.try_normalize()?;
    Some((n, n.dot(mesh.positions[mesh.faces[f][0]])))
}

fn on_plane(mesh: &Mesh, f: usize, n: DVec3, off: f64) -> bool {
    mesh.faces[f]
        .iter()
        .all(|&v| (n.dot(mesh.positions[v]) - off).abs() <= PLANE_TOL_MM)
}

/// Faces of `mesh` in the plane (n, off) whose outward normal is `n`.
pub fn faces_in_plane(mesh: &Mesh, n: DVec3, off: f64) -> Vec<usize> {
    (0..mesh.faces.len())
        .filter(|&f| {
            plane_of(mesh, f).is_some_and(|(m, _)| m.dot(n) > 1.0 - NORMAL_TOL)
                && on_plane(mesh, f, n, off)
        })
        .collect()
}

/// The union of the given faces in frame coordinates.
pub fn region_of(mesh: &Mesh, faces: &[usize], frame: &Frame) -> Region {
    let polys: Vec<Vec<DVec2>> = faces
        .iter()
        .map(|&f| {
            mesh.faces[f]
                .iter()
                .map(|&v| frame.to_2d(mesh.positions[v]))
                .collect()
        })
        .collect();
    plane::union(&polys)
}

/// The shared plane of two tiles: the outward normal of `a`'s face and its offset.
fn shared_plane(a: &Mesh, b: &Mesh) -> Option<(DVec3, f64)> {
    for f in 0..a.faces.len() {
        let Some((n, off)) = plane_of(a, f) else {
            continue;
        };
        for g in 0..b.faces.len() {
            let Some((m, _)) = plane_of(b, g) else {
                continue;
            };
            if m.dot(n) < -1.0 + NORMAL_TOL && on_plane(b, g, n, off) {
                return Some((n, off));
            }
        }
    }
    None
}

/// Mean of the corners of the convex hull of the points (collinear points dropped); the
/// centroid of the hull when it is not a quad.
fn face_centre(points: &[DVec2]) -> DVec2 {
    let mut p: Vec<DVec2> = points.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    p.dedup_by(|a, b| (*a - *b).length() < PLANE_TOL_MM);
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    // Strictly convex turns only (tolerance relative to the points' spread).
    let scale = p
        .iter()
        .fold(0.0f64, |m, q| m.max((*q - p[0]).length()))
        .max(1.0);
    let eps = 1e-9 * scale * scale;
    let mut hull: Vec<DVec2> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &DVec2>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= eps
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    if hull.len() == 4 {
        return hull.iter().copied().sum::<DVec2>() / 4.0;
    }
    plane::centroid(&vec![hull.clone()])
        .unwrap_or_else(|| hull.iter().copied().sum::<DVec2>() / hull.len().max(1) as f64)
}

/// The successor of a tile along its thread, if any.
fn successor(w: &Weave, row: usize, col: usize, thread: Thread) -> Option<(usize, usize)> {
    match thread {
        Thread::Warp if row + 1 < w.spec.rows => Some((row + 1, col)),
        Thread::Warp if w.spec.layout == LayoutKind::Cylinder && w.spec.rows > 2 => Some((0, col)),
        Thread::Warp => None,
        Thread::Weft => (col + 1 < w.spec.cols).then_some((row, col + 1)),
    }
}

/// Every contact of the weave, in tile order (warp contacts of a tile before weft ones).
pub fn contacts(w: &Weave) -> Result<Vec<Contact>, ContactError> {
    let index: HashMap<(usize, usize, Thread), usize> = w
        .tiles
        .iter()
        .enumerate()
        .map(|(i, t)| ((t.row, t.col, t.thread), i))
        .collect();
    let mut out = Vec::new();
    for (ia, ta) in w.tiles.iter().enumerate() {
        let Some((r, c)) = successor(w, ta.row, ta.col, ta.thread) else {
            continue;
        };
        let Some(&ib) = index.get(&(r, c, ta.thread)) else {
            continue;
        };
        let tb = &w.tiles[ib];
        let (n, off) =
            shared_plane(&ta.mesh, &tb.mesh).ok_or_else(|| ContactError::NoSharedFace {
                a: ta.object(),
                b: tb.object(),
            })?;
        let fa = faces_in_plane(&ta.mesh, n, off);
        let fb = faces_in_plane(&tb.mesh, -n, -off);
        // The cell face: this tile's and its cell mate's faces in the plane.
        let other = match ta.thread {
            Thread::Warp => Thread::Weft,
            Thread::Weft => Thread::Warp,
        };
        let mut corners: Vec<DVec3> = fa
            .iter()
            .flat_map(|&f| ta.mesh.faces[f].iter().map(|&v| ta.mesh.positions[v]))
            .collect();
        if let Some(&im) = index.get(&(ta.row, ta.col, other)) {
            let m = &w.tiles[im].mesh;
            for f in faces_in_plane(m, n, off) {
                corners.extend(m.faces[f].iter().map(|&v| m.positions[v]));
            }
        }
        let up = DMat3::from_mat4(ta.transform) * DVec3::Z;
        let probe = Frame::new(corners[0], n, up)
            .or_else(|| Frame::new(corners[0], n, n.any_orthonormal_vector()))
            .expect("a direction off the normal");
        let c2: Vec<DVec2> = corners.iter().map(|&p| probe.to_2d(p)).collect();
        let centre = probe.to_3d(face_centre(&c2));
        let frame = Frame {
            origin: centre,
            ..probe
        };
        let region = plane::intersect(
            &region_of(&ta.mesh, &fa, &frame),
            &region_of(&tb.mesh, &fb, &frame),
        );
        out.push(Contact {
            a: ia,
            b: ib,
            frame,
            face_a: fa[0],
            face_b: fb[0],
            region,
        });
    }
    Ok(out)
}
