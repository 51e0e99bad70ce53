//! Hidden-surface removal: a binary space partitioning tree of the scene's triangles, drawn
//! back to front for an orthographic view (the painter's algorithm made exact).
//!
//! Every face is cut into triangles ([`super::triangulate`]); with a scene of closed solids
//! the triangles turned away from the viewer are dropped first (they are always hidden).
//! The tree is built by picking a triangle's plane, sorting the others to its front, back or
//! onto it, and splitting those that cross it; fragments crossing several planes are split at
//! each. Polygons that overlap in a cycle (A over B over C over A) therefore end up as pieces
//! with a consistent order, and no depth sort can go wrong.
//!
//! Exactness: the side of a point is the sign of `robust::orient3d` against the plane's three
//! defining points, which are always input points (the corners of an input triangle), never
//! computed ones; so the partition is decided exactly for the points it sees. Split points are
//! computed (rounded) from the two signed volumes of the crossing edge.
//!
//! The tree is built once per view; a picture of a subset of the objects (an assembly step)
//! draws the same order restricted to that subset, which is still a correct order.

use super::canvas::{Canvas, Pen, Shape};
use super::paint::{OUTLINE_MM, Paint};
use super::scene::Scene;
use super::triangulate::triangulate;
use super::view::View;
use glam::{DVec2, DVec3};
use robust::{Coord3D, orient3d};

/// Candidates tried for each partitioning plane (evenly spaced through the fragments); the
/// one with the fewest splits (then the best balance) is used.
const CANDIDATES: usize = 7;
/// Width of the stroke in each fill's own colour that closes the anti-aliasing seams between
/// neighbouring fragments (mm).
pub const SEAM_MM: f64 = 0.1;

/// A piece of an input triangle.
#[derive(Debug, Clone)]
pub struct Fragment {
    /// Corners (mm), counter-clockwise seen from the front.
    pub points: Vec<DVec3>,
    /// Per edge (points[i] -> points[i + 1]): part of the input face's outline.
    pub outline: Vec<bool>,
    /// The input triangle whose plane this fragment lies in (exact input points).
    support: [DVec3; 3],
    /// Unit normal of the plane (outward).
    pub normal: DVec3,
    /// The scene object it belongs to.
    pub object: usize,
}

fn c3(p: DVec3) -> Coord3D<f64> {
    Coord3D {
        x: p.x,
        y: p.y,
        z: p.z,
    }
}

/// Signed side of `p` against the plane through `s` (counter-clockwise): positive in front
/// (the side the normal points to), exact sign.
fn side(s: &[DVec3; 3], p: DVec3) -> f64 {
    -orient3d(c3(s[0]), c3(s[1]), c3(s[2]), c3(p))
}

#[allow(clippy::large_enum_variant)] // built and matched at once, never stored in bulk
enum Split {
    On,
    Front,
    Back,
    Both(Fragment, Fragment),
}

