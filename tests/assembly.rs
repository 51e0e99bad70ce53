//! The assembly instructions as a builder gets them: `build` of the planar plain, planar twill
//! and cylinder samples (and the default one-tile job) writes `assembly.pdf`; it parses, has
//! its sections (text search), true page sizes (A4 or Letter from the job) and the same bytes
//! on every run. The step pages name the motion, their parts counts add up to the layout's
//! tiles, and the magnets printed on the cover are those of `magnets.json`.

use lopdf::Document;
use std::path::{Path, PathBuf};
use std::process::Command;

fn build(job: Option<&str>, out: &Path) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_wovenfold"));
    cmd.arg("build");
    if let Some(j) = job {
        cmd.arg(j);
    }
    let o = cmd.arg("-o").arg(out).output().expect("the binary runs");
    assert!(
        o.status.success(),
        "{job:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn sample(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("samples")
        .join(name)
        .display()
        .to_string()
}

/// Page sizes (pt) and the text of every page (the strings shown by its content stream).
fn read(pdf: &[u8]) -> (Vec<(f32, f32)>, Vec<String>) {
    let doc = Document::load_mem(pdf).expect("assembly.pdf parses");
    let mut sizes = Vec::new();
    let mut texts = Vec::new();
    for (_, id) in doc.get_pages() {
        let page = doc.get_dictionary(id).unwrap();
        let mb = page.get(b"MediaBox").unwrap().as_array().unwrap();
        let num = |o: &lopdf::Object| o.as_float().unwrap_or_else(|_| o.as_i64().unwrap() as f32);
        sizes.push((num(&mb[2]) - num(&mb[0]), num(&mb[3]) - num(&mb[1])));
        let content = doc.get_page_content(id);
        let ops = lopdf::content::Content::decode(&content).unwrap();
        let mut t = String::new();
        for op in ops.operations {
            if op.operator == "Tj" || op.operator == "TJ" {
                for o in &op.operands {
                    collect(o, &mut t);
                }
                t.push('\n');
            }
        }
        texts.push(t);
    }
    (sizes, texts)
}

fn collect(o: &lopdf::Object, out: &mut String) {
    match o {
        lopdf::Object::String(b, _) => out.push_str(&String::from_utf8_lossy(b)),
        lopdf::Object::Array(a) => a.iter().for_each(|x| collect(x, out)),
        _ => {}
    }
}

/// Checks a kit; returns the text of every page and the folder of the kit.
fn check_kit(
    job: Option<&str>,
    paper: (f32, f32),
    sections: &[&str],
) -> (Vec<String>, tempfile::TempDir) {
    let t = tempfile::tempdir().unwrap();
    let (a, b) = (t.path().join("a"), t.path().join("b"));
    build(job, &a);
    build(job, &b);
    let pdf = std::fs::read(a.join("assembly.pdf")).expect("assembly.pdf written");
    assert_eq!(
        pdf,
        std::fs::read(b.join("assembly.pdf")).unwrap(),
        "{job:?}: byte-identical across runs"
    );
    let (sizes, texts) = read(&pdf);
    assert!(sizes.len() >= 2, "{job:?}: {} pages", sizes.len());
    for (i, s) in sizes.iter().enumerate() {
        assert!(
            (s.0 - paper.0).abs() < 0.01 && (s.1 - paper.1).abs() < 0.01,
            "{job:?} page {}: {s:?} pt, expected {paper:?}",
            i + 1
        );
    }
    let n = texts.len();
    for (i, t) in texts.iter().enumerate() {
        assert!(
            t.contains(&format!("page {} / {n}", i + 1)),
            "{job:?} page {} footer: {t}",
            i + 1
        );
        assert!(
            t.contains("tile a="),
            "{job:?} page {}: the parameters in the footer",
            i + 1
        );
        let name = match job {
            Some(j) => format!(
                "job {}",
                Path::new(j).file_name().unwrap().to_string_lossy()
            ),
            None => "default job".to_string(),
        };
        assert!(t.contains(&name), "{job:?} page {}: no {name:?}", i + 1);
    }
    let all = texts.join("\n");
    for s in sections {
        assert!(all.contains(s), "{job:?}: no {s:?} in the PDF");
    }
    (texts, t)
}

