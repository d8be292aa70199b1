//! Sec. 3.2: "When a weak potential force is applied, it is possible to let the arm return
//! automatically to the 'home' position when merely released." Breaks if the home term of
//! eq. (16) has the wrong sign (the weight would run away from home).

use power_assist::assist::{AssistLaw, Compensation};
use power_assist::closed_loop::{Hand, LoopParams};
use power_assist::experiments::{self as ex, START_THETA_RAD};

#[test]
fn a_weak_home_potential_brings_the_released_weight_back() {
    let home = START_THETA_RAD;
    for offset in [40.0, -40.0] {
        let gains = Compensation {
            home_stiffness_nm_per_rad: 1.0e-3,
            home_theta_rad: home,
            ..Compensation::new(0.0, 0.0, 1.0, 1.0)
        };
        let params = LoopParams {
            law: AssistLaw::Variable(gains),
            initial_theta_rad: home + offset,
            ..LoopParams::default()
        };
        let s = ex::run(params, Hand::Free, 10.0).unwrap();
        let end = s.last().unwrap().theta_rad - home;
        // Static friction (1.2 × m g r) stops it where k|Δθ| no longer breaks away: within
        // F_s/k ≈ 12 rad of home (plus the resting Coulomb compensation's push), well inside
        // the 40 rad it started from.
        assert!(
            end.abs() < 0.5 * offset.abs(),
            "offset {offset}: ended {end} rad from home"
        );
        // Returned, not overshot beyond the start on the other side.
        assert!(end * offset > -offset * offset * 0.5);
    }
}
