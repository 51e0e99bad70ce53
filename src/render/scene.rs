//! The [`Scene`]: planar polygons in 3D (mm), each with a [`Paint`] and the object it belongs
//! to (a placed tile, a mesh). Faces are counter-clockwise seen from outside, like
//! [`Mesh`] faces; a scene of closed meshes may drop the faces turned away from the viewer.

use super::paint::Paint;
use crate::mesh::Mesh;
use glam::{DMat4, DVec3};

/// One polygon of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Face {
    /// Its corners (mm), counter-clockwise seen from outside.
    pub points: Vec<DVec3>,
    /// Index into [`Scene::objects`].
    pub object: usize,
}

/// An object of a scene: a name and its usual paint.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// Its name (the OBJ object name `tile-R-C-warp` for a placed tile).
    pub name: String,
    /// How it is painted unless the caller says otherwise.
    pub paint: Paint,
    /// Grid row and column of a placed tile.
    pub cell: Option<(usize, usize)>,
}

/// Placed polygons.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The polygons.
    pub faces: Vec<Face>,
    /// The objects the polygons belong to.
    pub objects: Vec<Object>,
    /// Every object is a closed, outward-oriented solid: faces turned away from the viewer
    /// are hidden and may be dropped.
    pub closed: bool,
}

impl Default for Scene {
    fn default() -> Self {
        Self::new()
    }
}

impl Scene {
    /// An empty scene of closed objects.
    pub fn new() -> Self {
        Self {
            faces: Vec::new(),
            objects: Vec::new(),
            closed: true,
        }
    }

    /// A scene of one mesh.
    pub fn from_mesh(mesh: &Mesh, name: &str, paint: Paint) -> Self {
        let mut s = Self::new();
        s.add_mesh(mesh, DMat4::IDENTITY, name, paint, None);
        s
    }

    /// Adds a mesh moved by `transform` (an affine map; a mirror keeps faces outward) as one
    /// object; returns its index.
    pub fn add_mesh(
        &mut self,
        mesh: &Mesh,
        transform: DMat4,
        name: &str,
        paint: Paint,
        cell: Option<(usize, usize)>,
    ) -> usize {
        let object = self.objects.len();
        self.objects.push(Object {
            name: name.to_string(),
            paint,
            cell,
        });
        let flip = transform.determinant() < 0.0;
        for f in &mesh.faces {
            let mut points: Vec<DVec3> = f
                .iter()
                .map(|&v| transform.transform_point3(mesh.positions[v]))
                .collect();
            if flip {
                points.reverse();
            }
            self.faces.push(Face { points, object });
        }
        object
    }

    /// The object index of a name.
    pub fn object(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.name == name)
    }

    /// Axis-aligned bounds of every face point; None for an empty scene.
    pub fn bounds(&self) -> Option<(DVec3, DVec3)> {
        let mut it = self.faces.iter().flat_map(|f| f.points.iter().copied());
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p))))
    }
}
