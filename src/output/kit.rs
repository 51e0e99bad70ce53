//! Kit folders written as a whole: [`KitWriter`].
//!
//! A stage adds its files by name ([`KitWriter::add`]); [`KitWriter::commit`] writes them all
//! into a fresh temporary folder beside the target (random name, created exclusively, never
//! through a symlink), with a manifest [`MANIFEST`] listing the kit's files, and then moves
//! that folder into place:
//!
//! - a new target: one `rename`;
//! - a target that holds only an earlier kit (its manifest lists everything in it) or nothing:
//!   the folders are swapped atomically (Linux `renameat2(RENAME_EXCHANGE)`) and the earlier
//!   kit, now in the temporary folder, is deleted. An interrupted run leaves the target as it
//!   was or holding the new kit, never a mixture;
//! - otherwise (the folder also holds files that are not the kit's, it is the current folder,
//!   or the system cannot swap folders) the kit is moved in file by file: each file replaced
//!   atomically, then the earlier kit's files that the new kit does not have are removed. A
//!   manifest covering both kits is written first, so an interrupted run never leaves a file
//!   that the next run would not know to replace.
//!
//! A non-empty folder without a manifest is not ours: it is refused unless `force` is set, and
//! then only the kit's own names are replaced; nothing else in it is touched.

use super::{plain_permissions, remove_stale_temps, temp_prefix};
use std::collections::BTreeSet;
use std::fs;
use std::io::{self, Write};
use std::path::{Component, Path, PathBuf};

/// The manifest of a kit folder: one file name per line (`/`-separated, sorted), after `#`
/// comment lines.
pub const MANIFEST: &str = ".wovenfold-manifest";

/// Why a kit could not be written.
#[derive(Debug, thiserror::Error)]
pub enum KitError {
    /// A file name that is not a plain relative name inside the folder.
    #[error("kit file name {name:?} is not allowed: {reason}")]
    BadName {
        /// The name as given.
        name: String,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// Two files of the kit have the same name.
    #[error("the kit has two files named {name:?}")]
    Duplicate {
        /// The name.
        name: String,
    },
    /// The target exists and is not a folder.
    #[error("{} exists and is not a folder", dir.display())]
    NotAFolder {
        /// The target.
        dir: PathBuf,
    },
    /// The target is a non-empty folder that holds no kit.
    #[error(
        "{} is not empty and holds no wovenfold kit (no {MANIFEST}; it has {first:?}): choose a \
         new or empty folder, or pass --force to write the kit beside what is there",
        dir.display()
    )]
    Foreign {
        /// The target.
        dir: PathBuf,
        /// One of its entries.
        first: String,
    },
    /// A folder stands where the kit has a file.
    #[error("cannot write the kit to {}: {name:?} is a folder", dir.display())]
    InTheWay {
        /// The target.
        dir: PathBuf,
        /// The kit file's name.
        name: String,
    },
    /// The file system refused.
    #[error("cannot write the kit to {}: {what}: {source}", dir.display())]
    Io {
        /// The target.
        dir: PathBuf,
        /// What was being done.
        what: String,
        /// The error.
        source: io::Error,
    },
}

/// What [`KitWriter::commit`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KitReport {
    /// The kit folder.
    pub dir: PathBuf,
    /// The kit's files (sorted, without the manifest).
    pub files: Vec<String>,
    /// Files of the earlier kit that the new one does not have, removed.
    pub removed: Vec<String>,
    /// True when the folder was swapped or created as a whole (false: file by file).
    pub whole: bool,
}

/// A kit folder being assembled (see the module documentation).
#[derive(Debug, Clone)]
pub struct KitWriter {
    dir: PathBuf,
    force: bool,
    files: Vec<(String, Vec<u8>)>,
    bad: Vec<(String, &'static str)>,
}

impl KitWriter {
    /// A kit to be written into `dir`.
    pub fn new(dir: impl Into<PathBuf>) -> Self {
        Self {
            dir: dir.into(),
            force: false,
            files: Vec::new(),
            bad: Vec::new(),
        }
    }

