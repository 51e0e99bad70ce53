//! The hang-together test of weave.md: a design is a fabric only if no proper set of strands
//! can be lifted off.
//!
//! On one period, the *lies-over digraph* has a vertex per warp and per weft and an arc
//! warp c -> weft r when `F[r][c]` (the warp lies over the weft), weft r -> warp c otherwise.
//! The design hangs together iff the digraph is strongly connected. When it is not, a
//! strongly connected component that no arc enters (a *source* component: no strand outside it
//! lies over any strand in it) can be lifted off the top; it is the witness. Of several source
//! components the one holding the lowest-numbered strand (warps before wefts) is reported.

use petgraph::algo::tarjan_scc;
use petgraph::graph::{DiGraph, NodeIndex};
use serde::Serialize;

/// A set of strands (of one period) that can be lifted off the rest.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Liftable {
    /// Warp (column) indices, ascending.
    pub warps: Vec<usize>,
    /// Weft (row) indices, ascending.
    pub wefts: Vec<usize>,
}

/// The verdict of the hang-together test.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Verdict {
    /// True when the lies-over digraph is strongly connected.
    pub hangs_together: bool,
    /// When it falls apart: a liftable set (a source component of the digraph).
    pub liftable: Option<Liftable>,
}

/// Runs the test on a period matrix (`matrix[r][c]`, true = warp over; rows of equal length).
pub fn hang_together(matrix: &[Vec<bool>]) -> Verdict {
    let n = matrix.len();
    let m = matrix.first().map_or(0, Vec::len);
    // Vertices 0..m are warps, m..m+n are wefts.
    let mut g: DiGraph<(), ()> = DiGraph::with_capacity(n + m, n * m);
    for _ in 0..n + m {
        g.add_node(());
    }
    for (r, row) in matrix.iter().enumerate() {
        for (c, &over) in row.iter().enumerate() {
            let (w, f) = (NodeIndex::new(c), NodeIndex::new(m + r));
            if over {
                g.add_edge(w, f, ());
            } else {
                g.add_edge(f, w, ());
            }
        }
    }
    let comps = tarjan_scc(&g);
    if comps.len() <= 1 {
        return Verdict {
            hangs_together: true,
            liftable: None,
        };
    }
    let mut comp_of = vec![0usize; n + m];
    for (k, c) in comps.iter().enumerate() {
        for v in c {
            comp_of[v.index()] = k;
        }
    }
    let mut entered = vec![false; comps.len()];
    for e in g.raw_edges() {
        let (a, b) = (comp_of[e.source().index()], comp_of[e.target().index()]);
        if a != b {
            entered[b] = true;
        }
    }
    let source = (0..n + m)
        .map(|v| comp_of[v])
        .find(|&k| !entered[k])
        .expect("a finite digraph's condensation has a source");
    let mut warps: Vec<usize> = Vec::new();
    let mut wefts: Vec<usize> = Vec::new();
    for v in &comps[source] {
        let i = v.index();
        if i < m {
            warps.push(i);
        } else {
            wefts.push(i - m);
        }
    }
    warps.sort_unstable();
    wefts.sort_unstable();
    Verdict {
        hangs_together: false,
        liftable: Some(Liftable { warps, wefts }),
    }
}

/// True when `set` is liftable in `matrix`: no strand outside it lies over a strand in it.
/// An independent check of a witness, by definition.
pub fn is_liftable(matrix: &[Vec<bool>], set: &Liftable) -> bool {
    let n = matrix.len();
    let m = matrix.first().map_or(0, Vec::len);
    let proper = !(set.warps.is_empty() && set.wefts.is_empty())
        && set.warps.len() + set.wefts.len() < n + m;
    let warp_in = |c: usize| set.warps.contains(&c);
    let weft_in = |r: usize| set.wefts.contains(&r);
    proper
        && (0..n).all(|r| {
            (0..m).all(|c| match (warp_in(c), weft_in(r)) {
                // An outside warp over an inside weft, or an outside weft over an inside warp.
                (false, true) => !matrix[r][c],
                (true, false) => matrix[r][c],
                _ => true,
            })
        })
}
