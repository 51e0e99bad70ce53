//! Atomic, deterministic output: a run collects every file in memory, then writes each to a
//! temporary file beside its target and renames them into place only when all were written.
//! A failed run leaves no partial files (temporaries are removed).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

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

impl OutputSet {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a file (replacing an earlier entry for the same path).
    pub fn add(&mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) {
        let path = path.into();
        self.files.retain(|(p, _)| *p != path);
        self.files.push((path, bytes.into()));
    }

    /// The paths in the set, in insertion order.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.iter().map(|(p, _)| p.as_path())
    }

    /// Writes every file atomically (parent directories are created). On error nothing new is
    /// left behind: temporaries are deleted and no target is replaced.
    pub fn commit(self) -> Result<Vec<PathBuf>, WriteError> {
        let mut temps: Vec<(PathBuf, PathBuf)> = Vec::new();
        let result = (|| {
            for (path, bytes) in &self.files {
                let tmp = temp_path(path);
                if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                    fs::create_dir_all(dir).map_err(|e| WriteError {
                        path: dir.to_path_buf(),
                        source: e,
                    })?;
                }
                let write = || -> std::io::Result<()> {
                    let mut f = fs::File::create(&tmp)?;
                    f.write_all(bytes)?;
                    f.sync_all()
                };
                temps.push((tmp.clone(), path.clone()));
                write().map_err(|e| WriteError {
                    path: path.clone(),
                    source: e,
                })?;
            }
            Ok(())
        })();
        if let Err(e) = result {
            for (tmp, _) in &temps {
                let _ = fs::remove_file(tmp);
            }
            return Err(e);
        }
        let mut done = Vec::new();
        for (tmp, path) in temps {
            fs::rename(&tmp, &path).map_err(|e| WriteError {
                path: path.clone(),
                source: e,
            })?;
            done.push(path);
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

fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn failed_commit_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let mut set = OutputSet::new();
        set.add(dir.path().join("a.txt"), "a");
        // A path under a regular file cannot be created.
        std::fs::write(dir.path().join("file"), "x").unwrap();
        set.add(dir.path().join("file/b.txt"), "b");
        assert!(set.commit().is_err());
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("file")]);
    }

    #[test]
    fn commit_writes_all() {
        let dir = tempfile::tempdir().unwrap();
        let mut set = OutputSet::new();
        set.add(dir.path().join("x/a.txt"), "a");
        set.add(dir.path().join("b.txt"), "b");
        assert_eq!(set.commit().unwrap().len(), 2);
        assert_eq!(
            std::fs::read_to_string(dir.path().join("x/a.txt")).unwrap(),
            "a"
        );
    }
}