fn split(f: Fragment, plane: &[DVec3; 3]) -> (Split, Option<Fragment>) {
    let d: Vec<f64> = f.points.iter().map(|&p| side(plane, p)).collect();
    let front = d.iter().any(|&v| v > 0.0);
    let back = d.iter().any(|&v| v < 0.0);
    match (front, back) {
        (false, false) => return (Split::On, Some(f)),
        (true, false) => return (Split::Front, Some(f)),
        (false, true) => return (Split::Back, Some(f)),
        (true, true) => {}
    }
    let n = f.points.len();
    let (mut fp, mut fo, mut bp, mut bo) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for i in 0..n {
        let j = (i + 1) % n;
        let (p, q) = (f.points[i], f.points[j]);
        let (dp, dq) = (d[i], d[j]);
        let edge = f.outline[i];
        if dp >= 0.0 {
            fp.push(p);
            // The edge from p keeps its flag unless the cut starts here (then the next
            // edge on this side runs along the cut).
            fo.push(if dp == 0.0 && dq < 0.0 { false } else { edge });
        }
        if dp <= 0.0 {
            bp.push(p);
            bo.push(if dp == 0.0 && dq > 0.0 { false } else { edge });
        }
        if (dp > 0.0 && dq < 0.0) || (dp < 0.0 && dq > 0.0) {
            let t = dp / (dp - dq);
            let x = p + (q - p) * t;
            // On the side that p is on, the edge from x runs along the cut; on the other it
            // continues the crossing edge.
            if dp > 0.0 {
                fp.push(x);
                fo.push(false);
                bp.push(x);
                bo.push(edge);
            } else {
                bp.push(x);
                bo.push(false);
                fp.push(x);
                fo.push(edge);
            }
        }
    }
    let mk = |points: Vec<DVec3>, outline: Vec<bool>| Fragment {
        points,
        outline,
        support: f.support,
        normal: f.normal,
        object: f.object,
    };
    // A split point rounded onto a corner can leave a piece of zero area: it covers nothing
    // and is dropped (keeping it would make every point "inside" its degenerate outline).
    match (has_area(&fp), has_area(&bp)) {
        (true, true) => (Split::Both(mk(fp, fo), mk(bp, bo)), None),
        (true, false) => (Split::Front, Some(mk(fp, fo))),
        (false, true) => (Split::Back, Some(mk(bp, bo))),
        (false, false) => (Split::On, None),
    }
}

/// Whether a polygon has a non-zero area (its Newell normal is not zero).
fn has_area(points: &[DVec3]) -> bool {
    points.len() >= 3 && super::triangulate::newell(points) != DVec3::ZERO
}

struct Node {
    normal: DVec3,
    on: Vec<Fragment>,
    front: Option<usize>,
    back: Option<usize>,
}

/// Number of fragments a plane would split, and the front/back imbalance.
fn score(frags: &[Fragment], plane: &[DVec3; 3]) -> (usize, usize) {
    let (mut splits, mut front, mut back) = (0usize, 0usize, 0usize);
    for f in frags {
        let (mut pos, mut neg) = (false, false);
        for &p in &f.points {
            let s = side(plane, p);
            pos |= s > 0.0;
            neg |= s < 0.0;
        }
        match (pos, neg) {
            (true, true) => splits += 1,
            (true, false) => front += 1,
            (false, true) => back += 1,
            _ => {}
        }
    }
    (splits, front.abs_diff(back))
}

#[allow(clippy::type_complexity)] // a work stack of (fragments, parent link)
fn build(all: Vec<Fragment>) -> (Vec<Node>, usize) {
    let mut nodes: Vec<Node> = Vec::new();
    let mut work: Vec<(Vec<Fragment>, Option<(usize, bool)>)> = vec![(all, None)];
    let mut splits = 0usize;
    while let Some((mut frags, parent)) = work.pop() {
        if frags.is_empty() {
            continue;
        }
        let n = frags.len();
        let k = CANDIDATES.min(n);
        let best = (0..k)
            .map(|i| i * n / k)
            .min_by_key(|&i| {
                let (s, imbalance) = score(&frags, &frags[i].support);
                (s, imbalance, i)
            })
            .unwrap_or(0);
        let pivot = frags.swap_remove(best);
        let plane = pivot.support;
        let mut node = Node {
            normal: pivot.normal,
            on: vec![pivot],
            front: None,
            back: None,
        };
        let (mut front, mut back) = (Vec::new(), Vec::new());
        for f in frags {
            match split(f, &plane) {
                (Split::On, Some(f)) => node.on.push(f),
                (Split::Front, Some(f)) => front.push(f),
                (Split::Back, Some(f)) => back.push(f),
                (Split::Both(a, b), _) => {
                    splits += 1;
                    front.push(a);
                    back.push(b);
                }
                // Both pieces of a split were degenerate: nothing to draw.
                (_, None) => {}
            }
        }
        let idx = nodes.len();
        nodes.push(node);
        if let Some((p, is_front)) = parent {
            if is_front {
                nodes[p].front = Some(idx);
            } else {
                nodes[p].back = Some(idx);
            }
        }
        work.push((front, Some((idx, true))));
        work.push((back, Some((idx, false))));
    }
    (nodes, splits)
}