    /// Allows writing into a non-empty folder that holds no kit (`--force`).
    pub fn force(mut self, yes: bool) -> Self {
        self.force = yes;
        self
    }

    /// The target folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Adds a file. `name` is relative to the kit folder (`sheet-01.svg`, `assembly/step-1.svg`);
    /// a path inside the folder (`dir.join(name)`) is accepted as well. A bad or repeated name
    /// makes [`KitWriter::commit`] fail.
    pub fn add(&mut self, name: impl AsRef<Path>, bytes: impl Into<Vec<u8>>) {
        let name = name.as_ref();
        let rel = name.strip_prefix(&self.dir).unwrap_or(name);
        match relative_name(rel) {
            Ok(n) => self.files.push((n, bytes.into())),
            Err(reason) => self.bad.push((name.display().to_string(), reason)),
        }
    }

    /// The names added so far, in order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.files.iter().map(|(n, _)| n.as_str())
    }

    /// Writes the kit (see the module documentation). On error the target is as it was (in
    /// the file-by-file case: every file whole, the manifest covering all of them).
    pub fn commit(self) -> Result<KitReport, KitError> {
        if let Some((name, reason)) = self.bad.first() {
            return Err(KitError::BadName {
                name: name.clone(),
                reason,
            });
        }
        let mut names: Vec<&str> = self.files.iter().map(|(n, _)| n.as_str()).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(KitError::Duplicate {
                name: w[0].to_string(),
            });
        }
        let io_err = |what: &str, source: io::Error| KitError::Io {
            dir: self.dir.clone(),
            what: what.to_string(),
            source,
        };
        let target = Target::resolve(&self.dir)?;
        fs::create_dir_all(&target.parent).map_err(|e| io_err("creating its parent", e))?;
        remove_stale_temps(&target.parent, &target.base);
        let old = match target.exists {
            true => Some(scan(&target.path, self.force)?),
            false => None,
        };
        // The new kit, complete, in a folder of its own.
        let prefix = temp_prefix(&target.base);
        let mut b = tempfile::Builder::new();
        b.prefix(&prefix);
        plain_permissions(&mut b, 0o777);
        let tmp = b
            .tempdir_in(&target.parent)
            .map_err(|e| io_err("creating a temporary folder", e))?;
        for (name, bytes) in &self.files {
            write_new(&tmp.path().join(name), bytes).map_err(|e| io_err(name, e))?;
        }
        let new_names: BTreeSet<String> = names.iter().map(|s| s.to_string()).collect();
        write_new(
            &tmp.path().join(MANIFEST),
            manifest_text(&new_names).as_bytes(),
        )
        .map_err(|e| io_err(MANIFEST, e))?;
        let report = |removed: Vec<String>, whole: bool| KitReport {
            dir: self.dir.clone(),
            files: new_names.iter().cloned().collect(),
            removed,
            whole,
        };
        let old = match old {
            Some(old) => old,
            None => match fs::rename(tmp.path(), &target.path) {
                Ok(()) => {
                    let _ = tmp.keep();
                    return Ok(report(Vec::new(), true));
                }
                // A parallel run created the folder meanwhile: replace its kit like any other.
                Err(_) if target.path.is_dir() => scan(&target.path, self.force)?,
                Err(e) => return Err(io_err("moving the kit into place", e)),
            },
        };
        let removed: Vec<String> = old.names.difference(&new_names).cloned().collect();
        if let Ok(m) = fs::metadata(&target.path) {
            let _ = fs::set_permissions(tmp.path(), m.permissions());
        }
        if !old.foreign && !target.holds_cwd() && swap(tmp.path(), &target.path).is_ok() {
            // `tmp` now holds the earlier kit; dropping it deletes it.
            drop(tmp);
            return Ok(report(removed, true));
        }
        file_by_file(tmp.path(), &target.path, &old.names, &new_names, &removed).map_err(|e| {
            match e {
                Step::InTheWay(name) => KitError::InTheWay {
                    dir: self.dir.clone(),
                    name,
                },
                Step::Io(what, source) => io_err(&what, source),
            }
        })?;
        Ok(report(removed, false))
    }
}

