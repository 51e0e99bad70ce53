//! Seam numbers and glue tabs as a folder meets them, read back from the written files.
//!
//! - Every part of every sheet of the default job and of every sample that makes sheets: each
//!   number in the part's etch group appears exactly twice per copy of its net, once on each
//!   side of the same seam, found by mapping the printed number's position back through the
//!   part's placement (recovered from the SVG's own fold dashes) onto `net.json`; numbers are
//!   at least 2.5 mm, touch no fold line, and distinct numbers keep one character height apart.
//! - `net-preview.svg` prints the same numbers, each twice.
//! - Every tab, carried by the seam's isometry onto the face it is glued under, lies inside that
//!   face; tabs glued under one face are disjoint (i_overlay intersection area).

use glam::DVec2;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;
use wovenfold::net::Net;

/// Cap height and label gap as the sheets use them (fractions of the font size).
const CAP: f64 = wovenfold::sheets::compose::CAP_HEIGHT_EM;
const ADVANCE: f64 = wovenfold::sheets::compose::TEXT_ADVANCE_EM;

fn build(args: &[&str], dir: &Path) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_wovenfold"));
    cmd.arg("build").args(args).arg("-o").arg(dir);
    let o = cmd.output().expect("the binary runs");
    assert_eq!(
        o.status.code(),
        Some(0),
        "build {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// A printed text: its content, anchor (text-anchor middle, on the baseline), size, rotation.
#[derive(Debug, Clone)]
struct Text {
    text: String,
    pos: DVec2,
    size: f64,
    deg: f64,
}

impl Text {
    fn along(&self) -> DVec2 {
        DVec2::from_angle(self.deg.to_radians())
    }
    fn tops(&self) -> DVec2 {
        let a = self.along();
        DVec2::new(a.y, -a.x)
    }
    /// Centre of the glyph box (sheet coordinates).
    fn centre(&self) -> DVec2 {
        self.pos + self.tops() * (0.5 * CAP * self.size)
    }
    /// The glyph box, grown by `g` mm.
    fn glyph_box(&self, g: f64) -> [DVec2; 4] {
        let (a, u, c) = (self.along(), self.tops(), self.centre());
        let hw = 0.5 * self.text.chars().count() as f64 * ADVANCE * self.size + g;
        let hh = 0.5 * CAP * self.size + g;
        [
            c - a * hw - u * hh,
            c + a * hw - u * hh,
            c + a * hw + u * hh,
            c - a * hw + u * hh,
        ]
    }
    fn is_number(&self) -> bool {
        let t = self.text.strip_suffix('.').unwrap_or(&self.text);
        !t.is_empty() && t.chars().all(|c| c.is_ascii_digit())
    }
}

fn attr(tag: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let i = tag.find(&key)? + key.len();
    let j = tag[i..].find('"')?;
    Some(tag[i..i + j].to_string())
}

fn num(s: &str) -> f64 {
    s.trim().parse().unwrap_or_else(|_| panic!("number {s:?}"))
}

/// The groups of an SVG by id: texts and paths (as point lists) directly inside them.
fn groups(svg: &str) -> BTreeMap<String, (Vec<Text>, Vec<Vec<DVec2>>)> {
    let mut out: BTreeMap<String, (Vec<Text>, Vec<Vec<DVec2>>)> = BTreeMap::new();
    let mut current: Option<String> = None;
    for line in svg.lines() {
        let l = line.trim();
        if l.starts_with("<g ") {
            current = attr(l, "id");
            if let Some(id) = &current {
                out.entry(id.clone()).or_default();
            }
        } else if l.starts_with("</g>") {
            current = None;
        } else if let Some(id) = &current {
            let g = out.get_mut(id).expect("group entered");
            if l.starts_with("<text ") {
                let open_end = l.find('>').expect("text tag");
                let tag = &l[..open_end];
                let content = &l[open_end + 1..l.rfind("</text>").expect("closed text")];
                let deg = attr(tag, "transform")
                    .map(|t| {
                        let inner = t.trim_start_matches("rotate(").trim_end_matches(')');
                        num(inner.split_whitespace().next().expect("angle"))
                    })
                    .unwrap_or(0.0);
                g.0.push(Text {
                    text: content.to_string(),
                    pos: DVec2::new(
                        num(&attr(tag, "x").expect("x")),
                        num(&attr(tag, "y").expect("y")),
                    ),
                    size: num(&attr(tag, "font-size").expect("font-size")),
                    deg,
                });
            } else if l.starts_with("<path ") {
                let d = attr(l, "d").expect("d");
                let pts: Vec<f64> = d
                    .replace(['M', 'L', 'Z', ','], " ")
                    .split_whitespace()
                    .map(num)
                    .collect();
                g.1.push(pts.chunks(2).map(|c| DVec2::new(c[0], c[1])).collect());
            }
        }
    }
    out
}

/// "warp a0.8 b0.5" -> "warp-a0-8-b0-5" (the sheets' part id form).
fn id_form(name: &str) -> String {
    name.trim()
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect()
}

fn seg_dist(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 {
        ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + d * t)
}

fn inside(p: DVec2, poly: &[DVec2]) -> bool {
    let n = poly.len();
    let mut c = false;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            c = !c;
        }
    }
    c
}

