//! Wavefront OBJ import and export: owns [`read_obj`], [`read_obj_str`], [`write_obj`] and the
//! typed [`ObjError`].
//!
//! # Reading
//!
//! Only geometry is read: vertex positions (`v`, f64) and polygon faces (`f`), kept as n-gons
//! with the file's vertex indices, in file order. Nothing is triangulated, no vertex is
//! duplicated or merged, and unused vertices are kept, so vertex `i` of the mesh is the `i`-th
//! `v` record of the file. All objects and groups (`o`, `g`, `usemtl`) of a file end up in one
//! [`Mesh`] that shares vertices across them, as the file does. Texture coordinates, normals,
//! polylines (`l`), points (`p`) and materials are ignored: a missing `.mtl` file or texture is
//! not an error. Every face gets [`FaceKind::Other`](super::FaceKind::Other).
//!
//! The text is parsed by `tobj` (with `single_index: false, triangulate: false`), after a pre-pass
//! of our own over the face records. The pre-pass exists because `tobj`
//! - compacts vertices per object (a vertex shared by two groups would be duplicated, which
//!   breaks adjacency) and renumbers them in order of first use,
//! - silently drops faces with one or two vertices,
//! - reports an out-of-range index without saying where, and
//! - can overflow (a panic in debug builds) on an out-of-range relative texture or normal index.
//!
//! The pre-pass resolves relative (negative) indices, checks every position index and the
//! vertex count of every face with file line numbers as evidence, and hands `tobj` only the
//! `v` records and faces rewritten with absolute position indices.
//!
//! Before that the text is normalised ([`crate::text::normalize`]): a UTF-8 byte order mark
//! is dropped and CR LF or lone CR line endings read as LF, so files from any editor parse the
//! same. Coordinates must be finite and within [`MAX_COORDINATE`] (a number too large for f64
//! reads as out of range, not as a mesh with infinite areas).
//!
//! # Writing
//!
//! [`write_obj`] produces deterministic text: fixed 9-decimal coordinates, one `o` block per
//! object, each object with its own vertices.

use super::Mesh;
use std::fmt::Write as _;
use std::path::Path;

/// Largest coordinate magnitude accepted in an OBJ file, in the file's units. Far beyond any
/// real model in any unit (1e12 mm is a million km), it keeps squared lengths, areas and
/// volumes (up to 1e36) far from f64 overflow, so every measurement of a mesh that was read is
/// finite.
pub const MAX_COORDINATE: f64 = 1e12;

/// Why an OBJ file could not be read. Every variant names the file (`path`, `"<string>"` for
/// [`read_obj_str`]) and carries the evidence; line numbers are 1-based, face and vertex numbers
/// 0-based in file order.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObjError {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {message}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// The text is not valid OBJ (reported by `tobj`, or by the face pre-pass with a line).
    #[error("{path}: OBJ parse error: {message}")]
    Parse {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// The file has no faces.
    #[error("{path}: the file has no faces")]
    Empty {
        /// The file.
        path: String,
    },
    /// A face refers to a vertex that does not exist.
    #[error(
        "{path}: face {face} (line {line}) refers to vertex index {index}, but the file has \
         {vertices} vertices"
    )]
    IndexOutOfRange {
        /// The file.
        path: String,
        /// The face (0-based, in file order).
        face: usize,
        /// The line of the face record (1-based).
        line: usize,
        /// The index as written in the file (1-based, or negative for a relative index).
        index: i64,
        /// The number of vertices in the file.
        vertices: usize,
    },
    /// A vertex has a NaN coordinate (an infinite one is [`ObjError::OutOfRange`]).
    #[error(
        "{path}: vertex {vertex} (line {line}) has a non-finite coordinate ({}, {}, {})",
        position[0],
        position[1],
        position[2]
    )]
    NonFinite {
        /// The file.
        path: String,
        /// The vertex (0-based).
        vertex: usize,
        /// The line of the vertex record (1-based).
        line: usize,
        /// The coordinates as read.
        position: [f64; 3],
    },
    /// A vertex has a coordinate beyond [`MAX_COORDINATE`] (or too large for f64 at all).
    #[error(
        "{path}: vertex {vertex} (line {line}) has coordinate {value}, out of range: allowed \
         -1e12 <= coordinate <= 1e12"
    )]
    OutOfRange {
        /// The file.
        path: String,
        /// The vertex (0-based).
        vertex: usize,
        /// The line of the vertex record (1-based).
        line: usize,
        /// The coordinate, shown short (`1e308`, `inf` for an overflow).
        value: String,
    },
    /// A face has fewer than three vertices.
    #[error("{path}: face {face} (line {line}) has {count} vertices, at least 3 are needed")]
    TooFewVertices {
        /// The file.
        path: String,
        /// The face (0-based, in file order).
        face: usize,
        /// The line of the face record (1-based).
        line: usize,
        /// Its number of vertices.
        count: usize,
    },
}

