//! Polarity rules: which pole of each pocket faces out.
//!
//! A magnet's moment points from its S pole to its N pole. Two magnets that face each other
//! across a contact attract when their moments point the same way (N against S).
//!
//! [`Rule::Pair`] is the rule of fabrication.md: on every connecting face a pair on the
//! thickness axis at `t = +d` and `t = -d`, opposite poles; the face with role +1 (the "+y"
//! face of the planar tile) shows N at `+d` and S at `-d`, the face with role -1 carries the
//! same pattern with the poles swapped (S at `+d`, N at `-d`). In formula: the pocket at
//! `s d` (s = +-1) of a face of role `rho` shows N outward when `rho s = +1`.
//!
//! Why it always attracts: at a contact the first tile's face (role `rho_a`, its `+t` at
//! `flip_a` in the world) meets the second's (`rho_b`, `flip_b`) and the magnets at world
//! `+d` attract iff `rho_a flip_a = -rho_b flip_b`. A proper motion that flips the thickness
//! axis of a tile (over/under change) also swaps its +y and -y faces, so along a thread
//! `rho flip` of the forward face is the same on every tile and that of the backward face is
//! its negative. This argument depends on the layout's transforms, so it is not trusted:
//! [`super::verify`] enumerates every touching pair of every layout.
//!
//! [`Rule::Solved`] is the pair rule made independent of how the layout chose its
//! transforms: a cylinder places some tiles by a half-turn about the radial axis (a symmetry of
//! the bare tile), which swaps a type's +y and -y faces without flipping its thickness axis,
//! and the fixed pattern then repels there. The solved rule keeps the pair and its opposite
//! poles, and solves which pocket of each type face shows N as a parity system over Z2 (one
//! unknown per pocket; each touching pair of a contact says "the two differ", each pair of
//! pockets on one face says "the two differ"), by union-find with parities. Each independent
//! part of the system is fixed by the fabrication.md pattern at its first pocket, so wherever
//! that pattern works (planar slabs) the solution is exactly the fabrication.md rule. An odd
//! cycle (no pattern can work) is an error naming the contact.
//!
//! [`Rule::PairNoSwap`] and [`Rule::Single`] exist for the counter-examples (they fail).

use super::site::{FaceSite, Side};

/// A polarity rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// The pair rule with the pole pattern solved for the layout's contacts (the default).
    Solved,
    /// The pair rule with swapped poles on the opposite face (fabrication.md).
    Pair,
    /// The pair rule with the same pattern on both faces (fails on twills).
    PairNoSwap,
    /// One magnet at the centre of each face, N out on role +1 faces (fails on plain).
    Single,
}

impl Rule {
    /// The pockets of a site: (offset along `t` in units of `d`, N outward?); `solved` is the
    /// site's solution for [`Rule::Solved`] (N out at +d, at -d).
    pub fn pockets(self, site: &FaceSite, solved: Option<[bool; 2]>) -> Vec<(f64, bool)> {
        let rho = site.role as i32;
        match self {
            Rule::Solved => {
                let [p, m] = solved.expect("a solution for the solved rule");
                vec![(1.0, p), (-1.0, m)]
            }
            Rule::Pair => vec![(1.0, rho == 1), (-1.0, rho == -1)],
            Rule::PairNoSwap => vec![(1.0, true), (-1.0, false)],
            Rule::Single => vec![(0.0, rho == 1)],
        }
    }

    /// Name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Rule::Solved => {
                "pair, opposite poles, pattern solved per face (fabrication.md on slabs)"
            }
            Rule::Pair => "pair, swapped on the opposite face",
            Rule::PairNoSwap => "pair, same on both faces",
            Rule::Single => "one per face",
        }
    }
}

/// The fabrication.md pattern: N out at `slot` (0: +d, 1: -d) of a face of role `rho`.
fn formula(site: &FaceSite, slot: usize) -> bool {
    let s = if slot == 0 { 1 } else { -1 };
    site.role as i32 * s == 1
}

struct Parity {
    parent: Vec<usize>,
    parity: Vec<bool>,
}

impl Parity {
    fn find(&mut self, u: usize) -> (usize, bool) {
        let mut path = Vec::new();
        let mut r = u;
        while self.parent[r] != r {
            path.push(r);
            r = self.parent[r];
        }
        // Compress: parity of each node on the path to the root.
        let mut acc = false;
        for &v in path.iter().rev() {
            acc ^= self.parity[v];
            self.parity[v] = acc;
            self.parent[v] = r;
        }
        (
            r,
            if path.is_empty() {
                false
            } else {
                self.parity[u]
            },
        )
    }

    /// Requires x_u ^ x_v == p; false on a contradiction.
    fn unite(&mut self, u: usize, v: usize, p: bool) -> bool {
        let (ru, pu) = self.find(u);
        let (rv, pv) = self.find(v);
        if ru == rv {
            return pu ^ pv == p;
        }
        self.parent[ru] = rv;
        self.parity[ru] = pu ^ pv ^ p;
        true
    }
}

/// Solves the pole pattern of every site (N out at +d, at -d) so that every touching pair of
/// every contact attracts; `Err(k)` names the first contact that closes an odd cycle.
pub fn solve(sites: &[FaceSite], sides: &[[Side; 2]]) -> Result<Vec<[bool; 2]>, usize> {
    solve_with(sites, sides, true).or_else(|_| solve_with(sites, sides, false))
}

/// [`solve`], with or without the "opposite poles on one face" equations.
fn solve_with(
    sites: &[FaceSite],
    sides: &[[Side; 2]],
    opposite: bool,
) -> Result<Vec<[bool; 2]>, usize> {
    let n = 2 * sites.len();
    let mut uf = Parity {
        parent: (0..n).collect(),
        parity: vec![false; n],
    };
    if opposite {
        for s in 0..sites.len() {
            uf.unite(2 * s, 2 * s + 1, true);
        }
    }
    for (k, [a, b]) in sides.iter().enumerate() {
        // The pocket of each side at the world's +d, then at -d.
        let slot = |side: &Side, plus: bool| 2 * side.site + usize::from((side.flip == 1) != plus);
        for plus in [true, false] {
            if !uf.unite(slot(a, plus), slot(b, plus), true) {
                return Err(k);
            }
        }
    }
    let mut root_value: Vec<Option<bool>> = vec![None; n];
    let mut out = vec![[false; 2]; sites.len()];
    for u in 0..n {
        let (r, p) = uf.find(u);
        let v = *root_value[r].get_or_insert(formula(&sites[u / 2], u % 2) ^ p);
        out[u / 2][u % 2] = v ^ p;
    }
    Ok(out)
}