fn cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let o = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0
}

/// Euclidean distance between two convex quadrilaterals (0 when they overlap).
fn box_distance(p: &[DVec2; 4], q: &[DVec2; 4]) -> f64 {
    // Proper crossings only: touching or collinear edges have distance 0 below anyway.
    let strict = |a: DVec2, b: DVec2, c: DVec2, d: DVec2| {
        let o = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
        o(a, b, c) * o(a, b, d) < 0.0 && o(c, d, a) * o(c, d, b) < 0.0
    };
    let overlap = q.iter().any(|c| inside(*c, p))
        || p.iter().any(|c| inside(*c, q))
        || (0..4).any(|k| (0..4).any(|j| strict(p[k], p[(k + 1) % 4], q[j], q[(j + 1) % 4])));
    if overlap {
        return 0.0;
    }
    let mut d = f64::INFINITY;
    for i in 0..4 {
        for k in 0..4 {
            d = d.min(seg_dist(q[k], p[i], p[(i + 1) % 4]));
            d = d.min(seg_dist(p[k], q[i], q[(i + 1) % 4]));
        }
    }
    d
}

/// The placement of a part: sheet = R * (x, -y) + t.
#[derive(Debug, Clone, Copy)]
struct Pose {
    rot: DVec2,
    t: DVec2,
}

impl Pose {
    fn to_net(self, q: DVec2) -> DVec2 {
        let r = DVec2::new(self.rot.x, -self.rot.y).rotate(q - self.t);
        DVec2::new(r.x, -r.y)
    }
}

fn ring_centroid(r: &[DVec2]) -> DVec2 {
    let (mut a, mut c) = (0.0, DVec2::ZERO);
    for i in 0..r.len() {
        let (p, q) = (r[i], r[(i + 1) % r.len()]);
        let w = p.perp_dot(q);
        a += w;
        c += (p + q) * w;
    }
    c / (3.0 * a)
}

