//! `wovenfold tile` and `wovenfold check`.

use super::print::outln;
use super::{CliError, CliResult, TileArgs, extension, parse_part};
use clap::Args;
use std::path::PathBuf;
use wovenfold::mesh::{CheckOptions, Mesh, obj, stl};
use wovenfold::output::write_atomic;
use wovenfold::{Part, Tile};

#[derive(Debug, Args)]
pub struct TileCmd {
    #[command(flatten)]
    pub tile: TileArgs,
    /// Which solid: warp, weft or cell (both, as two objects).
    #[arg(long, default_value = "warp")]
    pub part: String,
    /// Output file: .obj or .stl (binary), in mm.
    #[arg(short = 'o', long)]
    pub output: Option<PathBuf>,
    /// Print one JSON object of measurements to stdout.
    #[arg(long)]
    pub stats: bool,
}

/// Measurements of a built part, as printed by `--stats`.
pub fn stats_json(tile: &Tile, part: Part, meshes: &[(&str, Mesh)]) -> serde_json::Value {
    let volume: f64 = meshes.iter().map(|(_, m)| m.volume()).sum();
    let area: f64 = meshes.iter().map(|(_, m)| m.area()).sum();
    let p = &tile.params;
    serde_json::json!({
        "part": part.name(),
        "a": p.a,
        "b": p.b,
        "smooth": p.smoothing.rounds,
        "scheme": p.smoothing.scheme.name(),
        "size_mm": p.size_mm,
        "volume": volume,
        "area": area,
        "vertices": meshes.iter().map(|(_, m)| m.vertex_count()).sum::<usize>(),
        "faces": meshes.iter().map(|(_, m)| m.face_count()).sum::<usize>(),
        "interface_faces": tile.warp.kinds.iter().filter(|k| **k == wovenfold::mesh::FaceKind::Interface).count(),
        "curve_points": tile.curve.len(),
        "curve_corners": tile.curve.corners(),
        "centre_angle_deg": tile.centre_angle_sum().to_degrees(),
    })
}

/// The header comment of mesh files.
pub fn mesh_header(tile: &Tile, part: Part) -> String {
    let p = &tile.params;
    format!(
        "wovenfold {} tile: a = {}, b = {}, smoothing {} x{}, cell {} mm, units mm",
        part.name(),
        p.a,
        p.b,
        p.smoothing.scheme,
        p.smoothing.rounds,
        p.size_mm
    )
}

/// The files a part is written to: one file, except STL of a part with several solids (the
/// cell), which gets one file per solid (`cell-warp.stl`, `cell-weft.stl` beside `cell.stl`):
/// STL has no objects, and importers merge the two touching solids of one file into one
/// non-manifold mesh.
pub fn mesh_files<'a>(
    path: &std::path::Path,
    objects: &'a [(&'a str, Mesh)],
) -> Vec<(PathBuf, Vec<(&'a str, Mesh)>)> {
    if extension(path) != "stl" || objects.len() < 2 {
        return vec![(path.to_path_buf(), objects.to_vec())];
    }
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    objects
        .iter()
        .map(|(n, m)| {
            (
                path.with_file_name(format!("{stem}-{n}.stl")),
                vec![(*n, m.clone())],
            )
        })
        .collect()
}

/// Encodes meshes as OBJ or STL by the path's extension.
pub fn encode_mesh(
    path: &std::path::Path,
    objects: &[(&str, Mesh)],
    header: &str,
) -> Result<Vec<u8>, CliError> {
    match extension(path).as_str() {
        "obj" => {
            let refs: Vec<(&str, &Mesh)> = objects.iter().map(|(n, m)| (*n, m)).collect();
            Ok(obj::write_obj_convex(&refs, header).into_bytes())
        }
        "stl" => {
            let refs: Vec<&Mesh> = objects.iter().map(|(_, m)| m).collect();
            Ok(stl::write_stl(&refs))
        }
        other => Err(CliError::input(format!(
            "output extension = {other:?} is not supported: allowed .obj, .stl"
        ))),
    }
}

pub fn run(c: TileCmd) -> CliResult {
    let params = c.tile.params()?;
    let part = parse_part(&c.part)?;
    if c.output.is_none() && !c.stats {
        return Err(CliError::input(
            "nothing to do: give -o OUT.obj|OUT.stl and/or --stats",
        ));
    }
    let tile = Tile::new(&params).map_err(CliError::input)?;
    let meshes = tile.part_mm(part);
    if let Some(out) = &c.output {
        for (path, objects) in mesh_files(out, &meshes) {
            let bytes = encode_mesh(&path, &objects, &mesh_header(&tile, part))?;
            write_atomic(&path, &bytes).map_err(CliError::write)?;
        }
    }
    if c.stats {
        outln(stats_json(&tile, part, &meshes))?;
    }
    Ok(0)
}

#[derive(Debug, Args)]
pub struct CheckCmd {
    /// The mesh (OBJ).
    pub mesh: PathBuf,
    /// Print the report as JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Planarity tolerance, relative to each face's diameter.
    #[arg(long, default_value_t = wovenfold::tolerance::PLANARITY_REL)]
    pub planarity: f64,
}

pub fn run_check(c: CheckCmd) -> CliResult {
    if !(c.planarity.is_finite() && c.planarity > 0.0 && c.planarity < 1.0) {
        return Err(CliError::input(format!(
            "planarity = {} is out of range: allowed 0 < planarity < 1",
            c.planarity
        )));
    }
    let mesh = obj::read_obj(&c.mesh).map_err(CliError::input)?;
    let report = mesh.check(&CheckOptions {
        planarity_rel: c.planarity,
    });
    if c.json {
        outln(serde_json::to_string_pretty(&report).expect("report serialises"))?;
    } else {
        outln(report.summary())?;
    }
    Ok(if report.is_clean() { 0 } else { 1 })
}