/// The scene seen from a view: its fragments in back-to-front order.
#[derive(Debug, Clone)]
pub struct Render {
    /// The view.
    pub view: View,
    /// Fragments, farthest first: drawing them in this order shows only what is visible.
    pub fragments: Vec<Fragment>,
    /// Screen bounds (right, up) of the whole scene, in scene units (mm).
    pub bounds: (DVec2, DVec2),
    /// Fragments created by splitting (a measure of the tree's cost).
    pub splits: usize,
}

impl Render {
    /// Sorts the scene for the view (see the module docs).
    pub fn new(scene: &Scene, view: View) -> Self {
        let d = view.towards_viewer;
        let mut frags = Vec::new();
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        for f in &scene.faces {
            for &p in &f.points {
                let q = view.project(p);
                lo = lo.min(q);
                hi = hi.max(q);
            }
            for t in triangulate(&f.points) {
                let support = t.corners.map(|i| f.points[i]);
                let Some(normal) = (support[1] - support[0])
                    .cross(support[2] - support[0])
                    .try_normalize()
                else {
                    continue;
                };
                if scene.closed && normal.dot(d) <= 0.0 {
                    continue;
                }
                frags.push(Fragment {
                    points: support.to_vec(),
                    outline: t.outline.to_vec(),
                    support,
                    normal,
                    object: f.object,
                });
            }
        }
        if !lo.is_finite() {
            lo = DVec2::ZERO;
            hi = DVec2::ZERO;
        }
        let (mut nodes, splits) = build(frags);
        // Back to front: at each node the far side, the node's own plane, the near side.
        let mut order = Vec::new();
        enum Visit {
            Node(usize),
            Emit(usize),
        }
        let mut stack = if nodes.is_empty() {
            Vec::new()
        } else {
            vec![Visit::Node(0)]
        };
        while let Some(v) = stack.pop() {
            match v {
                Visit::Emit(i) => order.append(&mut nodes[i].on),
                Visit::Node(i) => {
                    let n = &nodes[i];
                    let viewer_in_front = n.normal.dot(d) >= 0.0;
                    let (near, far) = if viewer_in_front {
                        (n.front, n.back)
                    } else {
                        (n.back, n.front)
                    };
                    if let Some(x) = near {
                        stack.push(Visit::Node(x));
                    }
                    stack.push(Visit::Emit(i));
                    if let Some(x) = far {
                        stack.push(Visit::Node(x));
                    }
                }
            }
        }
        Self {
            view,
            fragments: order,
            bounds: (lo, hi),
            splits,
        }
    }

    /// The nearest fragment covering a screen point (right, up, mm), i.e. the last one
    /// drawn there. Points on a fragment's edge count as covered.
    fn fragment_at(&self, q: DVec2) -> Option<&Fragment> {
        self.fragments.iter().rev().find(|f| {
            let p: Vec<DVec2> = f.points.iter().map(|&x| self.view.project(x)).collect();
            let n = p.len();
            (0..n).all(|i| (p[(i + 1) % n] - p[i]).perp_dot(q - p[i]) >= 0.0)
        })
    }

    /// The object seen at a screen point (see [`Render::fragment_at`]).
    pub fn object_at(&self, q: DVec2) -> Option<usize> {
        self.fragment_at(q).map(|f| f.object)
    }

    /// The depth ([`View::depth`]) of the surface seen at a screen point; None where nothing
    /// is drawn (or the surface there is edge-on).
    pub fn depth_at(&self, q: DVec2) -> Option<f64> {
        let f = self.fragment_at(q)?;
        let d = self.view.towards_viewer;
        let o = q.x * self.view.right + q.y * self.view.up;
        let nd = f.normal.dot(d);
        (nd.abs() > 1e-12).then(|| f.normal.dot(f.support[0] - o) / nd)
    }