/// Recovers a part's pose from its outer cut (centroid) and its fold dashes (rotation: the
/// angle that puts every dash onto a fold or tab hinge of the piece).
fn pose(net: &Net, piece: usize, outer: &[DVec2], dashes: &[(DVec2, DVec2)]) -> Pose {
    let raw = wovenfold::sheets::kerf::piece_outline(&net.pieces[piece]).expect("outline");
    let c_net = ring_centroid(&raw.outer);
    let c_sheet = ring_centroid(outer);
    let mut lines: Vec<(DVec2, DVec2)> = net
        .folds
        .iter()
        .filter(|f| f.piece == piece)
        .map(|f| (f.a, f.b))
        .collect();
    for t in &net.pieces[piece].tabs {
        for c in net
            .cuts
            .iter()
            .filter(|c| c.edge == t.edge && c.face == t.face)
        {
            lines.push((c.a, c.b));
        }
    }
    let score = |ang: f64| -> f64 {
        let rot = DVec2::from_angle(ang);
        let t = c_sheet - rot.rotate(DVec2::new(c_net.x, -c_net.y));
        let p = Pose { rot, t };
        dashes
            .iter()
            .map(|(a, b)| {
                let m = p.to_net(0.5 * (*a + *b));
                lines
                    .iter()
                    .map(|(u, v)| seg_dist(m, *u, *v))
                    .fold(f64::INFINITY, f64::min)
                    .min(5.0)
            })
            .sum::<f64>()
            / dashes.len().max(1) as f64
    };
    let mut best = (f64::INFINITY, 0.0);
    for k in 0..720 {
        let a = (k as f64 * 0.5).to_radians();
        let s = score(a);
        if s < best.0 {
            best = (s, a);
        }
    }
    let mut step = 0.25f64.to_radians();
    while step > 1e-7 {
        for a in [best.1 - step, best.1 + step] {
            let s = score(a);
            if s < best.0 {
                best = (s, a);
            }
        }
        step *= 0.6;
    }
    assert!(
        best.0 < 0.05,
        "piece {piece}: no pose puts the dashes on folds ({})",
        best.0
    );
    let rot = DVec2::from_angle(best.1);
    Pose {
        rot,
        t: c_sheet - rot.rotate(DVec2::new(c_net.x, -c_net.y)),
    }
}

/// Number text -> (side found, seam index) of every printing, per copy of a net.
type Found = BTreeMap<String, Vec<(usize, usize)>>;

