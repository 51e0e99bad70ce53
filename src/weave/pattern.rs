//! Weave patterns: the period matrix of a 2-way 2-fold fabric and every notation users write
//! for it (weave.md).
//!
//! A [`Pattern`] is a doubly periodic 0/1 matrix `F[r][c]`: `r` indexes wefts (rows, along y,
//! row 0 the lowest y), `c` indexes warps (columns, along x); `true` = the warp lies over the
//! weft. Accepted specs:
//! - a name: `plain`, `twill-A/B` (A up, B down, shift 1: `twill-2/1`, `twill-2/2`,
//!   `twill-3/1`, ...), `satin-N` (N = 5, 7, 8, 9, ...: one up, N - 1 down, the smallest shift
//!   2 <= s <= N - 2 coprime to N, so `satin-5` is (10,2) and `satin-8` is (80,3)), `basket-K`
//!   (K x K blocks of plain; `basket-1` is plain);
//! - `a/b/c`: a ones then b zeros, shift c (`2/2/1`);
//! - `(N16,s)`: the row is the binary expansion of the hexadecimal N, most significant bit
//!   first (leading bit 1, last bit 0), shift s in `0..n` (`(C,2)`, `( 1a , 2 )`);
//! - `matrix:ROW/ROW/...`: rows of 0/1, the first written row is row 0.
//!
//! Whitespace is ignored everywhere; names and hex digits are case-insensitive. The genus-1
//! forms expand as `F[r][c] = p[(c - s r) mod n]` (row r is row 0 shifted right by s r) into an
//! n x n matrix.

use serde::Serialize;
use std::fmt::Write as _;

/// Largest accepted period (rows or columns, and bits of an `(N16,s)` row).
pub const MAX_PERIOD: usize = 256;

/// Why a pattern spec was refused. The message is one line naming the value and what is
/// allowed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("pattern = {spec:?}: {problem}; allowed {allowed}")]
pub struct PatternError {
    /// The spec as written.
    pub spec: String,
    /// What is wrong with it.
    pub problem: String,
    /// What would be accepted.
    pub allowed: String,
}

const FORMS: &str = "a name (plain, twill-2/1, twill-2/2, twill-3/1, satin-5, satin-8, \
                     basket-2), a/b/c (2/2/1), (N16,s) ((C,2)) or matrix:ROW/ROW (matrix:10/01)";

fn err(spec: &str, problem: impl Into<String>, allowed: impl Into<String>) -> PatternError {
    PatternError {
        spec: shown(spec),
        problem: problem.into(),
        allowed: allowed.into(),
    }
}

/// Shortens arbitrary input for an error message.
fn shown(s: &str) -> String {
    const MAX: usize = 60;
    if s.chars().count() <= MAX {
        s.to_owned()
    } else {
        s.chars().take(MAX).collect::<String>() + "..."
    }
}

/// A 2-way 2-fold weave design: its spec and its period matrix.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Pattern {
    /// The spec as the user wrote it (trimmed).
    pub spec: String,
    /// The period matrix as expanded: `matrix[r][c]`, true = warp c over weft r.
    pub matrix: Vec<Vec<bool>>,
}

/// A genus-1 description of a matrix: row pattern `p` and shift `s` (`0 <= s < p.len()`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Genus1 {
    /// The row pattern (row 0).
    pub row: Vec<bool>,
    /// The shift: row r is row 0 shifted right by s r.
    pub shift: usize,
}

impl Genus1 {
    /// The n x n period matrix `F[r][c] = p[(c - s r) mod n]`.
    pub fn matrix(&self) -> Vec<Vec<bool>> {
        let n = self.row.len();
        (0..n)
            .map(|r| {
                (0..n)
                    .map(|c| self.row[(c + n * n - (self.shift * r) % n) % n])
                    .collect()
            })
            .collect()
    }

