//! Fuzzing of every parser (issue 10), as proptest so that it runs on stable in every
//! `cargo test`: the seed corpus in `tests/corpus/<parser>/` (`ok-*` must parse, `bad-*` must
//! fail with a one-line error), and random mutations of it (bit flips, deletions,
//! duplications, insertions of tokens the parser cares about) that must never panic and, when
//! they parse, must give values that hold the parser's guarantees.
//!
//! Targets: OBJ (`mesh::obj::read_obj_str`), job TOML (`job::Job::parse`), net JSON
//! (`net::Net::from_json`). The pattern notation parser (weave branch) joins the same way:
//! a `tests/corpus/pattern/` folder, a `check_pattern` function and one more case below.
//!
//! The case count is bounded for CI ([`CASES`], seconds per parser); `PROPTEST_CASES=N` runs
//! more.

use proptest::prelude::*;
use std::path::Path;

/// Mutated inputs per parser in a normal test run.
const CASES: u32 = 192;

fn corpus(kind: &str) -> Vec<(String, String)> {
    let dir = Path::new("tests/corpus").join(kind);
    let mut files: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (
                name,
                String::from_utf8_lossy(&std::fs::read(&p).unwrap()).into_owned(),
            )
        })
        .collect();
    files.sort();
    assert!(files.len() >= 3, "{kind}: a corpus of at least 3 files");
    files
}

#[derive(Debug, Clone)]
enum Mutation {
    Flip(usize, u8),
    Delete(usize, usize),
    Duplicate(usize, usize),
    Insert(usize, &'static str),
}

fn mutations(tokens: &'static [&'static str]) -> impl Strategy<Value = Vec<Mutation>> {
    let m = prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(p, b)| Mutation::Flip(p, b)),
        (any::<usize>(), 1usize..40).prop_map(|(p, n)| Mutation::Delete(p, n)),
        (any::<usize>(), 1usize..200).prop_map(|(p, n)| Mutation::Duplicate(p, n)),
        (any::<usize>(), prop::sample::select(tokens)).prop_map(|(p, t)| Mutation::Insert(p, t)),
    ];
    prop::collection::vec(m, 1..8)
}