/// Checks the numbers of every part of every sheet in `dir` against the nets (`nets`: part id
/// prefix -> net). Returns the numbers checked.
fn check_sheets(dir: &Path, nets: &BTreeMap<String, Net>) -> usize {
    let mut checked = 0;
    let mut sheets: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy().into_owned();
            n.starts_with("sheet-") && n.ends_with(".svg") && !n.contains("back")
        })
        .collect();
    sheets.sort();
    assert!(!sheets.is_empty(), "{}: no sheets", dir.display());
    // (net prefix, copy) -> number text -> [(side found, seam index)]
    let mut seen: BTreeMap<(String, usize), Found> = BTreeMap::new();
    for sheet in &sheets {
        let svg = std::fs::read_to_string(sheet).unwrap();
        let g = groups(&svg);
        for (gid, (texts, paths)) in &g {
            let Some(part) = gid
                .strip_prefix("part-")
                .and_then(|s| s.strip_suffix("-etch"))
            else {
                continue;
            };
            let (prefix, net) = nets
                .iter()
                .filter(|(p, _)| part.starts_with(&format!("{p}-")))
                .max_by_key(|(p, _)| p.len())
                .unwrap_or_else(|| panic!("{}: part {part} of no net", sheet.display()));
            let rest = &part[prefix.len() + 1..];
            let (copy, piece) = match rest.split_once("-p") {
                Some((c, p)) => (num(c) as usize, num(p) as usize - 1),
                None => (num(rest) as usize, 0),
            };
            let get = |layer: &str| g.get(&format!("part-{part}-{layer}")).map(|x| &x.1);
            let outer = &get("outer-cut").expect("outer cut")[0];
            let mut dashes: Vec<(DVec2, DVec2)> = Vec::new();
            for layer in ["fold-mountain", "fold-valley", "tab-hinge"] {
                for p in get(layer).into_iter().flatten() {
                    dashes.push((p[0], p[p.len() - 1]));
                }
            }
            let pose = pose(net, piece, outer, &dashes);
            let seams = &net.seams;
            let numbers: Vec<&Text> = texts.iter().filter(|t| t.is_number()).collect();
            for (i, t) in numbers.iter().enumerate() {
                assert!(t.size >= 2.5 - 1e-9, "{gid}: {:?} is {} mm", t.text, t.size);
                // Clear of fold lines: no dash crosses or enters the glyph box.
                let bx = t.glyph_box(0.0);
                for (a, b) in &dashes {
                    let hit = inside(*a, &bx)
                        || inside(*b, &bx)
                        || (0..4).any(|k| cross(*a, *b, bx[k], bx[(k + 1) % 4]));
                    assert!(!hit, "{gid}: number {:?} touches a fold line", t.text);
                }
                // One character height from every other number (Euclidean box distance).
                for u in &numbers[i + 1..] {
                    let gap = CAP * t.size.max(u.size);
                    let d = box_distance(&t.glyph_box(0.0), &u.glyph_box(0.0));
                    assert!(
                        d >= gap - 2e-3,
                        "{gid}: {:?} and {:?} are {d:.2} mm apart, less than a character height",
                        t.text,
                        u.text
                    );
                }
                // Map the number back onto the net: the seam with this text, the side it is on.
                let k = seams
                    .iter()
                    .position(|s| s.text == t.text)
                    .unwrap_or_else(|| panic!("{gid}: {:?} is no seam's number", t.text));
                let c_sheet = t.centre();
                let leader = paths.iter().find(|p| {
                    p.len() == 2
                        && p.iter().any(|q| {
                            let b = t.glyph_box(0.3);
                            inside(*q, &b)
                        })
                });
                let at = match leader {
                    Some(p) => {
                        let far = if p[0].distance(c_sheet) > p[1].distance(c_sheet) {
                            p[0]
                        } else {
                            p[1]
                        };
                        pose.to_net(far)
                    }
                    None => pose.to_net(c_sheet),
                };
                let side_dist = |side: usize| -> f64 {
                    seams[k].sides[side]
                        .iter()
                        .map(|&ci| &net.cuts[ci])
                        .filter(|c| c.piece == piece)
                        .map(|c| seg_dist(at, c.a, c.b))
                        .fold(f64::INFINITY, f64::min)
                };
                let (d0, d1) = (side_dist(0), side_dist(1));
                let side = if d0 <= d1 { 0 } else { 1 };
                let d = d0.min(d1);
                assert!(
                    d <= 1.5 * t.size,
                    "{gid}: {:?} is {d:.2} mm from its seam's edges",
                    t.text
                );
                // And it stands in that side's face or tab, not across a fold.
                let in_side = leader.is_some()
                    || seams[k].sides[side].iter().any(|&ci| {
                        let c = &net.cuts[ci];
                        let p = &net.pieces[piece];
                        p.faces
                            .iter()
                            .any(|f| f.face == c.face && inside(at, &f.polygon))
                            || p.tabs.iter().any(|tb| {
                                tb.edge == c.edge && tb.face == c.face && inside(at, &tb.polygon)
                            })
                    });
                assert!(
                    in_side,
                    "{gid}: {:?} is not inside its seam side's face or tab",
                    t.text
                );
                seen.entry((prefix.clone(), copy))
                    .or_default()
                    .entry(t.text.clone())
                    .or_default()
                    .push((side, k));
                checked += 1;
            }
        }
    }
    for ((prefix, copy), numbers) in &seen {
        let net = &nets[prefix];
        for s in &net.seams {
            let got = numbers.get(&s.text).cloned().unwrap_or_default();
            let mut sides: Vec<usize> = got.iter().map(|x| x.0).collect();
            sides.sort_unstable();
            assert_eq!(
                sides,
                [0, 1],
                "{} {prefix} #{copy}: seam {:?} printed on sides {sides:?}",
                dir.display(),
                s.text
            );
        }
        assert_eq!(
            numbers.len(),
            net.seams.len(),
            "{prefix} #{copy}: stray numbers"
        );
    }
    checked
}