/// The text of the pages as one string, wrapped lines joined again.
fn flat(texts: &[String]) -> String {
    texts.join(" ").replace('\n', " ")
}

/// The sum of the parts counts of the steps ("Parts of this step: ... = N tiles") and the
/// number of steps.
fn parts_total(texts: &[String]) -> (usize, usize) {
    let all = flat(texts);
    let mut total = 0;
    let mut steps = 0;
    for part in all.split("Parts of this step: ").skip(1) {
        let after = part.split(" = ").nth(1).expect("a count");
        let n: usize = after.split(' ').next().unwrap().parse().expect("a number");
        total += n;
        steps += 1;
    }
    (total, steps)
}

fn json(dir: &Path, name: &str) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join(name)).expect(name)).expect(name)
}

/// The step pages add up to the layout and the cover's magnets are `magnets.json`'s.
fn check_steps_and_magnets(texts: &[String], dir: &Path, motion: &str) {
    let tiles = json(dir, "placements.json")["tiles"]
        .as_array()
        .unwrap()
        .len();
    let (total, steps) = parts_total(texts);
    assert!(steps >= 2, "{steps} steps");
    assert_eq!(total, tiles, "the steps' parts add up to the tiles");
    let all = flat(texts);
    assert_eq!(
        all.matches(&format!("Motion: {motion}")).count(),
        steps,
        "every step names its motion"
    );
    let magnets = json(dir, "magnets.json")["magnets"]
        .as_array()
        .unwrap()
        .len();
    assert!(magnets > 0);
    assert!(
        all.contains(&format!("magnets: {magnets} neodymium disc magnets")),
        "the cover's magnet count is magnets.json's ({magnets})"
    );
    assert!(all.contains(&format!("This object uses {magnets} neodymium")));
    assert!(!all.contains("not computed"), "no magnets left uncomputed");
    assert!(all.contains("pole that must face OUT"));
    assert!(all.contains("Find the poles with a test magnet"));
}

const A4: (f32, f32) = (595.2756, 841.8898);
const LETTER: (f32, f32) = (612.0, 792.0);

#[test]
fn plain_slab_instructions() {
    let (texts, dir) = check_kit(
        Some(&sample("plain-slab.toml")),
        A4,
        &[
            "Assembly instructions: planar plain weave, 4 x 4 cells",
            "Bill of materials",
            "Print-scale check",
            "Contents",
            "Folding tile A (32 copies)",
            "Fold order",
            "closes the tile",
            "Pattern map",
            "Step 1 of 8: row 0, the tiles that lie under",
            "Step 8 of 8: row 3, the tiles that lie over",
            "Motion: lower each tile straight down onto its place",
            "Magnets",
            "Safety",
            "job plain-slab.toml",
            "magnets 6 x 2 mm",
        ],
    );
    check_steps_and_magnets(
        &texts,
        &dir.path().join("a"),
        "lower each tile straight down",
    );
    // Every step lists its parts: a 4-column row adds 4 under tiles, then 4 over tiles.
    let all = flat(&texts);
    assert_eq!(
        all.matches("Parts of this step: 4 x tile A = 4 tiles")
            .count(),
        8
    );
}

#[test]
fn twill_slab_instructions() {
    let (texts, dir) = check_kit(
        Some(&sample("twill-slab.toml")),
        A4,
        &[
            "twill",
            "Pattern map",
            "Step 1 of",
            "Folding tile A",
            "Bill of materials",
        ],
    );
    check_steps_and_magnets(
        &texts,
        &dir.path().join("a"),
        "lower each tile straight down",
    );
}