/// Reads an OBJ file into one mesh (see the module documentation for what is kept).
///
/// Errors: the file cannot be read, is not valid OBJ, has no faces, has a face with fewer than
/// three vertices or an index out of range, or a non-finite coordinate. Bytes that are not
/// UTF-8 are replaced (they can only matter in comments and names).
pub fn read_obj(path: &Path) -> Result<Mesh, ObjError> {
    let shown = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ObjError::Io {
        path: shown.clone(),
        message: e.to_string(),
    })?;
    parse(&String::from_utf8_lossy(&bytes), &shown)
}

/// Reads OBJ text into one mesh, like [`read_obj`]; errors name the file `"<string>"`.
pub fn read_obj_str(text: &str) -> Result<Mesh, ObjError> {
    parse(text, "<string>")
}

/// Writes meshes as OBJ text: every line of `header` as a `# ` comment, then per object an
/// `o NAME` line, its vertices (`v x y z`, 9 decimals, negative zero printed as zero) and its
/// faces (`f i j k ...`, 1-based, offset by the vertices of the objects before it). Objects do
/// not share vertices. Whitespace in a name is replaced by `_`, an empty name by `unnamed`.
/// The output depends only on the input (deterministic); non-finite coordinates are written as
/// Rust prints them and will not read back.
pub fn write_obj(objects: &[(&str, &Mesh)], header: &str) -> String {
    let mut s = String::new();
    for line in header.lines() {
        let line = line.trim_end();
        if line.is_empty() {
            s.push_str("#\n");
        } else {
            let _ = writeln!(s, "# {line}");
        }
    }
    let mut offset = 0usize;
    for (name, mesh) in objects {
        let _ = writeln!(s, "o {}", object_name(name));
        for p in &mesh.positions {
            let _ = writeln!(s, "v {} {} {}", fixed9(p.x), fixed9(p.y), fixed9(p.z));
        }
        for face in &mesh.faces {
            s.push('f');
            for &v in face {
                let _ = write!(s, " {}", offset.saturating_add(v).saturating_add(1));
            }
            s.push('\n');
        }
        offset = offset.saturating_add(mesh.positions.len());
    }
    s
}

/// The mesh with every face that is not convex split into convex pieces
/// ([`super::stl::convex_pieces`], in the face's plane, same orientation; a piece keeps its
/// face's kind). Vertices are unchanged; convex faces keep their loop, split faces are
/// replaced in place by their pieces, so the area and the closed surface stay the same.
pub fn convex_faces(mesh: &Mesh) -> Mesh {
    let mut out = Mesh {
        positions: mesh.positions.clone(),
        faces: Vec::with_capacity(mesh.faces.len()),
        kinds: Vec::with_capacity(mesh.faces.len()),
    };
    for (f, face) in mesh.faces.iter().enumerate() {
        let kind = mesh.kinds.get(f).copied().unwrap_or(super::FaceKind::Other);
        if face.iter().any(|&v| v >= mesh.positions.len()) {
            out.faces.push(face.clone());
            out.kinds.push(kind);
            continue;
        }
        let pts: Vec<_> = face.iter().map(|&v| mesh.positions[v]).collect();
        for piece in super::stl::convex_pieces(&pts) {
            out.faces.push(piece.iter().map(|&c| face[c]).collect());
            out.kinds.push(kind);
        }
    }
    out
}

