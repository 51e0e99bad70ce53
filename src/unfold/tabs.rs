//! Glue tabs (filled in below).
use glam::DVec2;
/// Triangles of a simple polygon (ear clipping).
pub fn polygon_tris(poly: &[DVec2]) -> Vec<super::overlap::Tri> {
    let p3: Vec<glam::DVec3> = poly.iter().map(|p| p.extend(0.0)).collect();
    crate::mesh::stl::triangulate_face(&p3)
        .into_iter()
        .map(|t| [poly[t[0]], poly[t[1]], poly[t[2]]])
        .collect()
}
