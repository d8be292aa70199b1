//! Hit-testing for both scenes, in one place: what a pointer at a canvas point (CSS px)
//! grabs. A grab radius of 44 px is a comfortable touch target on a phone.

/// How far from a drawn part a pointer still grabs it (CSS px).
pub const GRAB_RADIUS_PX: f64 = 44.0;

/// The closest point of the segment a–b to `p`: its parameter t ∈ [0, 1] and the distance.
/// A degenerate segment (a = b) is a point.
pub fn nearest_on_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (abx, aby) = (b.0 - a.0, b.1 - a.1);
    let len2 = abx * abx + aby * aby;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * abx + (p.1 - a.1) * aby) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (cx, cy) = (a.0 + t * abx, a.1 + t * aby);
    (t, ((p.0 - cx).powi(2) + (p.1 - cy).powi(2)).sqrt())
}

/// Whether a pointer at `p` grabs the segment a–b.
pub fn grabs(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> bool {
    nearest_on_segment(p, a, b).1 <= GRAB_RADIUS_PX
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_point_is_on_the_segment() {
        assert_eq!(
            nearest_on_segment((5.0, 3.0), (0.0, 0.0), (10.0, 0.0)),
            (0.5, 3.0)
        );
        assert_eq!(
            nearest_on_segment((-4.0, 3.0), (0.0, 0.0), (10.0, 0.0)),
            (0.0, 5.0)
        );
        assert_eq!(
            nearest_on_segment((3.0, 4.0), (0.0, 0.0), (0.0, 0.0)),
            (0.0, 5.0)
        );
        assert!(grabs((0.0, 44.0), (0.0, 0.0), (0.0, 0.0)));
        assert!(!grabs((0.0, 44.5), (0.0, 0.0), (0.0, 0.0)));
    }
}
