//! Atomic, deterministic output.
//!
//! - [`OutputSet`] (and [`write_atomic`] for one file): single files written all-or-nothing.
//!   Every file is first written to a fresh temporary beside its target (random name, created
//!   with O_EXCL by `tempfile`, so a planted symlink is never followed), and the temporaries are
//!   renamed over their targets only when all of them were written; on any failure the
//!   temporaries are removed and no target is touched.
//! - [`KitWriter`]: a whole kit folder (build, sheets), written into a fresh temporary folder
//!   beside the target and moved into place at the end, with a manifest of its files so that a
//!   later run replaces exactly them (see [`kit`] and docs/decisions.md).
//!
//! Temporaries carry the writer's process id in their name
//! (`.NAME.wovenfold-PID-RANDOM`); those of a process that no longer runs (a killed run) are
//! removed by the next run writing beside them.

use std::fs;
use std::io::Write;
use std::path::{Component, Path, PathBuf};

pub mod kit;
pub use kit::{KitError, KitReport, KitWriter, MANIFEST};

/// A set of files to be written together.
#[derive(Debug, Default, Clone)]
pub struct OutputSet {
    files: Vec<(PathBuf, Vec<u8>)>,
}

/// A file that could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {path}: {source}")]
pub struct WriteError {
    /// The target path.
    pub path: PathBuf,
    /// The I/O error.
    pub source: std::io::Error,
}

impl WriteError {
    fn new(path: &Path, source: std::io::Error) -> Self {
        Self {
            path: path.to_path_buf(),
            source,
        }
    }

    fn other(path: &Path, why: impl Into<String>) -> Self {
        Self::new(path, std::io::Error::other(why.into()))
    }
}

impl OutputSet {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a file. Two entries for the same file (also spelt differently, `a.json` and
    /// `./a.json`) make [`OutputSet::commit`] fail: one output would silently lose the other.
    pub fn add(&mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) {
        self.files.push((path.into(), bytes.into()));
    }

    /// The paths in the set, in insertion order.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.iter().map(|(p, _)| p.as_path())
    }

    /// Writes every file atomically (parent directories are created). On error nothing new is
    /// left behind: temporaries are deleted and no target is replaced.
    pub fn commit(self) -> Result<Vec<PathBuf>, WriteError> {
        // Checks first, so that a predictable failure changes nothing at all.
        let mut seen: Vec<(PathBuf, &Path)> = Vec::new();
        for (path, _) in &self.files {
            if path.file_name().is_none() {
                return Err(WriteError::other(path, "not a file name"));
            }
            let key = identity(path);
            if let Some((_, first)) = seen.iter().find(|(k, _)| *k == key) {
                return Err(WriteError::other(
                    path,
                    format!(
                        "it is given for two outputs ({} and {}): give each output its own file",
                        first.display(),
                        path.display()
                    ),
                ));
            }
            seen.push((key, path));
            if fs::metadata(path).is_ok_and(|m| m.is_dir()) {
                return Err(WriteError::other(path, "it is a folder"));
            }
        }
        let mut temps = Vec::with_capacity(self.files.len());
        for (path, bytes) in &self.files {
            let dir = parent_dir(path);
            fs::create_dir_all(&dir).map_err(|e| WriteError::new(&dir, e))?;
            remove_stale_temps(&dir, &file_name(path));
            let prefix = temp_prefix(&file_name(path));
            let mut b = tempfile::Builder::new();
            b.prefix(&prefix).suffix(".tmp");
            plain_permissions(&mut b, 0o666);
            let mut tmp = b.tempfile_in(&dir).map_err(|e| WriteError::new(path, e))?;
            tmp.write_all(bytes)
                .and_then(|_| tmp.as_file().sync_all())
                .map_err(|e| WriteError::new(path, e))?;
            temps.push((tmp, path));
        }
        let mut done = Vec::with_capacity(temps.len());
        for (tmp, path) in temps {
            // On failure the remaining temporaries are dropped, which deletes them.
            tmp.persist(path)
                .map_err(|e| WriteError::new(path, e.error))?;
            done.push(path.clone());
        }
        Ok(done)
    }
}

/// Writes one file atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut set = OutputSet::new();
    set.add(path, bytes);
    set.commit().map(|_| ())
}

/// The folder a path's file lives in (`.` for a bare file name).
fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// A path's identity for "same file twice" checks: absolute, `.` and `..` resolved, the parent
/// folder canonicalised when it exists (symlinked folders, `a/../b`).
fn identity(path: &Path) -> PathBuf {
    let abs = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir().unwrap_or_default().join(path)
    };
    let mut norm = PathBuf::new();
    for c in abs.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                norm.pop();
            }
            c => norm.push(c),
        }
    }
    match (norm.parent().map(fs::canonicalize), norm.file_name()) {
        (Some(Ok(dir)), Some(name)) => dir.join(name),
        _ => norm,
    }
}