/// [`write_obj`] of the meshes with convex faces only ([`convex_faces`]): importers that
/// fan-triangulate polygons (most do) read the right surface. Used for the tile meshes; the
/// net's `net.obj` keeps the unfolded faces whole, since the net's face indices refer to it.
pub fn write_obj_convex(objects: &[(&str, &Mesh)], header: &str) -> String {
    let convex: Vec<Mesh> = objects.iter().map(|(_, m)| convex_faces(m)).collect();
    let refs: Vec<(&str, &Mesh)> = objects
        .iter()
        .zip(&convex)
        .map(|((n, _), m)| (*n, m))
        .collect();
    write_obj(&refs, header)
}

/// An object name usable after `o `: one word, never empty.
fn object_name(name: &str) -> String {
    let cleaned: String = name
        .trim()
        .chars()
        .map(|c| {
            if c.is_whitespace() || c.is_control() {
                '_'
            } else {
                c
            }
        })
        .collect();
    if cleaned.is_empty() {
        "unnamed".to_owned()
    } else {
        cleaned
    }
}

/// A coordinate with 9 fixed decimals; values that round to zero print as `0.000000000`.
fn fixed9(x: f64) -> String {
    let s = format!("{x:.9}");
    if s == "-0.000000000" {
        "0.000000000".to_owned()
    } else {
        s
    }
}

/// Shortens a token for an error message (it may come from arbitrary input).
fn shown_token(tok: &str) -> String {
    const MAX: usize = 40;
    if tok.chars().count() <= MAX {
        tok.to_owned()
    } else {
        let mut t: String = tok.chars().take(MAX).collect();
        t.push_str("...");
        t
    }
}

/// The result of the pre-pass: the text handed to `tobj` and the evidence needed afterwards.
struct Prepared {
    /// Only `v` records and faces with absolute position indices, after a first face that
    /// lists every vertex in order (so that `tobj` keeps the file's vertex numbering).
    text: String,
    /// The line (1-based) of each `v` record.
    vertex_lines: Vec<usize>,
    /// The number of faces.
    faces: usize,
}