/// Both sides of every seam chain with a gentle turn, and open edges have no number.
fn check_numbering(net: &Net) {
    let cos = wovenfold::net::seams::RUN_CORNER_DEG.to_radians().cos();
    let dir = |i: usize| (net.cuts[i].b - net.cuts[i].a).normalize();
    for s in &net.seams {
        for side in &s.sides {
            for w in side.windows(2) {
                assert!(net.cuts[w[0]].b.distance(net.cuts[w[1]].a) < 1e-6);
                assert!(
                    dir(w[0]).dot(dir(w[1])) >= cos - 1e-12,
                    "seam {} turns",
                    s.text
                );
            }
        }
    }
    let mut sides: BTreeMap<usize, usize> = BTreeMap::new();
    for c in &net.cuts {
        *sides.entry(c.edge).or_default() += 1;
    }
    for c in &net.cuts {
        assert_eq!(
            c.label == 0,
            sides[&c.edge] == 1,
            "edge {}: label {}",
            c.edge,
            c.label
        );
    }
}

fn preview_numbers(svg: &str) -> BTreeMap<String, usize> {
    let g = groups(svg);
    let mut m = BTreeMap::new();
    for t in &g["labels"].0 {
        *m.entry(t.text.clone()).or_default() += 1;
    }
    m
}

fn read_net(p: &Path) -> Net {
    Net::from_json(&std::fs::read_to_string(p).unwrap()).unwrap()
}

#[test]
fn default_kit_numbers_pair_on_every_part() {
    let dir = tempfile::tempdir().unwrap();
    build(&[], dir.path());
    let net = read_net(&dir.path().join("net.json"));
    assert!(!net.seams.is_empty());
    assert!(net.name.starts_with("warp a0.8 b0.5"), "{}", net.name);
    check_numbering(&net);
    let nets = BTreeMap::from([(id_form(&net.name), net.clone())]);
    let n = check_sheets(dir.path(), &nets);
    assert_eq!(n, 2 * 2 * net.seams.len(), "two copies, two sides per seam");
    let prev =
        preview_numbers(&std::fs::read_to_string(dir.path().join("net-preview.svg")).unwrap());
    for s in &net.seams {
        assert_eq!(prev.get(&s.text), Some(&2), "preview: {}", s.text);
    }
    assert_eq!(prev.len(), net.seams.len());
    // The print profile and the tabs placement keep every pair too.
    let d2 = tempfile::tempdir().unwrap();
    build(&["--labels", "tabs"], d2.path());
    check_sheets(d2.path(), &nets);
}

#[test]
fn sample_kits_numbers_pair_on_every_part() {
    let mut samples: Vec<_> = std::fs::read_dir("samples")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    samples.sort();
    for path in samples {
        let text = std::fs::read_to_string(&path).unwrap();
        if text.contains("[loft]") {
            continue; // stacked slices have no seams (tests/loft_cli.rs builds these samples)
        }
        let dir = tempfile::tempdir().unwrap();
        build(&[path.to_str().unwrap()], dir.path());
        let mut nets = BTreeMap::new();
        if text.contains("[weave]") {
            let nd = dir.path().join("nets");
            let Ok(rd) = std::fs::read_dir(&nd) else {
                continue;
            };
            for e in rd {
                let p = e.unwrap().path();
                if p.extension().is_some_and(|e| e == "json") {
                    let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
                    let net = read_net(&p);
                    check_numbering(&net);
                    nets.insert(id_form(&stem), net);
                }
            }
        } else if dir.path().join("net.json").exists() {
            let net = read_net(&dir.path().join("net.json"));
            check_numbering(&net);
            nets.insert(id_form(&net.name), net);
        }
        let makes_sheets = std::fs::read_dir(dir.path()).unwrap().any(|e| {
            e.unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("sheet-")
        });
        if makes_sheets {
            let n = check_sheets(dir.path(), &nets);
            assert!(n > 0, "{}", path.display());
        }
    }
}

/// Area of the intersection of two polygons (i_overlay).
fn overlap_area(a: &[DVec2], b: &[DVec2]) -> f64 {
    use i_overlay::core::fill_rule::FillRule;
    use i_overlay::core::overlay_rule::OverlayRule;
    use i_overlay::float::single::SingleFloatOverlay;
    let ra: Vec<[f64; 2]> = a.iter().map(|p| [p.x, p.y]).collect();
    let rb: Vec<[f64; 2]> = b.iter().map(|p| [p.x, p.y]).collect();
    let shapes = ra.overlay(&rb, OverlayRule::Intersect, FillRule::NonZero);
    shapes
        .iter()
        .flatten()
        .map(|c| {
            let n = c.len();
            0.5 * (0..n)
                .map(|i| c[i][0] * c[(i + 1) % n][1] - c[(i + 1) % n][0] * c[i][1])
                .sum::<f64>()
        })
        .sum()
}