fn apply(text: &str, ms: &[Mutation]) -> String {
    let mut b = text.as_bytes().to_vec();
    for m in ms {
        let at = |p: usize, len: usize| if len == 0 { 0 } else { p % (len + 1) };
        match *m {
            Mutation::Flip(p, x) if !b.is_empty() => {
                let i = p % b.len();
                b[i] ^= x;
            }
            Mutation::Flip(..) => {}
            Mutation::Delete(p, n) => {
                let i = at(p, b.len());
                let j = (i + n).min(b.len());
                b.drain(i..j);
            }
            Mutation::Duplicate(p, n) => {
                let i = at(p, b.len());
                let j = (i + n).min(b.len());
                let piece = b[i..j].to_vec();
                b.splice(j..j, piece);
            }
            Mutation::Insert(p, t) => {
                let i = at(p, b.len());
                b.splice(i..i, t.bytes());
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn one_line(e: &dyn std::fmt::Display) -> Result<(), TestCaseError> {
    let s = e.to_string();
    prop_assert!(!s.is_empty());
    prop_assert!(!s.contains('\n'), "multi-line error: {s}");
    Ok(())
}

/// OBJ: a mesh that was read has in-range indices, faces of 3+ vertices, finite bounded
/// coordinates.
fn check_obj(text: &str) -> Result<bool, TestCaseError> {
    use wovenfold::mesh::obj::{MAX_COORDINATE, read_obj_str};
    match read_obj_str(text) {
        Ok(m) => {
            prop_assert!(m.faces.iter().flatten().all(|&v| v < m.positions.len()));
            prop_assert!(m.faces.iter().all(|f| f.len() >= 3));
            prop_assert!(
                m.positions
                    .iter()
                    .all(|p| p.is_finite() && p.abs().max_element() <= MAX_COORDINATE)
            );
            prop_assert!(m.area().is_finite() && m.volume().is_finite());
            Ok(true)
        }
        Err(e) => one_line(&e).map(|_| false),
    }
}

/// Job: a job that parsed gives valid tile parameters and parts.
fn check_job(text: &str) -> Result<bool, TestCaseError> {
    use wovenfold::job::Job;
    match Job::parse(text) {
        Ok(j) => {
            prop_assert!(j.tile_params().is_ok());
            prop_assert!(j.parts().is_ok());
            prop_assert!(!j.sheets.enabled || j.net.enabled);
            Ok(true)
        }
        Err(e) => one_line(&e).map(|_| false),
    }
}

/// Net: a net that was read validates again, and survives a round trip unchanged.
fn check_net(text: &str) -> Result<bool, TestCaseError> {
    use wovenfold::net::{Net, validate};
    match Net::from_json(text) {
        Ok(n) => {
            prop_assert!(validate(&n).is_ok());
            let back = Net::from_json(&n.to_json());
            prop_assert_eq!(back.as_ref().ok(), Some(&n));
            Ok(true)
        }
        Err(e) => one_line(&e).map(|_| false),
    }
}

type Check = fn(&str) -> Result<bool, TestCaseError>;

#[test]
fn seed_corpus_parses_or_fails_as_named() {
    let checks: [(&str, Check); 3] = [("obj", check_obj), ("job", check_job), ("net", check_net)];
    for (kind, check) in checks {
        for (name, text) in corpus(kind) {
            let ok = check(&text).unwrap_or_else(|e| panic!("{kind}/{name}: {e}"));
            let want = name.starts_with("ok-");
            assert!(
                want || name.starts_with("bad-"),
                "{kind}/{name}: ok-* or bad-*"
            );
            assert_eq!(ok, want, "{kind}/{name}");
        }
    }
}

const OBJ_TOKENS: &[&str] = &[
    "v ",
    "f ",
    "\n",
    "\r",
    "\r\n",
    "\u{feff}",
    " -1",
    " 0",
    " 99999999999",
    " 1e400",
    " 1e13",
    " nan",
    " inf",
    "/",
    "//",
    " 1/1/1",
    "#",
    "o x\n",
    "g\n",
    "usemtl m\n",
    "\\\n",
];
const JOB_TOKENS: &[&str] = &[
    "[tile]\n",
    "[net]\n",
    "[sheets]\n",
    "[output]\n",
    "[[tile]]\n",
    "=",
    "\"",
    "'",
    "\n",
    "\r",
    "\u{feff}",
    " 1e308",
    " -1",
    " nan",
    " inf",
    " true",
    " []",
    " {}",
    "a = ",
    "size_mm = ",
    "enabled = false\n",
    "copies = 0\n",
    "smooth = 99\n",
    "#",
];
const NET_TOKENS: &[&str] = &[
    "1e400",
    "-1",
    "null",
    "[]",
    "{}",
    "\"",
    "99999",
    "1000000.0",
    "1e6",
    ",",
    "]",
    "}",
    "\"inch\"",
    "-0",
    "1e-320",
    "\u{feff}",
    "\r",
];

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(CASES),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn mutated_obj_files_never_panic(k in any::<prop::sample::Index>(), ms in mutations(OBJ_TOKENS)) {
        let c = corpus("obj");
        check_obj(&apply(&c[k.index(c.len())].1, &ms))?;
    }

    #[test]
    fn mutated_jobs_never_panic(k in any::<prop::sample::Index>(), ms in mutations(JOB_TOKENS)) {
        let c = corpus("job");
        check_job(&apply(&c[k.index(c.len())].1, &ms))?;
    }

    #[test]
    fn mutated_nets_never_panic(k in any::<prop::sample::Index>(), ms in mutations(NET_TOKENS)) {
        let c = corpus("net");
        check_net(&apply(&c[k.index(c.len())].1, &ms))?;
    }
}
