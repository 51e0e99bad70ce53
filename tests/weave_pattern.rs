//! Weave patterns: the test vectors of weave.md, notation conversions, and the hang-together
//! test against a brute-force search of liftable sets.

use proptest::prelude::*;
use wovenfold::weave::Pattern;
use wovenfold::weave::hang::{Liftable, hang_together, is_liftable};

const HANG: [&str; 18] = [
    "(2,1)", "(6,1)", "(6,2)", "(C,1)", "(C,2)", "(C,3)", "(E,1)", "(A,1)", "(1A,2)", "(10,2)",
    "(10,3)", "(80,3)", "(CC,2)", "(F0,2)", "(F0,4)", "(E8,2)", "(B0,2)", "(98,3)",
];
const FALL: [&str; 9] = [
    "(2,0)", "(E,2)", "(A,2)", "(20,2)", "(20,3)", "(80,2)", "(80,4)", "(CC,4)", "(924,3)",
];

/// By definition: some proper, non-empty set of strands has no strand outside it lying over a
/// strand inside it. Exhaustive over all subsets (small periods only).
fn falls_apart_brute(m: &[Vec<bool>]) -> bool {
    let (n, k) = (m.len(), m[0].len());
    let total = n + k;
    assert!(total <= 20);
    (1u32..(1 << total) - 1).any(|mask| {
        let set = Liftable {
            warps: (0..k).filter(|&c| mask & (1 << c) != 0).collect(),
            wefts: (0..n).filter(|&r| mask & (1 << (k + r)) != 0).collect(),
        };
        is_liftable(m, &set)
    })
}

#[test]
fn test_vectors_hang_together() {
    for s in HANG {
        let p = Pattern::parse(s).unwrap();
        let v = hang_together(&p.matrix);
        assert!(v.hangs_together, "{s}");
        assert!(v.liftable.is_none(), "{s}");
        if p.rows() + p.cols() <= 20 {
            assert!(!falls_apart_brute(&p.matrix), "{s}");
        }
    }
}

#[test]
fn test_vectors_fall_apart_with_a_true_witness() {
    for s in FALL {
        let p = Pattern::parse(s).unwrap();
        let v = hang_together(&p.matrix);
        assert!(!v.hangs_together, "{s}");
        let l = v.liftable.expect("a witness");
        assert!(is_liftable(&p.matrix, &l), "{s}: {l:?}");
        if p.rows() + p.cols() <= 20 {
            assert!(falls_apart_brute(&p.matrix), "{s}");
        }
    }
}

#[test]
fn double_plain_cloth_lifts_wefts_0_2_and_warps_0_2() {
    let p = Pattern::parse("matrix: 0010 / 1011 / 1000 / 1110").unwrap();
    // Every row and column has both states, yet it falls apart.
    for r in 0..4 {
        assert!(p.matrix[r].contains(&true) && p.matrix[r].contains(&false));
        let col: Vec<bool> = (0..4).map(|k| p.matrix[k][r]).collect();
        assert!(col.contains(&true) && col.contains(&false));
    }
    let v = hang_together(&p.matrix);
    assert!(!v.hangs_together);
    assert_eq!(
        v.liftable,
        Some(Liftable {
            warps: vec![0, 2],
            wefts: vec![0, 2]
        })
    );
    assert!(falls_apart_brute(&p.matrix));
}

#[test]
fn abc_and_hex_notations_agree() {
    for (abc, hex) in [
        ("1/1/1", "(2,1)"),
        ("2/1/1", "(6,1)"),
        ("2/2/1", "(C,1)"),
        ("3/1/1", "(E,1)"),
    ] {
        let a = Pattern::parse(abc).unwrap();
        let h = Pattern::parse(hex).unwrap();
        assert_eq!(a.matrix, h.matrix, "{abc} {hex}");
        assert!(a.notations().contains(&hex.to_string()), "{abc}");
        assert!(h.notations().contains(&abc.to_string()), "{hex}");
    }
    assert_eq!(
        Pattern::parse("plain").unwrap().matrix,
        Pattern::parse("(2,1)").unwrap().matrix
    );
    assert_eq!(
        Pattern::parse("satin-5").unwrap().matrix,
        Pattern::parse("(10,2)").unwrap().matrix
    );
    assert_eq!(
        Pattern::parse("satin-8").unwrap().matrix,
        Pattern::parse("(80,3)").unwrap().matrix
    );
    // The paper's example: 26 decimal = 11010 = (1A, s).
    let p = Pattern::parse("(1a, 2)").unwrap();
    assert_eq!(
        p.matrix[0],
        vec![true, true, false, true, false],
        "MSB first"
    );
    // Row r is row 0 shifted right by s r.
    assert_eq!(p.matrix[1], vec![true, false, true, true, false]);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    /// a/b/c = (N16, s) with N = (2^a - 1) 2^b.
    #[test]
    fn abc_is_hex(a in 1usize..8, b in 1usize..8, c in 0usize..16) {
        let c = c % (a + b);
        let n = ((1u64 << a) - 1) << b;
        let abc = Pattern::parse(&format!("{a}/{b}/{c}")).unwrap();
        let hex = Pattern::parse(&format!("({n:X},{c})")).unwrap();
        prop_assert_eq!(abc.matrix, hex.matrix);
    }

    /// The digraph test agrees with the definition on random small matrices, and every
    /// witness is liftable.
    #[test]
    fn hang_test_matches_brute_force(bits in prop::collection::vec(any::<bool>(), 1..36), cols in 1usize..7) {
        let rows = (bits.len() / cols).clamp(1, 6);
        let m: Vec<Vec<bool>> = (0..rows)
            .map(|r| (0..cols).map(|c| bits[(r * cols + c) % bits.len()]).collect())
            .collect();
        let v = hang_together(&m);
        prop_assert_eq!(v.hangs_together, !falls_apart_brute(&m));
        if let Some(l) = &v.liftable {
            prop_assert!(is_liftable(&m, l));
        }
    }

    /// gcd(n, s) = 1 with a non-constant row is enough to hang together.
    #[test]
    fn coprime_shift_hangs_together(mid in prop::collection::vec(any::<bool>(), 0..10), s in 1usize..12) {
        let mut row = vec![true];
        row.extend(mid);
        row.push(false);
        let n = row.len();
        let s = s % n;
        prop_assume!(gcd(n, s) == 1);
        let text: String = row.iter().map(|&b| if b { '1' } else { '0' }).collect();
        let m: Vec<String> = (0..n)
            .map(|r| (0..n).map(|c| text.as_bytes()[(c + n * n - s * r) % n] as char).collect())
            .collect();
        let p = Pattern::parse(&format!("matrix:{}", m.join("/"))).unwrap();
        prop_assert!(hang_together(&p.matrix).hangs_together);
    }
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 { a } else { gcd(b, a % b) }
}