#[test]
fn cylinder_instructions() {
    let (texts, dir) = check_kit(
        Some(&sample("cylinder-plain.toml")),
        A4,
        &[
            "cylinder",
            "Folding tile A",
            "Folding tile D",
            "Pattern map (the cylinder unrolled)",
            "ring 0",
            "Step 1 of 4: ring 0, the inside (under) tiles",
            "Tile D: 4 pockets",
        ],
    );
    check_steps_and_magnets(
        &texts,
        &dir.path().join("a"),
        "push each tile straight in towards the axis",
    );
    // The default radius (square cells: 40 / (2 tan(pi / 8)) = 48.28 mm) to 0.01 mm, as a
    // builder measures it.
    let r = 40.0 / (2.0 * (std::f64::consts::PI / 8.0).tan());
    assert!(
        flat(&texts).contains(&format!("radius {r:.2} mm (axis to cell centres)")),
        "{}",
        flat(&texts)
    );
}

#[test]
fn kits_without_magnets_say_so() {
    let t = tempfile::tempdir().unwrap();
    let src = std::fs::read_to_string(sample("plain-slab.toml")).unwrap();
    let job = t.path().join("no-magnets.toml");
    std::fs::write(&job, src.replace("[weave]", "[weave]\nmagnets = false")).unwrap();
    let out = t.path().join("kit");
    build(Some(job.to_str().unwrap()), &out);
    assert!(!out.join("magnets.json").exists());
    let (_, texts) = read(&std::fs::read(out.join("assembly.pdf")).unwrap());
    let all = flat(&texts);
    assert!(
        all.contains("magnets: none; this kit was made without magnets"),
        "{all}"
    );
    assert!(all.contains("No magnets: this kit was made without magnets"));
    assert!(!all.contains("Glue the magnets into their pockets"));
    assert!(all.contains("no magnets"), "the footer says so");
    // The steps say what a tile meets, not "its magnets".
    assert!(!all.contains("its magnets meet"), "{all}");
    assert!(all.contains("it meets the"), "{all}");
}

#[test]
fn default_job_gets_a_folding_guide() {
    let (texts, _dir) = check_kit(
        None,
        A4,
        &[
            "Folding guide",
            "Fold order",
            "closes the tile",
            "Print-scale check",
        ],
    );
    let all = texts.join("\n");
    assert!(!all.contains("Pattern map"), "no weave, no map");
}

#[test]
fn letter_jobs_print_on_letter() {
    check_kit(
        Some(&sample("print-letter.toml")),
        LETTER,
        &["Folding guide"],
    );
}

/// The job text of a one-tile kit.
fn one_tile_job(dir: &Path, body: &str) -> String {
    let p = dir.join("job.toml");
    std::fs::write(&p, body).unwrap();
    p.display().to_string()
}

