//! Colours and how a polygon is painted: fill, outline, shading.
//!
//! Warp and weft tiles are drawn in the two colours of the weave's `assembly.mtl`
//! ([`WARP_RGB`], [`WEFT_RGB`] are those very constants), so a picture and a 3D viewer agree.
//! Shading is Lambertian with an ambient term, from a light fixed to the viewer (upper left,
//! behind the viewer's shoulder), so the top, left and right faces of a slab read apart.

use glam::DVec3;

pub use crate::weave::placements::{WARP_RGB, WEFT_RGB};

/// An sRGB colour, components in 0..=1.
pub type Rgb = [f64; 3];

/// Light grey of the part already built in an assembly step.
pub const BUILT_RGB: Rgb = [0.80, 0.80, 0.80];
/// Paler grey of tiles that are not highlighted.
pub const DIM_RGB: Rgb = [0.90, 0.90, 0.90];
/// Outline colour.
pub const OUTLINE_RGB: Rgb = [0.10, 0.10, 0.10];
/// Default colour of a mesh drawn alone (an OBJ without materials).
pub const MESH_RGB: Rgb = [0.75, 0.72, 0.65];
/// Share of the colour that every face keeps whatever its angle to the light.
pub const AMBIENT: f64 = 0.55;
/// Outline width (mm) of the renderer's pictures.
pub const OUTLINE_MM: f64 = 0.15;

/// How a polygon is painted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Paint {
    /// Fill colour before shading.
    pub fill: Rgb,
    /// Outline colour of the polygon's own edges (None: no outline).
    pub outline: Option<Rgb>,
    /// Shade the fill by the face's angle to the light.
    pub shade: bool,
}

impl Paint {
    /// A shaded fill with the usual dark outline.
    pub fn solid(fill: Rgb) -> Self {
        Self {
            fill,
            outline: Some(OUTLINE_RGB),
            shade: true,
        }
    }

    /// The colour of a thread: "warp" or "weft" (anything else: [`MESH_RGB`]).
    pub fn thread(name: &str) -> Self {
        Self::solid(match name {
            "warp" => WARP_RGB,
            "weft" => WEFT_RGB,
            _ => MESH_RGB,
        })
    }

    /// The fill as seen on a face of unit normal `normal`, lit from `light` (unit, towards
    /// the light). A zero normal is lit like a face square to the light.
    pub fn shaded(&self, normal: DVec3, light: DVec3) -> Rgb {
        if !self.shade {
            return self.fill;
        }
        let lambert = if normal == DVec3::ZERO {
            1.0
        } else {
            normal.dot(light).max(0.0)
        };
        let k = AMBIENT + (1.0 - AMBIENT) * lambert;
        self.fill.map(|c| (c * k).clamp(0.0, 1.0))
    }
}

/// `#rrggbb` of a colour (components clamped to 0..=1).
pub fn hex(c: Rgb) -> String {
    let [r, g, b] = c.map(byte);
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// A component as a byte (clamped, rounded).
pub fn byte(v: f64) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// Mixes `c` towards white by `t` (0: unchanged, 1: white).
pub fn lighten(c: Rgb, t: f64) -> Rgb {
    c.map(|v| v + (1.0 - v) * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_colours_are_those_of_the_mtl() {
        let mtl = crate::weave::placements::assembly_mtl();
        let kd = |c: Rgb| format!("Kd {:.3} {:.3} {:.3}", c[0], c[1], c[2]);
        assert!(mtl.contains(&kd(Paint::thread("warp").fill)));
        assert!(mtl.contains(&kd(Paint::thread("weft").fill)));
        assert_ne!(WARP_RGB, WEFT_RGB);
    }

    #[test]
    fn shading_is_brightest_facing_the_light() {
        let p = Paint::solid([1.0, 0.5, 0.0]);
        let l = DVec3::Z;
        assert_eq!(p.shaded(DVec3::Z, l), [1.0, 0.5, 0.0]);
        assert_eq!(p.shaded(-DVec3::Z, l), [AMBIENT, 0.5 * AMBIENT, 0.0]);
        assert_eq!(hex([1.0, 0.5, 0.0]), "#ff8000");
    }
}