    /// `(N16,s)` when the row starts with 1 and ends with 0.
    pub fn hex(&self) -> Option<String> {
        let n = self.row.len();
        if !self.row[0] || self.row[n - 1] {
            return None;
        }
        let mut bits: Vec<bool> = vec![false; (4 - n % 4) % 4];
        bits.extend_from_slice(&self.row);
        let hex: String = bits
            .chunks(4)
            .map(|q| {
                let v = q.iter().fold(0u32, |a, &b| 2 * a + b as u32);
                char::from_digit(v, 16)
                    .expect("a nibble")
                    .to_ascii_uppercase()
            })
            .collect();
        Some(format!("({hex},{})", self.shift))
    }

    /// `a/b/c` when the row is a ones then b zeros (a, b >= 1).
    pub fn abc(&self) -> Option<String> {
        let a = self.row.iter().take_while(|&&x| x).count();
        let b = self.row.len() - a;
        (a >= 1 && b >= 1 && self.row[a..].iter().all(|&x| !x))
            .then(|| format!("{a}/{b}/{}", self.shift))
    }
}

impl Pattern {
    /// Parses a spec in any accepted form (see the module documentation).
    pub fn parse(spec: &str) -> Result<Pattern, PatternError> {
        let spec = spec.trim();
        let compact: String = spec.chars().filter(|c| !c.is_whitespace()).collect();
        if compact.is_empty() {
            return Err(err(spec, "the pattern is empty", FORMS));
        }
        let lower = compact.to_ascii_lowercase();
        let matrix = if let Some(rows) = lower.strip_prefix("matrix:") {
            parse_matrix(spec, rows)?
        } else if compact.starts_with('(') {
            parse_hex(spec, &compact)?.matrix()
        } else if compact.starts_with(|c: char| c.is_ascii_digit()) {
            parse_abc(spec, &compact)?.matrix()
        } else {
            parse_name(spec, &lower)?
        };
        Ok(Pattern {
            spec: spec.to_owned(),
            matrix,
        })
    }

    /// A pattern from a matrix (rows of equal, non-zero length, at most [`MAX_PERIOD`]).
    pub fn from_matrix(matrix: Vec<Vec<bool>>) -> Result<Pattern, PatternError> {
        Pattern::parse(&format!("matrix:{}", rows_text(&matrix)))
    }

    /// Number of rows (wefts) of the matrix.
    pub fn rows(&self) -> usize {
        self.matrix.len()
    }

    /// Number of columns (warps) of the matrix.
    pub fn cols(&self) -> usize {
        self.matrix[0].len()
    }

    /// The state of cell (row, col) of any grid: `matrix[row mod n][col mod m]`.
    pub fn warp_over(&self, row: usize, col: usize) -> bool {
        self.matrix[row % self.rows()][col % self.cols()]
    }

    /// The smallest (row period, column period): the matrix repeats after that many rows and
    /// columns (each divides the matrix's size).
    pub fn period(&self) -> (usize, usize) {
        let (n, m) = (self.rows(), self.cols());
        let pr = (1..=n)
            .find(|&p| n.is_multiple_of(p) && (0..n).all(|r| self.matrix[r] == self.matrix[r % p]))
            .unwrap_or(n);
        let pc = (1..=m)
            .find(|&p| {
                m.is_multiple_of(p)
                    && self
                        .matrix
                        .iter()
                        .all(|row| (0..m).all(|c| row[c] == row[c % p]))
            })
            .unwrap_or(m);
        (pr, pc)
    }

    /// The matrix cut to its smallest period.
    pub fn reduced(&self) -> Vec<Vec<bool>> {
        let (pr, pc) = self.period();
        self.matrix[..pr].iter().map(|r| r[..pc].to_vec()).collect()
    }