/// Every tab carried onto its partner face lies inside it; tabs under one face are disjoint.
fn check_tabs(net: &Net, what: &str) {
    let face_poly = |f: usize| {
        net.pieces
            .iter()
            .flat_map(|p| p.faces.iter())
            .find(|x| x.face == f)
            .map(|x| x.polygon.clone())
            .expect("face placed")
    };
    let mut under: BTreeMap<usize, Vec<Vec<DVec2>>> = BTreeMap::new();
    for p in &net.pieces {
        for t in &p.tabs {
            let mine = net
                .cuts
                .iter()
                .find(|c| c.edge == t.edge && c.face == t.face && c.piece == p.id)
                .expect("tab side");
            let other = net
                .cuts
                .iter()
                .find(|c| c.edge == t.edge && !(c.face == t.face && c.piece == p.id))
                .unwrap_or_else(|| panic!("{what}: tab on open edge {}", t.edge));
            // The isometry taking this side's a -> b onto the partner's b -> a.
            let (d0, d1) = (
                (mine.b - mine.a).normalize(),
                (other.a - other.b).normalize(),
            );
            let rot = DVec2::new(d0.dot(d1), d0.perp_dot(d1));
            let carried: Vec<DVec2> = t
                .polygon
                .iter()
                .map(|&q| rot.rotate(q - mine.a) + other.b)
                .collect();
            let g = face_poly(other.face);
            let area = |p: &[DVec2]| 0.5 * wovenfold::unfold::geom2::signed_area2(p);
            let inside_area = overlap_area(&carried, &g);
            let out = area(&carried) - inside_area;
            assert!(
                out <= 1e-6 * area(&carried).max(1.0),
                "{what}: tab on edge {} has {out:.4} mm^2 of {:.2} outside face {}",
                t.edge,
                area(&carried),
                other.face
            );
            let list = under.entry(other.face).or_default();
            for o in list.iter() {
                let ov = overlap_area(&carried, o);
                assert!(
                    ov <= 1e-6,
                    "{what}: tabs under face {} overlap by {ov:.4} mm^2",
                    other.face
                );
            }
            list.push(carried);
        }
    }
}

#[test]
fn tabs_lie_inside_their_partner_faces_and_never_overlap() {
    use wovenfold::unfold::{UnfoldOptions, unfold};
    use wovenfold::{Scheme, Smoothing, Tile, TileParams};
    for (a, b, rounds) in [(0.8, 0.5, 0), (0.8, 0.5, 2), (0.6, 0.9, 1), (1.0, 0.0, 0)] {
        let sm = Smoothing::new(Scheme::Limit, rounds).unwrap();
        let p = TileParams::new(a, b, sm, 50.0).unwrap();
        let t = Tile::new(&p).unwrap();
        let m = t.part_mm(wovenfold::Part::Warp).remove(0).1;
        let u = unfold(&m, &UnfoldOptions::default()).unwrap();
        check_tabs(&u.net, &format!("tile a={a} b={b} x{rounds}"));
        check_numbering(&u.net);
    }
    for name in [
        "cube.obj",
        "icosphere2.obj",
        "spot_control_mesh.obj",
        "fuze.obj",
    ] {
        let path = Path::new("../shared/meshes").join(name);
        let m = wovenfold::mesh::obj::read_obj(&path).unwrap();
        let m = m.scaled(100.0 / m.bounds().map(|(lo, hi)| (hi - lo).max_element()).unwrap());
        let u = unfold(&m, &UnfoldOptions::default()).unwrap();
        check_tabs(&u.net, name);
        check_numbering(&u.net);
    }
}