/// The pre-pass over the text: resolves and checks face indices (see the module docs).
fn prepare(text: &str, path: &str) -> Result<Prepared, ObjError> {
    struct Corner {
        face: usize,
        line: usize,
        raw: i64,
        resolved: i64,
    }
    let mut vertex_lines = Vec::new();
    let mut vertex_text = String::new();
    let mut faces: Vec<Vec<i64>> = Vec::new();
    let mut corners: Vec<Corner> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let lineno = i + 1;
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                vertex_lines.push(lineno);
                vertex_text.push_str(line);
                vertex_text.push('\n');
            }
            Some("f") => {
                let face = faces.len();
                let mut loop_ = Vec::new();
                for tok in words {
                    let parse_err = || ObjError::Parse {
                        path: path.to_owned(),
                        message: format!(
                            "line {lineno}: bad face vertex '{}' (expected v, v/vt, v//vn or \
                             v/vt/vn with integer indices)",
                            shown_token(tok)
                        ),
                    };
                    let parts: Vec<&str> = tok.split('/').collect();
                    if parts.len() > 3 {
                        return Err(parse_err());
                    }
                    for p in &parts[1..] {
                        if !p.is_empty() && p.parse::<i64>().is_err() {
                            return Err(parse_err());
                        }
                    }
                    let raw: i64 = parts[0].parse().map_err(|_| parse_err())?;
                    let count = i64::try_from(vertex_lines.len()).unwrap_or(i64::MAX);
                    let resolved = if raw < 0 {
                        count.saturating_add(raw)
                    } else {
                        raw.saturating_sub(1)
                    };
                    corners.push(Corner {
                        face,
                        line: lineno,
                        raw,
                        resolved,
                    });
                    loop_.push(resolved);
                }
                if loop_.len() < 3 {
                    return Err(ObjError::TooFewVertices {
                        path: path.to_owned(),
                        face,
                        line: lineno,
                        count: loop_.len(),
                    });
                }
                faces.push(loop_);
            }
            // Everything else (vt, vn, l, p, o, g, s, usemtl, mtllib, comments, unknown
            // statements) does not contribute to the geometry.
            _ => {}
        }
    }
    if faces.is_empty() {
        return Err(ObjError::Empty {
            path: path.to_owned(),
        });
    }
    let n = vertex_lines.len();
    let n_i64 = i64::try_from(n).unwrap_or(i64::MAX);
    if let Some(c) = corners
        .iter()
        .find(|c| c.resolved < 0 || c.resolved >= n_i64)
    {
        return Err(ObjError::IndexOutOfRange {
            path: path.to_owned(),
            face: c.face,
            line: c.line,
            index: c.raw,
            vertices: n,
        });
    }
    // n >= 1 here: there is a face and all its indices are in range.
    let mut out = String::with_capacity(vertex_text.len() + 8 * corners.len() + 8 * n);
    out.push('f');
    for v in 1..=n.max(3) {
        let _ = write!(out, " {}", if v <= n { v } else { 1 });
    }
    out.push('\n');
    out.push_str(&vertex_text);
    for f in &faces {
        out.push('f');
        for &v in f {
            let _ = write!(out, " {}", v + 1);
        }
        out.push('\n');
    }
    Ok(Prepared {
        text: out,
        vertex_lines,
        faces: faces.len(),
    })
}