    /// The genus-1 form of the smallest period, if the design is in that family.
    pub fn genus1(&self) -> Option<Genus1> {
        let f = self.reduced();
        let n = f[0].len();
        let rot = |s: usize| -> Vec<bool> { (0..n).map(|c| f[0][(c + n - s % n) % n]).collect() };
        let shift = (0..n).find(|&s| rot(s) == *f.get(1).unwrap_or(&f[0]))?;
        let ok = (0..f.len()).all(|r| rot(shift * r) == f[r]) && rot(shift * f.len()) == f[0];
        ok.then(|| Genus1 {
            row: f[0].clone(),
            shift,
        })
    }

    /// Every notation that describes this exact matrix (up to repeating the period): the
    /// names, `a/b/c`, `(N16,s)` and `matrix:` of the smallest period, most specific first.
    pub fn notations(&self) -> Vec<String> {
        let reduced = self.reduced();
        let mut out: Vec<String> = Vec::new();
        let (pr, pc) = (reduced.len(), reduced[0].len());
        let mut names: Vec<String> = vec!["plain".into()];
        let n = pr.max(pc);
        if n >= 3 {
            names.extend((1..n).map(|a| format!("twill-{a}/{}", n - a)));
        }
        names.push(format!("satin-{n}"));
        if n.is_multiple_of(2) && n >= 4 {
            names.push(format!("basket-{}", n / 2));
        }
        for name in names {
            if let Ok(p) = Pattern::parse(&name)
                && p.reduced() == reduced
                && !out.contains(&name)
            {
                out.push(name);
            }
        }
        if let Some(g) = self.genus1() {
            out.extend(g.abc());
            out.extend(g.hex());
        }
        out.push(format!("matrix:{}", rows_text(&reduced)));
        out
    }

    /// A text picture of the period seen from above (y up: the last row on top): `|` where
    /// the warp is over, `-` where the weft is over.
    pub fn picture(&self) -> String {
        let (n, m) = (self.rows(), self.cols());
        let w = (n - 1).to_string().len();
        let mut s = String::new();
        for r in (0..n).rev() {
            let _ = write!(s, "row {r:>w$} ");
            for c in 0..m {
                s.push(' ');
                s.push(if self.matrix[r][c] { '|' } else { '-' });
            }
            s.push('\n');
        }
        let _ = writeln!(
            s,
            "{:w$}      columns 0..{} left to right (warps run up the page, along y)",
            "",
            m - 1
        );
        s.push_str("| = warp over, - = weft over\n");
        s
    }
}

