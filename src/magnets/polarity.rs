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
//! [`Rule::PairNoSwap`] and [`Rule::Single`] exist for the counter-examples (they fail).

use super::site::FaceSite;

/// A polarity rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// The pair rule with swapped poles on the opposite face (fabrication.md).
    Pair,
    /// The pair rule with the same pattern on both faces (fails on twills).
    PairNoSwap,
    /// One magnet at the centre of each face, N out on role +1 faces (fails on plain).
    Single,
}

impl Rule {
    /// The pockets of a site: (offset along `t` in units of `d`, N outward?).
    pub fn pockets(self, site: &FaceSite) -> Vec<(f64, bool)> {
        let rho = site.role as i32;
        match self {
            Rule::Pair => vec![(1.0, rho == 1), (-1.0, rho == -1)],
            Rule::PairNoSwap => vec![(1.0, true), (-1.0, false)],
            Rule::Single => vec![(0.0, rho == 1)],
        }
    }

    /// Name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Rule::Pair => "pair, swapped on the opposite face",
            Rule::PairNoSwap => "pair, same on both faces",
            Rule::Single => "one per face",
        }
    }
}