    /// The frame that fits the whole scene into the canvas rectangle `(x, y, w, h)` (mm, y
    /// down), centred, with at most `max_scale` canvas mm per scene mm.
    pub fn fit(&self, rect: [f64; 4], max_scale: f64) -> Frame {
        let (lo, hi) = self.bounds;
        let size = (hi - lo).max(DVec2::splat(1e-9));
        let scale = (rect[2] / size.x)
            .min(rect[3] / size.y)
            .min(max_scale)
            .max(0.0);
        let used = size * scale;
        Frame {
            view: self.view,
            scale,
            origin: DVec2::new(
                rect[0] + (rect[2] - used.x) / 2.0,
                rect[1] + (rect[3] - used.y) / 2.0,
            ),
            lo: DVec2::new(lo.x, hi.y),
        }
    }

    /// Draws the fragments of the objects `paint` gives a paint for, in order, into the
    /// canvas through `frame`: each fragment filled (shaded), then its outline edges.
    pub fn draw(&self, canvas: &mut Canvas, frame: &Frame, paint: &dyn Fn(usize) -> Option<Paint>) {
        let light = self.view.light;
        for f in &self.fragments {
            let Some(p) = paint(f.object) else { continue };
            let pts: Vec<DVec2> = f.points.iter().map(|&x| frame.map(x)).collect();
            let fill = p.shaded(f.normal, light);
            canvas.push(Shape {
                subpaths: vec![pts.clone()],
                closed: true,
                fill: Some(fill),
                pen: Some(Pen::solid(fill, SEAM_MM)),
            });
            if let Some(colour) = p.outline {
                let n = pts.len();
                let segs: Vec<Vec<DVec2>> = (0..n)
                    .filter(|&i| f.outline[i])
                    .map(|i| vec![pts[i], pts[(i + 1) % n]])
                    .collect();
                if !segs.is_empty() {
                    canvas.push(Shape {
                        subpaths: segs,
                        closed: false,
                        fill: None,
                        pen: Some(Pen::solid(colour, OUTLINE_MM)),
                    });
                }
            }
        }
    }
}

/// Where a render sits on a canvas: screen (right, up) in scene mm to canvas mm (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// The view.
    pub view: View,
    /// Canvas mm per scene mm.
    pub scale: f64,
    /// Canvas position of the screen point `lo`.
    pub origin: DVec2,
    /// Screen (left, top) of the scene bounds.
    pub lo: DVec2,
}

impl Frame {
    /// Canvas position of a scene point.
    pub fn map(&self, p: DVec3) -> DVec2 {
        let q = self.view.project(p);
        DVec2::new(
            self.origin.x + (q.x - self.lo.x) * self.scale,
            self.origin.y + (self.lo.y - q.y) * self.scale,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_is_positive_in_front() {
        let s = [DVec3::ZERO, DVec3::X, DVec3::Y];
        assert!(side(&s, DVec3::Z) > 0.0);
        assert!(side(&s, -DVec3::Z) < 0.0);
        assert_eq!(side(&s, DVec3::new(0.3, 0.7, 0.0)), 0.0);
    }

    #[test]
    fn a_split_keeps_area_and_outline() {
        let support = [
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(0.0, 2.0, 0.0),
        ];
        let f = Fragment {
            points: support.to_vec(),
            outline: vec![true; 3],
            support,
            normal: DVec3::Z,
            object: 0,
        };
        // The plane x = 1.
        let plane = [
            DVec3::X,
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(1.0, 1.0, 0.0),
        ];
        let (Split::Both(a, b), None) = split(f, &plane) else {
            panic!("crosses")
        };
        let area = |g: &Fragment| {
            let n = g.points.len();
            (0..n)
                .map(|i| {
                    g.points[i]
                        .truncate()
                        .perp_dot(g.points[(i + 1) % n].truncate())
                })
                .sum::<f64>()
                / 2.0
        };
        assert!((area(&a) + area(&b) - 2.0).abs() < 1e-12);
        // One cut edge on each side, the other edges are outline.
        assert_eq!(a.outline.iter().filter(|o| !**o).count(), 1);
        assert_eq!(b.outline.iter().filter(|o| !**o).count(), 1);
    }
}
