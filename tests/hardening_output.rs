//! Issue 10, output side: no panic on a closed or full standard output or error, kit folders
//! replaced as a whole, single files all-or-nothing, nothing left behind by failed or killed
//! runs. Every run goes through `harness::run_in` (killed and failed past a generous bound).

mod harness;

use harness::{Sink, assert_input_error, list, run_in, wf};
use std::path::Path;

/// Every printing path of the command line, with what it needs on disk.
fn printing_paths(dir: &Path) -> Vec<Vec<String>> {
    let d = |n: &str| dir.join(n).to_string_lossy().into_owned();
    let mesh = d("cube.obj");
    std::fs::write(&mesh, harness::cube_obj(40.0, [0.0; 3])).unwrap();
    let r = wf(&["unfold", "-o", &d("n.json"), "--obj", &d("n.obj")]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    vec![
        s(&["tile", "--stats"]),
        s(&["tile", "--stats", "-o", &d("t.obj")]),
        s(&["check", &mesh]),
        s(&["check", "--json", &mesh]),
        s(&["build", "--print-default"]),
        s(&["build", "-o", &d("kit")]),
        s(&["unfold", "-o", &d("u.json"), "--obj", &d("u.obj")]),
        s(&[
            "unfold",
            "--mesh",
            &mesh,
            "-o",
            &d("m.json"),
            "--obj",
            &d("m.obj"),
        ]),
        s(&["sheets", "--list"]),
        s(&["sheets", &d("n.json"), "--no-pdf", "-o", &d("sheets")]),
        s(&[
            "sweep",
            "--max-smooth",
            "0",
            "--a-step",
            "0.5",
            "--b-step",
            "1",
            "--json",
            &d("sweep.json"),
        ]),
        s(&["--help"]),
        s(&["tile", "--help"]),
        s(&["--version"]),
    ]
}

#[test]
fn closed_or_full_stdout_and_stderr_never_panic() {
    let dir = tempfile::tempdir().unwrap();
    for args in printing_paths(dir.path()) {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let normal = run_in(&a, None, Sink::Capture, Sink::Capture);
        assert_eq!(normal.code, Some(0), "{a:?}: {}", normal.stderr);
        assert!(!normal.stdout.is_empty(), "{a:?} prints something");
        // A closed pipe: quiet, and the command's own exit code.
        let closed = run_in(&a, None, Sink::Closed, Sink::Capture);
        assert_eq!(
            closed.code,
            Some(0),
            "{a:?} with stdout closed: {}",
            closed.stderr
        );
        assert!(closed.stderr.is_empty(), "{a:?}: {}", closed.stderr);
        // Also with standard error full: nothing to say, still no panic.
        let both = run_in(&a, None, Sink::Closed, Sink::Full);
        assert_eq!(both.code, Some(0), "{a:?} with stdout closed, stderr full");
        // A full standard output: one line, exit 2.
        let full = run_in(&a, None, Sink::Full, Sink::Capture);
        assert_input_error(&full, &a, &["cannot write to standard output"]);
        let full_both = run_in(&a, None, Sink::Full, Sink::Full);
        assert_eq!(full_both.code, Some(2), "{a:?} with both full");
    }
    // The files of the printing commands were written although nobody read their output.
    assert!(dir.path().join("sweep.json").exists());
    assert!(dir.path().join("kit/summary.json").exists());
}

#[test]
fn errors_with_a_full_or_closed_stderr_keep_their_exit_code() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.obj");
    let out = out.to_str().unwrap();
    for err in [Sink::Full, Sink::Closed] {
        let r = run_in(&["tile", "--a", "nan", "-o", out], None, Sink::Null, err);
        assert_eq!(r.code, Some(2));
        let r = run_in(&["tile", "--bogus"], None, Sink::Null, err);
        assert_eq!(r.code, Some(2));
    }
    assert!(list(dir.path()).is_empty());
}

