//! Running the `wovenfold` binary from the hardening tests: every run ends within a generous
//! bound ([`TIMEOUT`]) or the test fails (the process is killed), and its standard output and
//! error can be captured, a closed pipe, `/dev/full` or nothing.
#![allow(dead_code)]

use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest any single run may take: generous (CI machines are slow and shared); a run past it
/// is a hang, not a slow run.
pub const TIMEOUT: Duration = Duration::from_secs(180);

/// Where a standard stream goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sink {
    /// Captured into [`Run`].
    Capture,
    /// A pipe whose read end is already closed (EPIPE on the first write).
    Closed,
    /// `/dev/full` (ENOSPC on the first flush).
    Full,
    /// `/dev/null`.
    Null,
}

/// What a run did.
#[derive(Debug)]
pub struct Run {
    /// The exit code (`None`: killed by a signal).
    pub code: Option<i32>,
    /// Captured standard output (empty unless [`Sink::Capture`]).
    pub stdout: String,
    /// Captured standard error (empty unless [`Sink::Capture`]).
    pub stderr: String,
}

fn stdio(s: Sink) -> Stdio {
    match s {
        Sink::Capture => Stdio::piped(),
        Sink::Null => Stdio::null(),
        Sink::Full => Stdio::from(
            std::fs::OpenOptions::new()
                .write(true)
                .open("/dev/full")
                .expect("/dev/full"),
        ),
        Sink::Closed => {
            let (reader, writer) = std::io::pipe().expect("a pipe");
            drop(reader);
            Stdio::from(writer)
        }
    }
}

/// Runs the binary with `args` in `cwd` (the test's folder if `None`).
pub fn run_in(args: &[&str], cwd: Option<&Path>, out: Sink, err: Sink) -> Run {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_wovenfold"));
    cmd.args(args)
        .stdin(Stdio::null())
        .stdout(stdio(out))
        .stderr(stdio(err));
    if let Some(d) = cwd {
        cmd.current_dir(d);
    }
    let mut child = cmd.spawn().expect("the binary starts");
    drop(cmd);
    let reader = |s: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut text = String::new();
            if let Some(mut s) = s {
                let mut bytes = Vec::new();
                let _ = s.read_to_end(&mut bytes);
                text = String::from_utf8_lossy(&bytes).into_owned();
            }
            text
        })
    };
    let so = reader(
        child
            .stdout
            .take()
            .map(|s| Box::new(s) as Box<dyn Read + Send>),
    );
    let se = reader(
        child
            .stderr
            .take()
            .map(|s| Box::new(s) as Box<dyn Read + Send>),
    );
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().expect("wait") {
            break st;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{args:?} did not end within {TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Run {
        code: status.code(),
        stdout: so.join().unwrap_or_default(),
        stderr: se.join().unwrap_or_default(),
    }
}

/// Runs the binary, capturing both streams.
pub fn wf(args: &[&str]) -> Run {
    run_in(args, None, Sink::Capture, Sink::Capture)
}

/// Asserts a bad-input run: exit 2, one line on standard error, containing every `needle`.
pub fn assert_input_error(r: &Run, args: &[&str], needles: &[&str]) {
    assert_eq!(r.code, Some(2), "{args:?}: {}", r.stderr);
    let e = r.stderr.trim_end();
    assert_eq!(e.lines().count(), 1, "{args:?}: not one line: {e}");
    assert!(!e.contains("panicked"), "{args:?}: {e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: {e:?} lacks {n:?}");
    }
}

/// Sorted names in a folder (empty if it does not exist).
pub fn list(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| {
            r.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// A closed cube of side `s` with one vertex moved by `(dx, dy, dz)`, as OBJ text.
pub fn cube_obj(s: f64, moved: [f64; 3]) -> String {
    let mut v = vec![
        [0.0, 0.0, 0.0],
        [s, 0.0, 0.0],
        [s, s, 0.0],
        [0.0, s, 0.0],
        [0.0, 0.0, s],
        [s, 0.0, s],
        [s, s, s],
        [0.0, s, s],
    ];
    for k in 0..3 {
        v[6][k] += moved[k];
    }
    let mut t = String::new();
    for p in v {
        t.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
    }
    t.push_str("f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
    t
}
