//! Named tolerances. Each constant states its unit and why it has its value.
//!
//! Unit-cell tolerances are in the construction units of the cell `[-1, 1]^3` (2 units = one
//! cell edge); at the default 50 mm cell one unit is 25 mm.

/// Distance (unit-cell units) under which two consecutive curve points are the same point.
/// Coincident control points (b = 0) produce exact duplicates; 1e-12 is far above the
/// rounding of the projection (about 1e-16) and far below any real feature (chords of a
/// 6-times smoothed curve are about 1e-2 long).
pub const COINCIDENT: f64 = 1e-12;

/// Distance (unit-cell units) under which a curve point is snapped onto a cube edge or face
/// boundary (|coordinate| = 1). Touching the bottom or top edge happens exactly at a = 1;
/// rounding of the projection gives at most a few ulps, so 1e-12 only absorbs rounding.
pub const ON_BOUNDARY: f64 = 1e-12;

/// Distance (unit-cell units) of a fan vertex from the plane of its neighbours under which two
/// consecutive interface faces are merged into one planar face. Faces of one chord are
/// coplanar by construction; this only merges chords that are coplanar up to rounding.
pub const COPLANAR_MERGE: f64 = 1e-10;

/// Relative distance (fraction of the face's diameter) under which a face counts as planar in
/// [`crate::mesh::check`]. Tile faces are planar to rounding (about 1e-15); an imported face
/// 1e-6 out of plane is already visible as a crease in card.
pub const PLANARITY_REL: f64 = 1e-9;

/// Sine of the turning angle under which a curve point is not a corner (it lies on a straight
/// run of the curve, as the edge points of the a = b = 1 tile do).
pub const COLLINEAR_SIN: f64 = 1e-9;

/// Relative area (fraction of the squared face diameter) under which a face is degenerate.
pub const DEGENERATE_AREA_REL: f64 = 1e-12;