/// Why a file-by-file move stopped.
enum Step {
    InTheWay(String),
    Io(String, io::Error),
}

/// Moves the kit in `tmp` into `dir` file by file, under a manifest covering both kits until
/// the end, and removes the earlier kit's files that the new one does not have.
fn file_by_file(
    tmp: &Path,
    dir: &Path,
    old: &BTreeSet<String>,
    new: &BTreeSet<String>,
    removed: &[String],
) -> Result<(), Step> {
    let io = |what: &str| {
        let what = what.to_string();
        move |e| Step::Io(what, e)
    };
    for name in new {
        if fs::symlink_metadata(dir.join(name)).is_ok_and(|m| m.is_dir()) {
            return Err(Step::InTheWay(name.clone()));
        }
    }
    let both: BTreeSet<String> = old.union(new).cloned().collect();
    let interim = tmp.join(".wovenfold-manifest-interim");
    write_new(&interim, manifest_text(&both).as_bytes())
        .and_then(|_| fs::rename(&interim, dir.join(MANIFEST)))
        .map_err(io(MANIFEST))?;
    for name in new {
        let to = dir.join(name);
        if let Some(d) = to.parent() {
            fs::create_dir_all(d).map_err(io(name))?;
        }
        fs::rename(tmp.join(name), &to).map_err(io(name))?;
    }
    for name in removed {
        let p = dir.join(name);
        if fs::symlink_metadata(&p).is_ok_and(|m| !m.is_dir()) {
            fs::remove_file(&p).map_err(io(name))?;
        }
        // Folders of the earlier kit left empty go too (a non-empty one fails and stays).
        let mut d = Path::new(name).parent();
        while let Some(sub) = d.filter(|s| !s.as_os_str().is_empty()) {
            let _ = fs::remove_dir(dir.join(sub));
            d = sub.parent();
        }
    }
    fs::rename(tmp.join(MANIFEST), dir.join(MANIFEST)).map_err(io(MANIFEST))
}

/// The target folder, resolved.
struct Target {
    /// The folder (a symlink to a folder is followed: the user pointed there).
    path: PathBuf,
    /// Its parent (temporaries go there, on the same file system).
    parent: PathBuf,
    /// Its name.
    base: String,
    /// Whether it exists.
    exists: bool,
}

impl Target {
    fn resolve(dir: &Path) -> Result<Self, KitError> {
        let not_folder = || KitError::NotAFolder {
            dir: dir.to_path_buf(),
        };
        let exists = match fs::metadata(dir) {
            Ok(m) if m.is_dir() => true,
            Ok(_) => return Err(not_folder()),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                if fs::symlink_metadata(dir).is_ok() {
                    return Err(not_folder()); // a dangling symlink
                }
                false
            }
            Err(e) => {
                return Err(KitError::Io {
                    dir: dir.to_path_buf(),
                    what: "reading it".into(),
                    source: e,
                });
            }
        };
        let abs = if exists {
            fs::canonicalize(dir).map_err(|e| KitError::Io {
                dir: dir.to_path_buf(),
                what: "resolving it".into(),
                source: e,
            })?
        } else {
            lexical_absolute(dir)
        };
        let (Some(parent), Some(base)) = (abs.parent(), abs.file_name()) else {
            return Err(not_folder()); // the root
        };
        Ok(Self {
            parent: parent.to_path_buf(),
            base: base.to_string_lossy().into_owned(),
            path: abs.clone(),
            exists,
        })
    }

    /// True when the current folder is the target or inside it: swapping it would leave the
    /// user's shell in the deleted earlier kit.
    fn holds_cwd(&self) -> bool {
        std::env::current_dir()
            .and_then(fs::canonicalize)
            .map_or(true, |cwd| cwd.starts_with(&self.path))
    }
}

/// An absolute form of a path without touching the file system (`.` and `..` resolved).
fn lexical_absolute(p: &Path) -> PathBuf {
    let abs = if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir().unwrap_or_default().join(p)
    };
    let mut out = PathBuf::new();
    for c in abs.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    out
}

