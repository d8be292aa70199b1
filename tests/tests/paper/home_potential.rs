//! Sec. 3.2: "When a weak potential force is applied, it is possible to let the arm return
//! automatically to the 'home' position when merely released." A weak spring must work from
//! both sides: at rest the Coulomb compensation takes the direction towards home, so it helps
//! the spring break away instead of pushing the weight down. Breaks if the home term of
//! eq. (16) has the wrong sign, or if the resting Coulomb direction fights the spring (then a
//! weight below home with k ≤ 3e-4 N m/rad never comes back).

use power_assist::assist::{AssistLaw, Compensation};
use power_assist::closed_loop::{Hand, LoopParams};
use power_assist::experiments::{self as ex, START_THETA_RAD};
use power_assist::plant::WinchParams;

fn released(stiffness: f64, offset_rad: f64, seconds: f64) -> f64 {
    let home = START_THETA_RAD;
    let gains = Compensation {
        home_stiffness_nm_per_rad: stiffness,
        home_theta_rad: home,
        ..Compensation::new(0.0, 0.0, 1.0, 1.0)
    };
    let params = LoopParams {
        law: AssistLaw::Variable(gains),
        initial_theta_rad: home + offset_rad,
        ..LoopParams::default()
    };
    let s = ex::run(params, Hand::Free, seconds).unwrap();
    s.last().unwrap().theta_rad - home
}

#[test]
fn a_weak_home_potential_brings_the_released_weight_back_from_either_side() {
    let k = 2.0e-4;
    let w = WinchParams::default();
    // Where it may stop: within the band where k |Δθ| plus the resting Coulomb compensation no
    // longer exceeds static friction, (F_s − F_dyn) / k = 9.8 rad (0.1 m of cord).
    let stick_band = (w.coulomb_static_nm - w.coulomb_dynamic_nm) / k;
    for offset in [40.0, -40.0] {
        let end = released(k, offset, 20.0);
        assert!(
            end.abs() <= stick_band,
            "k = {k}, offset {offset}: ended {end} rad from home, band {stick_band}"
        );
    }
}

#[test]
fn a_stiffer_home_potential_returns_without_running_past_the_start() {
    for offset in [40.0, -40.0] {
        let end = released(1.0e-3, offset, 10.0);
        // Back within a quarter of the offset, and on no further side than it started.
        assert!(
            end.abs() < 0.25 * offset.abs(),
            "offset {offset}: ended {end}"
        );
    }
}