#[test]
fn the_folding_guide_follows_a_net_split_to_fit_the_sheet() {
    // A 100 mm cell does not fit US Letter in one piece: the sheets cut it into pieces along
    // folds, with new seams. The guide must count those pieces, say to join them and list
    // every seam the sheets number, each once, and the cover count the seams, not the edges.
    let jobs = tempfile::tempdir().unwrap();
    let job = one_tile_job(
        jobs.path(),
        "[tile]\na = 0.7\nb = 0.4\nsize_mm = 100.0\n[sheets]\nsheet = \"Letter\"\n",
    );
    let dir = tempfile::tempdir().unwrap();
    build(Some(&job), dir.path());
    let net: serde_json::Value = json(dir.path(), "net.json");
    let original_seams = net["seams"].as_array().unwrap().len();
    let summary = json(dir.path(), "summary.json");
    let notes = summary["sheets"]["notes"].to_string();
    assert!(notes.contains("split along"), "{notes}");
    let (_, texts) = read(&std::fs::read(dir.path().join("assembly.pdf")).unwrap());
    let all = flat(&texts);
    let pieces: usize = all
        .split("each tile is ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .expect("a piece count");
    assert!(pieces > 1, "{all}");
    let split_seams = pieces - 1;
    assert!(
        all.contains(&format!("First join the {pieces} pieces")),
        "{all}"
    );
    // Every seam number, the split seams' too, in the list of lengths exactly once.
    let lengths = all.split("Seam lengths").nth(1).expect("seam lengths");
    for n in 1..=original_seams + split_seams {
        let text = wovenfold::net::match_text(n);
        let hits = lengths.matches(&format!(" {text}: ")).count();
        assert_eq!(hits, 1, "seam {text} listed {hits} times: {lengths}");
    }
    assert!(
        all.contains(&format!(
            "for {} seams in all",
            2 * (original_seams + split_seams)
        )),
        "{all}"
    );
}

#[test]
fn the_folding_guide_gives_whole_seam_lengths_of_a_smoothed_tile() {
    // A smoothed tile's seams are runs of many cut edges: the guide's length is the run's,
    // and the cover counts seams (runs), not cut edges.
    let jobs = tempfile::tempdir().unwrap();
    let job = one_tile_job(
        jobs.path(),
        "[tile]\na = 0.9\nb = 0.6\nsmooth = 3\nsize_mm = 50.0\n",
    );
    let dir = tempfile::tempdir().unwrap();
    build(Some(&job), dir.path());
    let net = wovenfold::net::Net::from_json(
        &std::fs::read_to_string(dir.path().join("net.json")).unwrap(),
    )
    .unwrap();
    assert!(
        net.cuts.len() / 2 > net.seams.len(),
        "runs of several edges"
    );
    let (_, texts) = read(&std::fs::read(dir.path().join("assembly.pdf")).unwrap());
    let all = flat(&texts);
    let lengths = all.split("Seam lengths").nth(1).expect("seam lengths");
    for s in &net.seams {
        let want = format!(" {}: {:.0} mm", s.text, s.length_mm(&net.cuts));
        assert!(lengths.contains(&want), "{want:?} not in {lengths}");
    }
    assert!(
        all.contains(&format!("for {} seams in all", 2 * net.seams.len())),
        "{all}"
    );
}

#[test]
fn rejoined_pieces_lie_where_the_unfolder_put_their_faces() {
    use wovenfold::assembly::fold::rejoin_pieces;
    use wovenfold::unfold::{UnfoldOptions, split::split_to_fit, unfold};
    let p = wovenfold::TileParams {
        size_mm: 100.0,
        ..wovenfold::TileParams::default()
    };
    let tile = wovenfold::Tile::new(&p).unwrap();
    let net = unfold(&tile.scaled(), &UnfoldOptions::default())
        .unwrap()
        .net;
    let mut split = net.clone();
    // Fit a 200 x 200 mm box: the ~270 mm wide net must be cut.
    let fits = |pc: &wovenfold::net::Piece| {
        let pts: Vec<_> = pc.faces.iter().flat_map(|f| f.polygon.iter()).collect();
        let span = |k: fn(&glam::DVec2) -> f64| {
            let v: Vec<f64> = pts.iter().map(|q| k(q)).collect();
            v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
        };
        span(|q| q.x) < 200.0 && span(|q| q.y) < 200.0
    };
    let r = split_to_fit(&mut split, &fits);
    assert!(!r.seams.is_empty() && split.pieces.len() > 1);
    let place = |n: &wovenfold::net::Net, face: usize| {
        n.pieces
            .iter()
            .flat_map(|p| p.faces.iter())
            .find(|f| f.face == face)
            .unwrap()
            .polygon
            .clone()
    };
    // Laid out apart, some piece has moved away from its place.
    let moved = |n: &wovenfold::net::Net| {
        n.pieces
            .iter()
            .flat_map(|p| p.faces.iter())
            .map(|f| {
                f.polygon
                    .iter()
                    .zip(place(&net, f.face))
                    .map(|(a, b)| a.distance(b))
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max)
    };
    assert!(moved(&split) > 1.0, "the split pieces are laid out apart");
    let back = rejoin_pieces(&split, &net);
    assert_eq!(back.pieces.len(), split.pieces.len());
    assert!(moved(&back) < 1e-6, "rejoined: {}", moved(&back));
    // Both sides of every split seam meet again, end to end.
    for s in &r.seams {
        let sides: Vec<_> = back.cuts.iter().filter(|c| c.edge == s.edge).collect();
        assert_eq!(sides.len(), 2);
        assert!(sides[0].a.distance(sides[1].b) < 1e-6 && sides[0].b.distance(sides[1].a) < 1e-6);
    }
}