/// A kit file name: relative, plain components only, `/`-separated.
fn relative_name(p: &Path) -> Result<String, &'static str> {
    let mut parts = Vec::new();
    for c in p.components() {
        match c {
            Component::Normal(s) => {
                parts.push(s.to_str().ok_or("it is not valid UTF-8")?.to_string())
            }
            Component::CurDir => {}
            _ => return Err("it must be a plain name inside the kit folder (no /, .. or drive)"),
        }
    }
    if parts.is_empty() {
        return Err("it is empty");
    }
    if parts[0].starts_with(".wovenfold") {
        return Err("names starting with .wovenfold are reserved");
    }
    Ok(parts.join("/"))
}

/// What the target folder holds.
struct Scan {
    /// The earlier kit's files (its manifest).
    names: BTreeSet<String>,
    /// Whether anything else is in the folder.
    foreign: bool,
}

fn scan(dir: &Path, force: bool) -> Result<Scan, KitError> {
    let io_err = |e| KitError::Io {
        dir: dir.to_path_buf(),
        what: "reading it".into(),
        source: e,
    };
    let entries: Vec<String> = fs::read_dir(dir)
        .map_err(io_err)?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    let names: BTreeSet<String> = match fs::read_to_string(dir.join(MANIFEST)) {
        Ok(text) => text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
            .filter_map(|l| relative_name(Path::new(l)).ok())
            .collect(),
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            let mut sorted = entries.clone();
            sorted.sort();
            if let Some(first) = sorted.first().filter(|_| !force) {
                return Err(KitError::Foreign {
                    dir: dir.to_path_buf(),
                    first: first.clone(),
                });
            }
            return Ok(Scan {
                names: BTreeSet::new(),
                foreign: !entries.is_empty(),
            });
        }
        Err(e) => return Err(io_err(e)),
    };
    let folders: BTreeSet<String> = names
        .iter()
        .flat_map(|n| {
            let parts: Vec<&str> = n.split('/').collect();
            (1..parts.len()).map(move |k| parts[..k].join("/"))
        })
        .collect();
    let foreign = has_foreign(dir, "", &names, &folders);
    Ok(Scan { names, foreign })
}

/// True when `dir/rel` holds an entry that is neither a kit file nor a kit folder.
fn has_foreign(
    root: &Path,
    rel: &str,
    names: &BTreeSet<String>,
    folders: &BTreeSet<String>,
) -> bool {
    let Ok(entries) = fs::read_dir(root.join(rel)) else {
        return true;
    };
    for e in entries.flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        let path = if rel.is_empty() {
            n.clone()
        } else {
            format!("{rel}/{n}")
        };
        if path == MANIFEST {
            continue;
        }
        let is_dir = e.file_type().is_ok_and(|t| t.is_dir());
        let ours = if is_dir {
            folders.contains(&path) && !has_foreign(root, &path, names, folders)
        } else {
            names.contains(&path)
        };
        if !ours {
            return true;
        }
    }
    false
}

fn manifest_text(names: &BTreeSet<String>) -> String {
    let mut s = String::from(
        "# wovenfold kit manifest: the files of the kit in this folder.\n\
         # The next wovenfold run into this folder replaces exactly these files.\n",
    );
    for n in names {
        s.push_str(n);
        s.push('\n');
    }
    s
}

/// Creates a new file (never through an existing one) with its folders, and syncs it.
fn write_new(path: &Path, bytes: &[u8]) -> io::Result<()> {
    if let Some(d) = path.parent() {
        fs::create_dir_all(d)?;
    }
    let mut f = fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// Swaps two folders atomically.
#[cfg(target_os = "linux")]
fn swap(a: &Path, b: &Path) -> io::Result<()> {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    renameat_with(CWD, a, CWD, b, RenameFlags::EXCHANGE).map_err(io::Error::from)
}

/// Swaps two folders atomically (not available here: the kit goes in file by file).
#[cfg(not(target_os = "linux"))]
fn swap(_a: &Path, _b: &Path) -> io::Result<()> {
    Err(io::Error::from(io::ErrorKind::Unsupported))
}

#[cfg(test)]
mod tests;