#[test]
fn a_rerun_leaves_no_stale_files_and_a_failed_run_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let kit = dir.path().join("kit");
    let k = kit.to_str().unwrap();
    let job = dir.path().join("job.toml");
    let j = job.to_str().unwrap();
    let r = wf(&["build", "-o", k]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let first = list(&kit);
    assert!(first.contains(&"weft.stl".to_string()) && first.contains(&"sheets.pdf".into()));
    // A smaller kit into the same folder: only its files remain.
    std::fs::write(
        &job,
        "[output]\nparts = [\"warp\"]\nformats = [\"obj\"]\n[sheets]\npdf = false\n",
    )
    .unwrap();
    let r = wf(&["build", j, "-o", k]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let second = list(&kit);
    assert!(!second.contains(&"weft.stl".to_string()), "{second:?}");
    assert!(!second.contains(&"sheets.pdf".to_string()), "{second:?}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(kit.join("summary.json")).unwrap()).unwrap();
    let mut listed: Vec<String> = summary["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap().to_string())
        .collect();
    listed.push("summary.json".into());
    listed.push(".wovenfold-manifest".into());
    listed.sort();
    assert_eq!(
        second, listed,
        "the folder holds exactly the kit of the summary"
    );
    // A job that fails late (no sheet fits) leaves the folder exactly as it was.
    let before: Vec<(String, Vec<u8>)> = second
        .iter()
        .map(|n| (n.clone(), std::fs::read(kit.join(n)).unwrap()))
        .collect();
    std::fs::write(&job, "[sheets]\nsheet = \"20x20\"\n").unwrap();
    let r = wf(&["build", j, "-o", k]);
    assert_eq!(r.code, Some(2), "{}", r.stderr);
    for (n, bytes) in &before {
        assert_eq!(&std::fs::read(kit.join(n)).unwrap(), bytes, "{n} changed");
    }
    assert_eq!(list(&kit), second);
    // Nothing beside the kit either.
    assert_eq!(list(dir.path()), vec!["job.toml", "kit"]);
}

#[test]
fn a_foreign_folder_needs_force_and_keeps_its_files() {
    let dir = tempfile::tempdir().unwrap();
    let k = dir.path().to_str().unwrap();
    std::fs::write(dir.path().join("notes.txt"), "mine").unwrap();
    let r = wf(&["build", "-o", k]);
    assert_input_error(&r, &["build"], &["--force", "notes.txt"]);
    assert_eq!(list(dir.path()), vec!["notes.txt"]);
    let r = wf(&["build", "-o", k, "--force"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert_eq!(
        std::fs::read_to_string(dir.path().join("notes.txt")).unwrap(),
        "mine"
    );
    assert!(dir.path().join("summary.json").exists());
    // The same for sheets.
    let sheets = dir.path().join("s");
    std::fs::create_dir(&sheets).unwrap();
    std::fs::write(sheets.join("keep.svg"), "x").unwrap();
    let net = dir.path().join("net.json");
    let r = wf(&[
        "sheets",
        net.to_str().unwrap(),
        "-o",
        sheets.to_str().unwrap(),
    ]);
    assert_input_error(&r, &["sheets"], &["--force"]);
    assert_eq!(list(&sheets), vec!["keep.svg"]);
}

#[cfg(unix)]
#[test]
fn planted_symlinks_are_never_followed() {
    let dir = tempfile::tempdir().unwrap();
    let victim = dir.path().join("victim.txt");
    std::fs::write(&victim, "precious").unwrap();
    // Inside a kit folder from an earlier run.
    let kit = dir.path().join("kit");
    let k = kit.to_str().unwrap();
    assert_eq!(wf(&["build", "-o", k]).code, Some(0));
    std::fs::remove_file(kit.join("warp.obj")).unwrap();
    std::os::unix::fs::symlink(&victim, kit.join("warp.obj")).unwrap();
    let r = wf(&["build", "-o", k]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    assert!(
        !std::fs::symlink_metadata(kit.join("warp.obj"))
            .unwrap()
            .is_symlink()
    );
    // At a single-file output.
    let out = dir.path().join("t.obj");
    std::os::unix::fs::symlink(&victim, &out).unwrap();
    assert_eq!(wf(&["tile", "-o", out.to_str().unwrap()]).code, Some(0));
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
}

#[test]
fn single_file_outputs_are_all_or_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n).to_string_lossy().into_owned();
    // Two outputs, one file.
    let r = wf(&["unfold", "-o", &p("same.json"), "--obj", &p("same.json")]);
    assert_input_error(&r, &["unfold"], &["same.json", "two outputs"]);
    let r = wf(&["unfold", "-o", &p("a.json"), "--obj", &p("x/../a.json")]);
    assert_input_error(&r, &["unfold"], &["two outputs"]);
    assert!(list(dir.path()).is_empty(), "{:?}", list(dir.path()));
    // A folder where the OBJ should go: no net is left either.
    std::fs::create_dir(dir.path().join("d.obj")).unwrap();
    let r = wf(&["unfold", "-o", &p("n.json"), "--obj", &p("d.obj")]);
    assert_input_error(&r, &["unfold"], &["d.obj"]);
    let r = wf(&["tile", "-o", &p("d.obj")]);
    assert_input_error(&r, &["tile"], &["d.obj"]);
    assert_eq!(list(dir.path()), vec!["d.obj"]);
    assert!(list(&dir.path().join("d.obj")).is_empty());
}

#[test]
fn a_killed_build_leaves_the_old_kit_or_the_new_one() {
    let dir = tempfile::tempdir().unwrap();
    let kit = dir.path().join("kit");
    let k = kit.to_str().unwrap();
    let job = dir.path().join("job.toml");
    std::fs::write(&job, "[tile]\nsmooth = 2\n[sheets]\ncopies = 4\n").unwrap();
    let j = job.to_str().unwrap();
    assert_eq!(wf(&["build", "-o", k]).code, Some(0));
    let old = snapshot(&kit);
    let r = wf(&["build", j, "-o", dir.path().join("ref").to_str().unwrap()]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let new = snapshot(&dir.path().join("ref"));
    std::fs::remove_dir_all(dir.path().join("ref")).unwrap();
    for delay_ms in [5, 30, 80, 150, 300, 600, 1200] {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_wovenfold"))
            .args(["build", j, "-o", k])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(delay_ms));
        let _ = child.kill();
        let _ = child.wait();
        let now = snapshot(&kit);
        assert!(
            now == old || now == new,
            "killed after {delay_ms} ms: a mixed kit"
        );
    }
    // The next run completes and clears what the killed ones left beside the folder.
    assert_eq!(wf(&["build", j, "-o", k]).code, Some(0));
    assert_eq!(snapshot(&kit), new);
    assert_eq!(list(dir.path()), vec!["job.toml", "kit"]);
}

fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    list(dir)
        .into_iter()
        .map(|n| {
            let b = std::fs::read(dir.join(&n)).unwrap_or_default();
            (n, b)
        })
        .collect()
}
