//! The orthographic view: a direction towards the viewer and the screen axes it gives.
//!
//! Screen "up" is the projection of +z (of +y when looking straight along z), screen "right"
//! completes a right-handed frame with the direction towards the viewer. Depth grows towards
//! the viewer.

use crate::params::ParamError;
use glam::{DVec2, DVec3};

/// An orthographic view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Unit vector from the scene towards the viewer.
    pub towards_viewer: DVec3,
    /// Screen right (unit).
    pub right: DVec3,
    /// Screen up (unit).
    pub up: DVec3,
    /// Unit vector towards the light (fixed to the viewer: from the upper left, in front).
    pub light: DVec3,
}

/// The directions `--view` accepts, in words.
pub const VIEW_ALLOWED: &str = "iso, top, front, side or a direction x,y,z towards the viewer \
                                (three finite numbers, not all 0)";

impl View {
    /// The view from `dir` (towards the viewer). Fails on a zero or non-finite direction.
    pub fn new(dir: DVec3) -> Result<Self, ParamError> {
        let bad = || {
            ParamError::new(
                "view",
                format!("{},{},{}", dir.x, dir.y, dir.z),
                VIEW_ALLOWED,
            )
        };
        if !dir.is_finite() {
            return Err(bad());
        }
        let d = dir.try_normalize().ok_or_else(bad)?;
        // Screen right: z x d, or x when looking along z.
        let right = DVec3::Z.cross(d).try_normalize().unwrap_or(if d.z > 0.0 {
            DVec3::X
        } else {
            -DVec3::X
        });
        let up = d.cross(right);
        let light = (0.6 * d - 0.45 * right + 0.65 * up).normalize();
        Ok(Self {
            towards_viewer: d,
            right,
            up,
            light,
        })
    }

    /// The isometric view from (1, -1, 1) scaled: the front-right-top corner of a slab
    /// (x right, y away, z up), every axis foreshortened alike.
    pub fn iso() -> Self {
        Self::new(DVec3::new(1.0, -1.0, 1.0)).expect("valid")
    }

    /// Straight down from +z: x right, y up on the page.
    pub fn top() -> Self {
        Self::new(DVec3::Z).expect("valid")
    }

    /// Parses `iso`, `top`, `front` (from -y), `side` (from +x) or `x,y,z`.
    pub fn parse(s: &str) -> Result<Self, ParamError> {
        let t = s.trim();
        match t {
            "iso" | "isometric" => return Ok(Self::iso()),
            "top" => return Ok(Self::top()),
            "front" => return Self::new(-DVec3::Y),
            "side" => return Self::new(DVec3::X),
            _ => {}
        }
        let bad = || ParamError::new("view", s, VIEW_ALLOWED);
        let parts: Vec<f64> = t
            .split(',')
            .map(|p| p.trim().parse::<f64>().map_err(|_| bad()))
            .collect::<Result<_, _>>()?;
        let [x, y, z] = parts[..] else {
            return Err(bad());
        };
        Self::new(DVec3::new(x, y, z)).map_err(|_| bad())
    }

    /// Screen position (right, up) of a point, in its units.
    pub fn project(&self, p: DVec3) -> DVec2 {
        DVec2::new(p.dot(self.right), p.dot(self.up))
    }

    /// Depth of a point (larger is nearer the viewer).
    pub fn depth(&self, p: DVec3) -> f64 {
        p.dot(self.towards_viewer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_orthonormal_and_right_handed() {
        for v in ["iso", "top", "front", "side", "0,0,-1", "1,2,3"] {
            let w = View::parse(v).unwrap();
            assert!(
                (w.right.cross(w.up) - w.towards_viewer).length() < 1e-12,
                "{v}"
            );
            assert!(w.right.dot(w.up).abs() < 1e-12);
        }
        let top = View::top();
        assert_eq!(top.project(DVec3::new(1.0, 2.0, 3.0)), DVec2::new(1.0, 2.0));
    }

    #[test]
    fn bad_views_are_refused() {
        for v in [
            "", "0,0,0", "1,2", "a,b,c", "nan,0,1", "1,2,3,4", "diagonal",
        ] {
            let e = View::parse(v).unwrap_err();
            assert_eq!(e.name, "view");
        }
    }
}