/// Rows as `0010/1011`.
pub fn rows_text(m: &[Vec<bool>]) -> String {
    m.iter()
        .map(|r| {
            r.iter()
                .map(|&b| if b { '1' } else { '0' })
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("/")
}

fn parse_matrix(spec: &str, rows: &str) -> Result<Vec<Vec<bool>>, PatternError> {
    const ALLOWED: &str = "matrix:ROW/ROW/... with rows of 0 and 1 of equal length \
                           (at most 256 rows and columns)";
    if rows.is_empty() {
        return Err(err(spec, "the matrix has no rows", ALLOWED));
    }
    let mut out: Vec<Vec<bool>> = Vec::new();
    for (r, row) in rows.split('/').enumerate() {
        if row.is_empty() {
            return Err(err(spec, format!("row {r} is empty"), ALLOWED));
        }
        if let Some(ch) = row.chars().find(|&c| c != '0' && c != '1') {
            return Err(err(
                spec,
                format!("row {r} has the character {ch:?}"),
                ALLOWED,
            ));
        }
        let bits: Vec<bool> = row.chars().map(|c| c == '1').collect();
        if let Some(first) = out.first()
            && first.len() != bits.len()
        {
            return Err(err(
                spec,
                format!(
                    "row {r} has {} columns but row 0 has {} (ragged)",
                    bits.len(),
                    first.len()
                ),
                ALLOWED,
            ));
        }
        if bits.len() > MAX_PERIOD || r >= MAX_PERIOD {
            return Err(err(spec, "the matrix is larger than 256", ALLOWED));
        }
        out.push(bits);
    }
    Ok(out)
}

fn parse_hex(spec: &str, s: &str) -> Result<Genus1, PatternError> {
    const ALLOWED: &str = "(N16,s): N hexadecimal with leading bit 1 and last bit 0 \
                           (at most 256 bits), s a shift 0 <= s < n (e.g. (C,2))";
    let inner = s
        .strip_prefix('(')
        .and_then(|t| t.strip_suffix(')'))
        .ok_or_else(|| err(spec, "missing parenthesis", ALLOWED))?;
    let (hex, shift) = inner
        .split_once(',')
        .ok_or_else(|| err(spec, "expected two values separated by a comma", ALLOWED))?;
    if hex.is_empty() {
        return Err(err(spec, "N is empty", ALLOWED));
    }
    if let Some(ch) = hex.chars().find(|c| !c.is_ascii_hexdigit()) {
        return Err(err(
            spec,
            format!("N = {hex} has the non-hexadecimal digit {ch:?}"),
            ALLOWED,
        ));
    }
    if hex.starts_with('0') {
        return Err(err(
            spec,
            format!("N = {hex} has a leading 0 (the leading bit must be 1: it fixes n)"),
            ALLOWED,
        ));
    }
    if hex.len() * 4 > MAX_PERIOD + 3 {
        return Err(err(spec, format!("N = {hex} is too long"), ALLOWED));
    }
    let mut row: Vec<bool> = Vec::with_capacity(hex.len() * 4);
    for ch in hex.chars() {
        let v = ch.to_digit(16).expect("checked hex digit");
        row.extend((0..4).rev().map(|k| (v >> k) & 1 == 1));
    }
    let first_one = row.iter().position(|&b| b).expect("leading digit is not 0");
    row.drain(..first_one);
    if row.len() > MAX_PERIOD {
        return Err(err(
            spec,
            format!("N = {hex} has more than 256 bits"),
            ALLOWED,
        ));
    }
    if *row.last().expect("non-empty") {
        return Err(err(
            spec,
            format!("N = {hex} is odd (its last bit must be 0, so that the row has both states)"),
            ALLOWED,
        ));
    }
    let n = row.len();
    let shift = parse_uint(shift).filter(|&s| s < n).ok_or_else(|| {
        err(
            spec,
            format!("shift s = {shift} is out of range for n = {n}"),
            format!("0 <= s <= {}", n - 1),
        )
    })?;
    Ok(Genus1 { row, shift })
}

fn parse_uint(s: &str) -> Option<usize> {
    if s.is_empty() || s.len() > 6 || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    s.parse().ok()
}

fn parse_abc(spec: &str, s: &str) -> Result<Genus1, PatternError> {
    const ALLOWED: &str = "a/b/c with a >= 1 ones, b >= 1 zeros, a + b <= 256 and shift \
                           0 <= c < a + b (e.g. 2/2/1)";
    let parts: Vec<&str> = s.split('/').collect();
    if parts.len() != 3 {
        return Err(err(
            spec,
            format!("expected three numbers a/b/c, found {}", parts.len()),
            ALLOWED,
        ));
    }
    let num = |i: usize, what: &str| {
        parse_uint(parts[i]).ok_or_else(|| {
            err(
                spec,
                format!("{what} = {} is not a whole number", parts[i]),
                ALLOWED,
            )
        })
    };
    let (a, b, c) = (num(0, "a")?, num(1, "b")?, num(2, "c")?);
    if a == 0 || b == 0 {
        return Err(err(
            spec,
            format!("a = {a}, b = {b}: a row needs at least one of each state"),
            ALLOWED,
        ));
    }
    if a + b > MAX_PERIOD {
        return Err(err(spec, format!("a + b = {} is too long", a + b), ALLOWED));
    }
    if c >= a + b {
        return Err(err(
            spec,
            format!("shift c = {c} is out of range for n = {}", a + b),
            format!("0 <= c <= {}", a + b - 1),
        ));
    }
    let mut row = vec![true; a];
    row.extend(std::iter::repeat_n(false, b));
    Ok(Genus1 { row, shift: c })
}

/// The smallest satin shift for n ends: 2 <= s <= n - 2 with gcd(n, s) = 1.
pub fn satin_shift(n: usize) -> Option<usize> {
    (2..n.saturating_sub(1)).find(|&s| gcd(n, s) == 1)
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 { a } else { gcd(b, a % b) }
}

fn parse_name(spec: &str, lower: &str) -> Result<Vec<Vec<bool>>, PatternError> {
    let number = |rest: &str, what: &str, allowed: &str| {
        parse_uint(rest).ok_or_else(|| {
            err(
                spec,
                format!("{what} = {rest} is not a whole number"),
                allowed,
            )
        })
    };
    if lower == "plain" {
        return Ok(vec![vec![true, false], vec![false, true]]);
    }
    if let Some(rest) = lower.strip_prefix("twill-") {
        const ALLOWED: &str = "twill-A/B with A, B >= 1 and A + B <= 256 (twill-2/1, twill-2/2)";
        let (a, b) = rest
            .split_once('/')
            .ok_or_else(|| err(spec, "expected twill-A/B", ALLOWED))?;
        let (a, b) = (number(a, "A", ALLOWED)?, number(b, "B", ALLOWED)?);
        return parse_abc(spec, &format!("{a}/{b}/1"))
            .map(|g| g.matrix())
            .map_err(|e| err(spec, e.problem, ALLOWED));
    }
    if let Some(rest) = lower.strip_prefix("satin-") {
        const ALLOWED: &str = "satin-N with N = 5 or N >= 7, N <= 256 (there is no regular \
                               4-end or 6-end satin)";
        let n = number(rest, "N", ALLOWED)?;
        let s = satin_shift(n)
            .filter(|_| n <= MAX_PERIOD)
            .ok_or_else(|| err(spec, format!("there is no regular {n}-end satin"), ALLOWED))?;
        let mut row = vec![false; n];
        row[0] = true;
        return Ok(Genus1 { row, shift: s }.matrix());
    }
    if let Some(rest) = lower.strip_prefix("basket-") {
        const ALLOWED: &str = "basket-K with 1 <= K <= 128 (K x K blocks of plain)";
        let k = number(rest, "K", ALLOWED)?;
        if k == 0 || 2 * k > MAX_PERIOD {
            return Err(err(spec, format!("K = {k} is out of range"), ALLOWED));
        }
        return Ok((0..2 * k)
            .map(|r| {
                (0..2 * k)
                    .map(|c| (r / k + c / k).is_multiple_of(2))
                    .collect()
            })
            .collect());
    }
    Err(err(spec, "not a known pattern", FORMS))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(rows: &str) -> Vec<Vec<bool>> {
        rows.split('/')
            .map(|r| r.chars().map(|c| c == '1').collect())
            .collect()
    }

    #[test]
    fn genus1_expansion_has_the_documented_sign() {
        // (C,1): row 0 = 1100, row r = row 0 shifted right by r.
        let p = Pattern::parse("(C,1)").unwrap();
        assert_eq!(p.matrix, m("1100/0110/0011/1001"));
        let p = Pattern::parse("2/1/1").unwrap();
        assert_eq!(p.matrix, m("110/011/101"));
    }

    #[test]
    fn names_expand() {
        assert_eq!(Pattern::parse("plain").unwrap().matrix, m("10/01"));
        assert_eq!(
            Pattern::parse("satin-5").unwrap().matrix,
            Pattern::parse("(10,2)").unwrap().matrix
        );
        assert_eq!(
            Pattern::parse("satin-8").unwrap().matrix,
            Pattern::parse("(80,3)").unwrap().matrix
        );
        assert_eq!(
            Pattern::parse("basket-2").unwrap().matrix,
            m("1100/1100/0011/0011")
        );
        assert_eq!(
            Pattern::parse("twill-2/2").unwrap().matrix,
            Pattern::parse("(C,1)").unwrap().matrix
        );
        assert!(Pattern::parse("satin-6").is_err());
        assert!(Pattern::parse("satin-4").is_err());
    }

    #[test]
    fn notations_round_trip() {
        let p = Pattern::parse("( c , 1 )").unwrap();
        let n = p.notations();
        assert_eq!(
            n,
            vec!["twill-2/2", "2/2/1", "(C,1)", "matrix:1100/0110/0011/1001"]
        );
        for s in &n {
            assert_eq!(Pattern::parse(s).unwrap().reduced(), p.reduced(), "{s}");
        }
        let p = Pattern::parse("(1A,2)").unwrap();
        assert_eq!(p.genus1().unwrap().hex().unwrap(), "(1A,2)");
        assert!(p.genus1().unwrap().abc().is_none());
    }

    #[test]
    fn period_is_reduced() {
        let p = Pattern::parse("(CC,2)").unwrap();
        assert_eq!(p.period(), (2, 4));
        assert!(p.notations().contains(&"(C,2)".to_string()));
    }

    #[test]
    fn bad_specs_name_the_problem() {
        for (s, needle) in [
            ("(D,1)", "odd"),
            ("(0C,1)", "leading 0"),
            ("(C,4)", "0 <= s <= 3"),
            ("(C,-1)", "shift"),
            ("(G,1)", "non-hexadecimal"),
            ("matrix:01/1", "ragged"),
            ("matrix:0a/10", "'a'"),
            ("matrix:", "no rows"),
            ("2/0/1", "at least one"),
            ("2/2/4", "0 <= c <= 3"),
            ("weave", "not a known"),
            ("", "empty"),
        ] {
            let e = Pattern::parse(s).unwrap_err().to_string();
            assert!(e.contains(needle), "{s}: {e}");
            assert!(!e.contains('\n'), "{s}: {e}");
        }
    }
}

#[cfg(test)]
mod fuzz {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 1024, failure_persistence: None, ..ProptestConfig::default() })]

        /// Arbitrary text never panics; errors are one line.
        #[test]
        fn arbitrary_text_never_panics(s in "\\PC{0,40}") {
            if let Err(e) = Pattern::parse(&s) {
                prop_assert!(!e.to_string().contains('\n'));
            }
        }

        /// Spec-like text never panics, and every accepted spec has a rectangular matrix.
        #[test]
        fn spec_like_text(s in "(\\( ?[0-9a-fA-F]{0,4} ?, ?-?[0-9]{0,3} ?\\)?|[0-9]{0,3}/[0-9]{0,3}/[0-9]{0,3}|matrix:[01/ ]{0,20}|(twill|satin|basket)-[0-9/]{0,5})") {
            match Pattern::parse(&s) {
                Ok(p) => {
                    prop_assert!(p.rows() >= 1 && p.cols() >= 1);
                    prop_assert!(p.matrix.iter().all(|r| r.len() == p.cols()));
                    for n in p.notations() {
                        let q = Pattern::parse(&n).unwrap();
                        prop_assert_eq!(q.reduced(), p.reduced());
                    }
                }
                Err(e) => prop_assert!(!e.to_string().contains('\n')),
            }
        }

        /// Genus-1 expansion: every row is row 0 shifted right by s r.
        #[test]
        fn genus1_rows_are_shifted(bits in prop::collection::vec(any::<bool>(), 1..12), s in 0usize..12) {
            let mut row = bits;
            row.insert(0, true);
            row.push(false);
            let n = row.len();
            let g = Genus1 { row: row.clone(), shift: s % n };
            let f = g.matrix();
            for r in 0..n {
                for c in 0..n {
                    prop_assert_eq!(f[r][c], row[(c + n * n - (s % n) * r) % n]);
                }
            }
            let spec = g.hex().unwrap();
            prop_assert_eq!(Pattern::parse(&spec).unwrap().matrix, f);
        }
    }
}
