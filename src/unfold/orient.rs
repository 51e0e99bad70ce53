//! Consistent face orientation before unfolding.
//!
//! Two faces sharing a manifold edge must run it in opposite directions, or the unfolder can
//! only cut it (it cannot tell which side is outside). Meshes from the wild often have a few
//! faces wound the wrong way (the survey's truck: 64 such edges). [`orient`] turns faces so
//! that every manifold edge is consistent where the surface is orientable: a breadth-first walk
//! over manifold edges from the lowest unvisited face, then, per connected region, the
//! orientation covering the larger area is kept (so a mostly right mesh keeps its outside).
//! Edges that still disagree (a non-orientable surface such as a Moebius strip) stay cut-only.

use crate::mesh::{Mesh, Topology};
use std::borrow::Cow;
use std::collections::VecDeque;

/// The mesh with faces turned to agree with their neighbours, and how many were turned.
/// A turned face keeps its first corner and reverses the rest of its loop. Consistent meshes
/// come back borrowed, not copied (and 0).
pub fn orient(mesh: &Mesh) -> (Cow<'_, Mesh>, usize) {
    let topo = Topology::new(mesh);
    let nf = mesh.faces.len();
    let mut flip = vec![false; nf];
    let mut seen = vec![false; nf];
    let mut turned = 0;
    let mut out = Cow::Borrowed(mesh);
    for seed in 0..nf {
        if seen[seed] {
            continue;
        }
        seen[seed] = true;
        let mut region = vec![seed];
        let mut queue = VecDeque::from([seed]);
        while let Some(f) = queue.pop_front() {
            for &e in &topo.face_edges[f] {
                let edge = &topo.edges[e];
                if edge.uses.len() != 2 {
                    continue;
                }
                let (uf, ug) = if edge.uses[0].face == f {
                    (edge.uses[0], edge.uses[1])
                } else {
                    (edge.uses[1], edge.uses[0])
                };
                let g = ug.face;
                if g == f || seen[g] {
                    continue;
                }
                // Opposite directions after turning: (uf ^ flip f) != (ug ^ flip g).
                flip[g] = !(uf.forward ^ flip[f] ^ ug.forward);
                seen[g] = true;
                region.push(g);
                queue.push_back(g);
            }
        }
        let area = |want: bool| -> f64 {
            region
                .iter()
                .filter(|&&f| flip[f] == want)
                .map(|&f| mesh.face_area(f))
                .sum()
        };
        let invert = area(true) > area(false);
        for &f in &region {
            if flip[f] != invert {
                out.to_mut().faces[f][1..].reverse();
                turned += 1;
            }
        }
    }
    (out, turned)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cube_with_two_faces_wound_wrong_is_made_consistent() {
        let mut m = Mesh::cube(10.0);
        m.faces[2].reverse();
        m.faces[5].reverse();
        let (o, turned) = orient(&m);
        assert_eq!(turned, 2);
        let t = Topology::new(&o);
        assert!(t.edges.iter().all(|e| e.is_manifold_consistent()));
        // The outside is kept: the turned faces are the original ones again, as loops.
        let c = Mesh::cube(10.0);
        for f in [2, 5] {
            let (a, b) = (&o.faces[f], &c.faces[f]);
            let k = b.iter().position(|v| *v == a[0]).unwrap();
            let rot: Vec<usize> = (0..b.len()).map(|i| b[(k + i) % b.len()]).collect();
            assert_eq!(*a, rot, "face {f}");
        }
        let (same, none) = orient(&c);
        assert!(matches!(same, Cow::Borrowed(_)) && none == 0);
    }
}