/// Parses OBJ text; `path` is only used in error messages.
fn parse(text: &str, path: &str) -> Result<Mesh, ObjError> {
    let text = crate::text::normalize(text);
    let prepared = prepare(&text, path)?;
    let parse_err = |message: String| ObjError::Parse {
        path: path.to_owned(),
        message,
    };
    let options = tobj::LoadOptions {
        single_index: false,
        triangulate: false,
        ignore_points: true,
        ignore_lines: true,
    };
    // Materials are never loaded: the pre-pass removed `mtllib`, and the loader ignores any.
    let (models, _materials) = tobj::load_obj_buf(&mut prepared.text.as_bytes(), &options, |_| {
        Ok(Default::default())
    })
    .map_err(|e| parse_err(e.to_string()))?;

    let mut positions = Vec::new();
    let mut faces: Vec<Vec<usize>> = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let offset = positions.len();
        if m.positions.len() % 3 != 0 {
            return Err(parse_err("tobj returned a partial position".to_owned()));
        }
        positions.extend(
            m.positions
                .chunks_exact(3)
                .map(|c| glam::DVec3::new(c[0], c[1], c[2])),
        );
        let arities: Vec<usize> = if m.face_arities.is_empty() {
            vec![3; m.indices.len() / 3]
        } else {
            m.face_arities.iter().map(|&a| a as usize).collect()
        };
        let mut start = 0usize;
        for a in arities {
            let end = start.saturating_add(a);
            let Some(idx) = m.indices.get(start..end) else {
                return Err(parse_err("tobj returned a truncated face".to_owned()));
            };
            faces.push(idx.iter().map(|&i| offset + i as usize).collect());
            start = end;
        }
    }
    // The first face is the pre-pass's list of all vertices.
    if faces.is_empty() {
        return Err(ObjError::Empty {
            path: path.to_owned(),
        });
    }
    faces.remove(0);
    let n = prepared.vertex_lines.len();
    if positions.len() != n || faces.len() != prepared.faces {
        return Err(parse_err(format!(
            "tobj read {} vertices and {} faces where the file has {} and {}",
            positions.len(),
            faces.len(),
            n,
            prepared.faces
        )));
    }
    if faces.iter().flatten().any(|&v| v >= n) {
        return Err(parse_err("tobj returned an index out of range".to_owned()));
    }
    if let Some((vertex, p)) = positions.iter().enumerate().find(|(_, p)| p.is_nan()) {
        return Err(ObjError::NonFinite {
            path: path.to_owned(),
            vertex,
            line: prepared.vertex_lines[vertex],
            position: p.to_array(),
        });
    }
    // NaN is gone; an infinity (an overflowing literal such as 1e400) is beyond any bound.
    let beyond = |x: f64| x.abs() > MAX_COORDINATE;
    if let Some((vertex, p)) = positions
        .iter()
        .enumerate()
        .find(|(_, p)| p.to_array().into_iter().any(beyond))
    {
        let value = p.to_array().into_iter().find(|&x| beyond(x)).unwrap_or(0.0);
        return Err(ObjError::OutOfRange {
            path: path.to_owned(),
            vertex,
            line: prepared.vertex_lines[vertex],
            value: crate::params::show_number(value),
        });
    }
    Ok(Mesh::new(positions, faces))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use proptest::prelude::*;

    fn cube() -> Mesh {
        Mesh::cube(1.0)
    }

    /// A non-convex hexagon (vertices deliberately not in first-use order) plus an unused
    /// vertex, with awkward coordinates.
    fn odd_mesh() -> Mesh {
        Mesh::new(
            vec![
                DVec3::new(1.0 / 3.0, -0.0, 1e-12),
                DVec3::new(-2.5, 1234.567891234, -7.0),
                DVec3::new(2.0, 1.0, 0.0),
                DVec3::new(9.0, 9.0, 9.0), // unused
                DVec3::new(0.0, 2.0, 0.0),
                DVec3::new(1.0, 1.0, 0.0),
                DVec3::new(0.0, 0.0, 0.0),
            ],
            vec![vec![6, 0, 2, 5, 4], vec![1, 2, 0]],
        )
    }

    /// Area of every face as an importer that fan-triangulates from each face's first corner
    /// reads it.
    fn fan_area(m: &Mesh) -> f64 {
        m.faces
            .iter()
            .map(|f| {
                (1..f.len() - 1)
                    .map(|i| {
                        let (a, b, c) =
                            (m.positions[f[0]], m.positions[f[i]], m.positions[f[i + 1]]);
                        0.5 * (b - a).cross(c - a).length()
                    })
                    .sum::<f64>()
            })
            .sum()
    }

    #[test]
    fn tile_meshes_are_written_with_convex_faces() {
        use crate::mesh::metrics::polygon_area;
        use crate::{Part, Scheme, Smoothing, Tile, TileParams};
        let smooth = TileParams::new(0.8, 0.5, Smoothing::new(Scheme::Limit, 2).unwrap(), 50.0);
        for params in [TileParams::default(), smooth.unwrap()] {
            let tile = Tile::new(&params).unwrap();
            for (name, mesh) in tile.part_mm(Part::Cell) {
                let area: f64 = (0..mesh.faces.len())
                    .map(|f| polygon_area(&mesh.face_points(f)))
                    .sum();
                let text = write_obj_convex(&[(name, &mesh)], "t");
                let back = read_obj_str(&text).unwrap();
                assert_eq!(back.positions.len(), mesh.positions.len());
                for f in 0..back.faces.len() {
                    assert!(
                        crate::mesh::stl::is_convex_face(&back.face_points(f)),
                        "{name}: face {f} {:?} is not convex",
                        back.faces[f]
                    );
                }
                let fan = fan_area(&back);
                assert!((fan - area).abs() < 1e-6 * area, "{name}: {fan} vs {area}");
                // The n-gon file is what importers misread (the defect this guards against).
                let ngon = read_obj_str(&write_obj(&[(name, &mesh)], "t")).unwrap();
                assert!(fan_area(&ngon) > area * 1.01, "{name}: n-gons read right?");
                let closed = back.check(&crate::mesh::CheckOptions::default());
                assert!(closed.is_clean(), "{name}: {}", closed.summary());
            }
        }
    }

    fn shared(name: &str) -> std::path::PathBuf {
        Path::new("../shared/meshes").join(name)
    }

    #[test]
    fn round_trip_preserves_faces_and_positions() {
        let a = cube();
        let b = odd_mesh();
        let text = write_obj(&[("cube", &a), ("odd one", &b)], "test\n\nsecond line");
        let m = read_obj_str(&text).expect("round trip");
        assert_eq!(m.positions.len(), a.positions.len() + b.positions.len());
        let mut faces = a.faces.clone();
        let off = a.positions.len();
        faces.extend(b.faces.iter().map(|f| f.iter().map(|v| v + off).collect()));
        assert_eq!(m.faces, faces);
        for (p, q) in m
            .positions
            .iter()
            .zip(a.positions.iter().chain(&b.positions))
        {
            assert!((*p - *q).abs().max_element() < 1e-9, "{p} vs {q}");
        }
        assert!(m.kinds.iter().all(|k| *k == super::super::FaceKind::Other));
        assert_eq!(m.kinds.len(), m.faces.len());
    }

    #[test]
    fn write_format_is_fixed() {
        let m = Mesh::new(
            vec![
                DVec3::new(-0.0, -1e-12, 1.5),
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(0.0, 1.0, -2.0),
            ],
            vec![vec![0, 1, 2]],
        );
        let text = write_obj(&[("a b", &m), ("", &m)], "wovenfold\nline 2");
        let expected = "# wovenfold\n# line 2\n\
            o a_b\n\
            v 0.000000000 0.000000000 1.500000000\n\
            v 1.000000000 0.000000000 0.000000000\n\
            v 0.000000000 1.000000000 -2.000000000\n\
            f 1 2 3\n\
            o unnamed\n\
            v 0.000000000 0.000000000 1.500000000\n\
            v 1.000000000 0.000000000 0.000000000\n\
            v 0.000000000 1.000000000 -2.000000000\n\
            f 4 5 6\n";
        assert_eq!(text, expected);
        assert_eq!(
            text,
            write_obj(&[("a b", &m), ("", &m)], "wovenfold\nline 2")
        );
    }

    #[test]
    fn reads_shared_meshes_with_documented_counts() {
        // (file, faces, vertices, triangles, quads, pentagons), counted in the files.
        // SOURCES.md says "160 quads + 20 tris" for spot_control_mesh: it is 160 quads,
        // 16 pentagons and 4 triangles.
        let expected = [
            ("cube.obj", 6, 8, 0, 6, 0),
            ("icosphere1.obj", 80, 42, 80, 0, 0),
            ("icosphere2.obj", 320, 162, 320, 0, 0),
            ("spot_control_mesh.obj", 180, 188, 4, 160, 16),
            ("spot_quadrangulated.obj", 2928, 2930, 0, 2928, 0),
            ("fuze.obj", 1000, 502, 1000, 0, 0),
        ];
        for (name, faces, vertices, tris, quads, pentagons) in expected {
            let m = read_obj(&shared(name)).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(m.face_count(), faces, "{name}");
            assert_eq!(m.vertex_count(), vertices, "{name}");
            let arity = |k: usize| m.faces.iter().filter(|f| f.len() == k).count();
            assert_eq!(
                (arity(3), arity(4), arity(5)),
                (tris, quads, pentagons),
                "{name}"
            );
        }
        // cube.obj is a 100 mm cube in metres, centred at the origin.
        let cube = read_obj(&shared("cube.obj")).unwrap_or_else(|e| panic!("{e}"));
        let (lo, hi) = cube.bounds().expect("vertices");
        assert!((lo + DVec3::splat(0.05)).abs().max_element() < 1e-12);
        assert!((hi - DVec3::splat(0.05)).abs().max_element() < 1e-12);
        assert!((cube.volume() - 0.001).abs() < 1e-12);
    }

    #[test]
    fn keeps_file_vertex_numbering() {
        // Faces use vertices out of order; vertex 4 is unused; groups share vertices.
        let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\n\
                    o first\nf 3 4 1\ng second\nusemtl nothing\nf 1 2 3\n";
        let m = read_obj_str(text).expect("valid");
        assert_eq!(m.vertex_count(), 5);
        assert_eq!(m.faces, vec![vec![2, 3, 0], vec![0, 1, 2]]);
        assert_eq!(m.positions[4], DVec3::splat(5.0));
    }

    #[test]
    fn relative_indices_texcoords_normals_and_materials() {
        let text = "mtllib does_not_exist.mtl\nusemtl missing\n\
                    v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n\
                    f -3/1/1 -2/1/1 -1/1/1\nv 0 0 1 2\nf 1//1 3//1 -1//1\nl 1 2\n";
        let m = read_obj_str(text).expect("valid");
        assert_eq!(m.faces, vec![vec![0, 1, 2], vec![0, 2, 3]]);
        // The w component divides the coordinates.
        assert_eq!(m.positions[3], DVec3::new(0.0, 0.0, 0.5));
    }

    #[test]
    fn malformed_input_gives_typed_errors() {
        type Expect = fn(&ObjError) -> bool;
        let cases: [(&str, Expect); 10] = [
            ("", |e| matches!(e, ObjError::Empty { .. })),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\n", |e| {
                matches!(e, ObjError::Empty { .. })
            }),
            ("hello world\nthis is garbage\n", |e| {
                matches!(e, ObjError::Empty { .. })
            }),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n", |e| {
                matches!(
                    e,
                    ObjError::IndexOutOfRange {
                        face: 0,
                        line: 4,
                        index: 99,
                        vertices: 3,
                        ..
                    }
                )
            }),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", |e| {
                matches!(e, ObjError::IndexOutOfRange { index: 0, .. })
            }),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", |e| {
                matches!(e, ObjError::IndexOutOfRange { index: -4, .. })
            }),
            ("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", |e| {
                matches!(
                    e,
                    ObjError::NonFinite {
                        vertex: 0,
                        line: 1,
                        ..
                    }
                )
            }),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n", |e| {
                matches!(
                    e,
                    ObjError::TooFewVertices {
                        face: 0,
                        count: 2,
                        ..
                    }
                )
            }),
            ("v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", |e| {
                matches!(e, ObjError::Parse { .. })
            }),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n", |e| {
                matches!(e, ObjError::Parse { .. })
            }),
        ];
        for (text, ok) in cases {
            match read_obj_str(text) {
                Ok(m) => panic!("{text:?} was accepted: {m:?}"),
                Err(e) => {
                    let shown = e.to_string();
                    assert!(ok(&e), "{text:?}: unexpected {e:?}");
                    assert!(shown.starts_with("<string>: "), "{shown}");
                    assert!(!shown.contains('\n'), "{shown}");
                }
            }
        }
    }

    #[test]
    fn bom_and_line_endings_read_like_lf() {
        let lf = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
        let want = read_obj_str(lf).unwrap();
        assert_eq!(want.vertex_count(), 4);
        for text in [
            format!("\u{feff}{lf}"),
            lf.replace('\n', "\r"),
            lf.replace('\n', "\r\n"),
            format!("\u{feff}{}", lf.replace('\n', "\r")),
        ] {
            let m = read_obj_str(&text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            assert_eq!(m.positions, want.positions, "{text:?}");
            assert_eq!(m.faces, want.faces, "{text:?}");
        }
        // A file on disk with a byte order mark, as bytes.
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bom.obj");
        let mut bytes = vec![0xEF, 0xBB, 0xBF];
        bytes.extend_from_slice(lf.as_bytes());
        std::fs::write(&p, bytes).unwrap();
        assert_eq!(read_obj(&p).unwrap().faces, want.faces);
    }

    #[test]
    fn huge_coordinates_are_out_of_range() {
        for (coord, shown) in [("1e308", "1e308"), ("1e400", "inf"), ("-2e12", "-2e12")] {
            let text = format!("v 0 0 0\nv 1 0 0\nv 0 {coord} 0\nf 1 2 3\n");
            match read_obj_str(&text) {
                Err(ObjError::OutOfRange {
                    vertex: 2,
                    line: 3,
                    value,
                    ..
                }) => assert_eq!(value, shown),
                other => panic!("{coord}: {other:?}"),
            }
            let e = read_obj_str(&text).unwrap_err().to_string();
            assert!(e.contains("out of range") && e.len() < 140, "{e}");
        }
        let ok = format!("v 0 0 0\nv {MAX_COORDINATE} 0 0\nv 0 1 0\nf 1 2 3\n");
        assert!(read_obj_str(&ok).is_ok());
    }

    #[test]
    fn missing_file_is_io_error() {
        let e = read_obj(Path::new("../shared/meshes/no_such_file.obj")).unwrap_err();
        assert!(matches!(e, ObjError::Io { .. }), "{e:?}");
        assert!(e.to_string().contains("no_such_file.obj"));
    }

    #[test]
    fn overflowing_relative_texcoord_index_is_harmless() {
        // tobj alone overflows on such indices; the pre-pass drops texture indices.
        let text = "vt 0 0\nvn 0 0 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\n\
                    f 1/-9223372036854775807/-9 2/1 3/1\n";
        let m = read_obj_str(text).expect("texture indices are ignored");
        assert_eq!(m.faces, vec![vec![0, 1, 2]]);
        let huge = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n";
        assert!(matches!(
            read_obj_str(huge),
            Err(ObjError::IndexOutOfRange { .. })
        ));
        let too_big = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n";
        assert!(matches!(read_obj_str(too_big), Err(ObjError::Parse { .. })));
    }

    fn obj_line() -> impl Strategy<Value = String> {
        let keyword = prop_oneof![
            Just("v"),
            Just("vt"),
            Just("vn"),
            Just("f"),
            Just("l"),
            Just("p"),
            Just("o"),
            Just("g"),
            Just("s"),
            Just("usemtl"),
            Just("mtllib"),
            Just("#"),
            Just(""),
        ];
        let token = prop_oneof![
            (-5i64..8).prop_map(|i| i.to_string()),
            any::<i64>().prop_map(|i| i.to_string()),
            (-5i64..8, -5i64..8).prop_map(|(a, b)| format!("{a}/{b}")),
            (-5i64..8, -5i64..8, -5i64..8).prop_map(|(a, b, c)| format!("{a}/{b}/{c}")),
            (-5i64..8, -5i64..8).prop_map(|(a, c)| format!("{a}//{c}")),
            any::<f64>().prop_map(|x| x.to_string()),
            Just("nan".to_owned()),
            Just("inf".to_owned()),
            Just("-0".to_owned()),
            Just("/".to_owned()),
            Just("//".to_owned()),
            "[ -~]{0,6}",
        ];
        (keyword, prop::collection::vec(token, 0..7))
            .prop_map(|(k, toks)| format!("{k} {}", toks.join(" ")))
    }

    proptest! {
        #[test]
        fn arbitrary_strings_never_panic(text in "\\PC*") {
            let _ = read_obj_str(&text);
        }

        #[test]
        fn arbitrary_obj_like_lines_never_panic(
            lines in prop::collection::vec(obj_line(), 0..30),
            crlf in any::<bool>(),
        ) {
            let text = lines.join(if crlf { "\r\n" } else { "\n" });
            if let Ok(m) = read_obj_str(&text) {
                prop_assert!(m.faces.iter().flatten().all(|&v| v < m.positions.len()));
                prop_assert!(m.faces.iter().all(|f| f.len() >= 3));
                prop_assert!(m.positions.iter().all(|p| p.is_finite()));
                prop_assert_eq!(m.kinds.len(), m.faces.len());
            }
        }
    }
}
