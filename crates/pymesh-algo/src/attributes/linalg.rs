//! Small fixed-size vector helpers (3D; 2D points carry z = 0).

pub(crate) type V3 = [f64; 3];

#[inline]
pub(crate) fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
pub(crate) fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline]
pub(crate) fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

#[inline]
pub(crate) fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub(crate) fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
pub(crate) fn norm2(a: V3) -> f64 {
    dot(a, a)
}

#[inline]
pub(crate) fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

/// `a / |a|`, or the zero vector (and `false`) when `|a| = 0`: PyMesh's (Eigen's)
/// `normalize()` leaves a zero vector unchanged.
#[inline]
pub(crate) fn normalize(a: V3) -> (V3, bool) {
    let n = norm(a);
    if n > 0.0 {
        (scale(a, 1.0 / n), true)
    } else {
        ([0.0; 3], false)
    }
}

/// Angle between two vectors in [0, π], `atan2(|a×b|, a·b)`: accurate near 0 and π,
/// unlike `acos`. Zero when either vector is zero.
#[inline]
pub(crate) fn angle(a: V3, b: V3) -> f64 {
    norm(cross(a, b)).atan2(dot(a, b))
}

/// Angle between two *unit* vectors in [0, π], by half-angle chords: θ = 2·asin(|a−b|/2)
/// for θ ≤ π/2, π − 2·asin(|a+b|/2) beyond, each well-conditioned on its side and
/// cheaper than the cross product and `atan2` of [`angle`].
#[inline]
pub(crate) fn unit_angle(a: V3, b: V3) -> f64 {
    if dot(a, b) >= 0.0 {
        2.0 * (0.5 * norm(sub(a, b))).min(1.0).asin()
    } else {
        std::f64::consts::PI - 2.0 * (0.5 * norm(add(a, b))).min(1.0).asin()
    }
}

/// Triangle area from its edge lengths: Heron's formula in Kahan's stable
/// arrangement (sorted a ≥ b ≥ c), clamped at 0 for rounding on slivers.
#[inline]
pub(crate) fn heron(a: f64, b: f64, c: f64) -> f64 {
    let (mut a, mut b, mut c) = (a, b, c);
    if a < b {
        std::mem::swap(&mut a, &mut b);
    }
    if b < c {
        std::mem::swap(&mut b, &mut c);
    }
    if a < b {
        std::mem::swap(&mut a, &mut b);
    }
    let p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    0.25 * p.max(0.0).sqrt()
}

/// Mean of points.
pub(crate) fn centroid(points: &[V3]) -> V3 {
    let mut c = [0.0; 3];
    for p in points {
        c = add(c, *p);
    }
    scale(c, 1.0 / points.len().max(1) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heron_matches_cross_product() {
        let (a, b, c) = ([0.0, 0.0, 0.0], [3.0, 0.0, 0.0], [0.0, 4.0, 0.0]);
        let h = heron(norm(sub(b, a)), norm(sub(c, b)), norm(sub(a, c)));
        assert!((h - 6.0).abs() < 1e-14);
        assert_eq!(heron(1.0, 2.0, 3.0), 0.0);
        assert_eq!(heron(0.0, 0.0, 0.0), 0.0);
    }

    #[test]
    fn unit_angle_matches_atan2() {
        for t in [
            0.0,
            1e-9,
            0.3,
            1.0,
            1.5,
            1.57,
            2.0,
            3.0,
            3.1,
            std::f64::consts::PI,
        ] {
            let (a, b) = ([1.0, 0.0, 0.0], [f64::cos(t), f64::sin(t), 0.0]);
            assert!((unit_angle(a, b) - angle(a, b)).abs() < 1e-15, "{t}");
        }
    }

    #[test]
    fn zero_vector_stays_zero() {
        assert_eq!(normalize([0.0; 3]), ([0.0; 3], false));
        assert_eq!(angle([0.0; 3], [1.0, 0.0, 0.0]), 0.0);
    }
}
