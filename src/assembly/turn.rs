//! How a placed tile is turned relative to its type's own frame, in words a builder can act
//! on ("turned 90 deg about the vertical axis", "half-turn about x (upside down)").

use glam::{DMat3, DMat4, DQuat, DVec3};

/// Angles closer than this to a multiple of 90 degrees are named as such (degrees); the
/// layouts' planar turns are exact multiples.
const ANGLE_SNAP_DEG: f64 = 0.5;
/// An axis whose direction is within this of a coordinate axis is named after it (cosine).
const AXIS_SNAP_COS: f64 = 0.999;

/// The rotation part of a rigid transform as (axis, angle in degrees, 0..=180).
pub fn axis_angle(m: &DMat4) -> (DVec3, f64) {
    let r = DMat3::from_mat4(*m);
    let q = DQuat::from_mat3(&r).normalize();
    let (axis, angle) = q.to_axis_angle();
    let mut deg = angle.to_degrees();
    let mut axis = axis;
    if deg > 180.0 {
        deg = 360.0 - deg;
        axis = -axis;
    }
    (axis, deg)
}

fn axis_name(a: DVec3) -> String {
    for (v, name) in [
        (DVec3::X, "x"),
        (DVec3::Y, "y"),
        (DVec3::Z, "the vertical axis z"),
    ] {
        if a.dot(v) >= AXIS_SNAP_COS {
            return name.to_string();
        }
        if a.dot(-v) >= AXIS_SNAP_COS {
            return format!("-{}", name.trim_start_matches("the vertical axis "));
        }
    }
    // A half-turn about a horizontal diagonal reads the same about either sense of it.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    for (v, name) in [
        (DVec3::new(h, h, 0.0), "the horizontal diagonal x = y"),
        (DVec3::new(h, -h, 0.0), "the horizontal diagonal x = -y"),
    ] {
        if a.dot(v).abs() >= AXIS_SNAP_COS {
            return name.to_string();
        }
    }
    format!("({:.2}, {:.2}, {:.2})", a.x, a.y, a.z)
}

/// The turn in words.
pub fn describe(m: &DMat4) -> String {
    let (axis, deg) = axis_angle(m);
    let up = DMat3::from_mat4(*m) * DVec3::Z;
    let flipped = if up.z < -0.5 { " (upside down)" } else { "" };
    if deg < ANGLE_SNAP_DEG {
        return "as drawn on its folding page".to_string();
    }
    let snapped = (deg / 90.0).round() * 90.0;
    let angle = if (deg - snapped).abs() < ANGLE_SNAP_DEG {
        match snapped as i64 {
            180 => "half-turn".to_string(),
            a => format!("turned {a} deg"),
        }
    } else {
        format!("turned {deg:.0} deg")
    };
    // Name the sense of a quarter turn by the axis's sign (right hand, seen from its tip).
    format!("{angle} about {}{flipped}", axis_name(axis))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turns_are_named() {
        assert_eq!(describe(&DMat4::IDENTITY), "as drawn on its folding page");
        let half_x = DMat4::from_rotation_x(std::f64::consts::PI);
        assert_eq!(describe(&half_x), "half-turn about x (upside down)");
        let quarter_z = DMat4::from_rotation_z(std::f64::consts::FRAC_PI_2);
        assert_eq!(
            describe(&quarter_z),
            "turned 90 deg about the vertical axis z"
        );
        let diagonal =
            DMat4::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), std::f64::consts::PI);
        assert_eq!(
            describe(&diagonal),
            "half-turn about the horizontal diagonal x = y (upside down)"
        );
        let (_, deg) = axis_angle(&DMat4::from_rotation_y(-0.3));
        assert!((deg - 0.3f64.to_degrees()).abs() < 1e-9);
    }
}
