//! Coulomb friction's direction as the controllers read it, shared by the winch's
//! estimators and the arm's loop.

/// The sign of a velocity reading, 0 inside the rest band.
pub fn coulomb_direction(omega_rad_s: f64, rest_band_rad_s: f64) -> f64 {
    if omega_rad_s.abs() < rest_band_rad_s {
        0.0
    } else {
        omega_rad_s.signum()
    }
}
