use super::*;

fn list(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn kit(dir: &Path, files: &[(&str, &str)]) -> KitWriter {
    let mut k = KitWriter::new(dir);
    for (n, b) in files {
        k.add(n, *b);
    }
    k
}

#[test]
fn a_new_folder_gets_the_kit_and_its_manifest() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("kit");
    let mut k = kit(&dir, &[("b.txt", "b"), ("sub/c.txt", "c")]);
    k.add(dir.join("a.txt"), "a");
    let r = k.commit().unwrap();
    assert!(r.whole);
    assert_eq!(r.files, vec!["a.txt", "b.txt", "sub/c.txt"]);
    assert_eq!(list(&dir), vec![MANIFEST, "a.txt", "b.txt", "sub"]);
    assert_eq!(fs::read_to_string(dir.join("sub/c.txt")).unwrap(), "c");
    let manifest = fs::read_to_string(dir.join(MANIFEST)).unwrap();
    assert!(
        manifest.ends_with("a.txt\nb.txt\nsub/c.txt\n"),
        "{manifest}"
    );
    // Nothing else beside the kit.
    assert_eq!(list(root.path()), vec!["kit"]);
}

#[test]
fn a_second_run_replaces_exactly_the_earlier_kit() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("kit");
    kit(&dir, &[("sheet-01.svg", "1"), ("sheet-02.svg", "2")])
        .commit()
        .unwrap();
    let r = kit(&dir, &[("sheet-01.svg", "new")]).commit().unwrap();
    assert_eq!(r.removed, vec!["sheet-02.svg"]);
    assert_eq!(list(&dir), vec![MANIFEST, "sheet-01.svg"]);
    assert_eq!(fs::read_to_string(dir.join("sheet-01.svg")).unwrap(), "new");
    assert_eq!(list(root.path()), vec!["kit"]);
}

#[test]
fn a_foreign_folder_is_refused_unless_forced() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("mine");
    fs::create_dir(&dir).unwrap();
    fs::write(dir.join("notes.txt"), "keep me").unwrap();
    let e = kit(&dir, &[("a.txt", "a")]).commit().unwrap_err();
    assert!(matches!(e, KitError::Foreign { .. }), "{e}");
    assert!(e.to_string().contains("--force"), "{e}");
    assert_eq!(list(&dir), vec!["notes.txt"]);
    assert_eq!(list(root.path()), vec!["mine"]);
    // Forced: the kit goes in beside the foreign file, which stays, file by file.
    let r = kit(&dir, &[("a.txt", "a"), ("b.txt", "b")])
        .force(true)
        .commit()
        .unwrap();
    assert!(!r.whole);
    assert_eq!(list(&dir), vec![MANIFEST, "a.txt", "b.txt", "notes.txt"]);
    // Later runs know the kit's files: b.txt goes, notes.txt stays, no --force needed.
    let r = kit(&dir, &[("a.txt", "A")]).commit().unwrap();
    assert_eq!(r.removed, vec!["b.txt"]);
    assert_eq!(list(&dir), vec![MANIFEST, "a.txt", "notes.txt"]);
    assert_eq!(
        fs::read_to_string(dir.join("notes.txt")).unwrap(),
        "keep me"
    );
    assert_eq!(list(root.path()), vec!["mine"]);
}

#[test]
fn an_empty_folder_is_fine() {
    let root = tempfile::tempdir().unwrap();
    let r = kit(root.path(), &[("a.txt", "a")]).commit().unwrap();
    assert_eq!(r.files, vec!["a.txt"]);
    assert_eq!(list(root.path()), vec![MANIFEST, "a.txt"]);
}

#[test]
fn a_failed_write_leaves_the_folder_as_it_was() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("kit");
    kit(&dir, &[("a.txt", "old")]).commit().unwrap();
    // "x" is a file, so "x/y" cannot be written.
    let e = kit(&dir, &[("a.txt", "new"), ("x", "1"), ("x/y", "2")])
        .commit()
        .unwrap_err();
    assert!(matches!(e, KitError::Io { .. }), "{e}");
    assert_eq!(list(&dir), vec![MANIFEST, "a.txt"]);
    assert_eq!(fs::read_to_string(dir.join("a.txt")).unwrap(), "old");
    assert_eq!(list(root.path()), vec!["kit"]);
}

#[test]
fn bad_and_repeated_names_are_refused_before_anything_is_written() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("kit");
    for names in [
        vec!["../escape.txt"],
        vec!["/etc/passwd"],
        vec![""],
        vec![MANIFEST],
        vec!["a.txt", "./a.txt"],
    ] {
        let mut k = KitWriter::new(&dir);
        for n in &names {
            k.add(n, "x");
        }
        let e = k.commit().unwrap_err();
        assert!(
            matches!(e, KitError::BadName { .. } | KitError::Duplicate { .. }),
            "{names:?}: {e}"
        );
        assert!(!dir.exists(), "{names:?}");
    }
}

#[test]
fn a_file_in_place_of_the_folder_is_refused() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("kit");
    fs::write(&dir, "file").unwrap();
    let e = kit(&dir, &[("a.txt", "a")]).commit().unwrap_err();
    assert!(matches!(e, KitError::NotAFolder { .. }), "{e}");
    assert_eq!(list(root.path()), vec!["kit"]);
}

#[cfg(unix)]
#[test]
fn a_symlinked_kit_folder_is_followed_and_kept() {
    let root = tempfile::tempdir().unwrap();
    let real = root.path().join("real");
    fs::create_dir(&real).unwrap();
    let link = root.path().join("link");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    kit(&link, &[("a.txt", "a")]).commit().unwrap();
    kit(&link, &[("b.txt", "b")]).commit().unwrap();
    assert!(fs::symlink_metadata(&link).unwrap().is_symlink());
    assert_eq!(list(&real), vec![MANIFEST, "b.txt"]);
    assert_eq!(list(root.path()), vec!["link", "real"]);
}

#[test]
fn stale_temporary_folders_of_dead_runs_are_removed() {
    if !Path::new("/proc/self").exists() {
        return;
    }
    let root = tempfile::tempdir().unwrap();
    let stale = root.path().join(".kit.wovenfold-4194999-AbCdEf");
    fs::create_dir(&stale).unwrap();
    fs::write(stale.join("half.svg"), "x").unwrap();
    kit(&root.path().join("kit"), &[("a.txt", "a")])
        .commit()
        .unwrap();
    assert_eq!(list(root.path()), vec!["kit"]);
}