/// Name tag of every temporary this module creates: `.NAME.wovenfold-PID-`.
fn temp_prefix(name: &str) -> String {
    let short: String = name.chars().take(80).collect();
    format!(".{short}.wovenfold-{}-", std::process::id())
}

/// Gives temporaries the permissions an ordinary file or folder would get (`mode`, 0o666 or
/// 0o777, less the umask) instead of `tempfile`'s owner-only default: they become the outputs.
fn plain_permissions(b: &mut tempfile::Builder, mode: u32) {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(fs::Permissions::from_mode(mode));
    }
    #[cfg(not(unix))]
    let _ = (b, mode);
}

/// Removes temporaries of `name` in `dir` left by processes that no longer run (killed runs).
/// Only on systems with `/proc` (elsewhere a live process cannot be told from a dead one).
fn remove_stale_temps(dir: &Path, name: &str) {
    let proc = Path::new("/proc");
    if !proc.join("self").exists() {
        return;
    }
    let short: String = name.chars().take(80).collect();
    let tag = format!(".{short}.wovenfold-");
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        let Some(rest) = n.strip_prefix(&tag) else {
            continue;
        };
        let Some(pid) = rest.split('-').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid == std::process::id() || proc.join(pid.to_string()).exists() {
            continue;
        }
        let p = e.path();
        let _ = match fs::symlink_metadata(&p) {
            Ok(m) if m.is_dir() => fs::remove_dir_all(&p),
            Ok(_) => fs::remove_file(&p),
            Err(_) => Ok(()),
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn failed_commit_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let mut set = OutputSet::new();
        set.add(dir.path().join("a.txt"), "a");
        // A path under a regular file cannot be created.
        fs::write(dir.path().join("file"), "x").unwrap();
        set.add(dir.path().join("file/b.txt"), "b");
        assert!(set.commit().is_err());
        assert_eq!(names(dir.path()), vec!["file"]);
    }

    #[test]
    fn commit_writes_all() {
        let dir = tempfile::tempdir().unwrap();
        let mut set = OutputSet::new();
        set.add(dir.path().join("x/a.txt"), "a");
        set.add(dir.path().join("b.txt"), "b");
        assert_eq!(set.commit().unwrap().len(), 2);
        assert_eq!(fs::read_to_string(dir.path().join("x/a.txt")).unwrap(), "a");
    }

    #[test]
    fn the_same_file_twice_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let mut set = OutputSet::new();
        set.add(dir.path().join("same.json"), "net");
        set.add(dir.path().join("x/../same.json"), "obj");
        let e = set.commit().unwrap_err().to_string();
        assert!(e.contains("two outputs"), "{e}");
        assert!(names(dir.path()).is_empty());
    }

    #[test]
    fn a_folder_in_the_way_changes_nothing() {
        let dir = tempfile::tempdir().unwrap();
        fs::create_dir(dir.path().join("out.obj")).unwrap();
        let mut set = OutputSet::new();
        set.add(dir.path().join("a.json"), "a");
        set.add(dir.path().join("out.obj"), "b");
        assert!(set.commit().is_err());
        assert_eq!(names(dir.path()), vec!["out.obj"]);
    }

    #[cfg(unix)]
    #[test]
    fn a_planted_symlink_is_replaced_not_followed() {
        let dir = tempfile::tempdir().unwrap();
        let victim = dir.path().join("victim.txt");
        fs::write(&victim, "precious").unwrap();
        let target = dir.path().join("out.txt");
        std::os::unix::fs::symlink(&victim, &target).unwrap();
        write_atomic(&target, b"new").unwrap();
        assert_eq!(fs::read_to_string(&victim).unwrap(), "precious");
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
        assert!(!fs::symlink_metadata(&target).unwrap().is_symlink());
    }

    #[test]
    fn temporaries_of_dead_runs_are_removed() {
        if !Path::new("/proc/self").exists() {
            return;
        }
        let dir = tempfile::tempdir().unwrap();
        // No process has pid 4194999 (above the kernel's largest pid_max, 2^22).
        let stale = dir.path().join(".a.txt.wovenfold-4194999-abcdef.tmp");
        fs::write(&stale, "half").unwrap();
        write_atomic(&dir.path().join("a.txt"), b"a").unwrap();
        assert_eq!(names(dir.path()), vec!["a.txt"]);
    }
}
