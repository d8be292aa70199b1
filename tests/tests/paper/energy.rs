//! Passivity of the plant: with assistance off and no hand, the energy stored in the winch
//! (kinetic plus the weights' potential) never grows. Breaks if the friction events or the
//! travel limits inject energy (an elastic floor, a friction sign error, an integration error).

use power_assist::assist::AssistLaw;
use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams};
use power_assist::plant::WinchParams;

#[test]
fn stored_energy_never_grows_with_assistance_off() {
    for (omega0, aux) in [(0.0, 0.0), (30.0, 0.0), (-40.0, 0.1), (80.0, 0.1)] {
        let params = LoopParams {
            winch: WinchParams {
                aux_mass_kg: aux,
                ..WinchParams::default()
            },
            law: AssistLaw::Off,
            initial_theta_rad: 300.0,
            initial_omega_rad_s: omega0,
            ..LoopParams::default()
        };
        let mut lp = ClosedLoop::new(params).unwrap();
        // The first period still carries the hold current of the initial steady state.
        lp.step(Hand::Free, params.sensors.control_period_s);
        let energy =
            |lp: &ClosedLoop| lp.plant().kinetic_energy_j() + lp.plant().potential_energy_j();
        let mut last = energy(&lp);
        for _ in 0..40_000 {
            lp.step(Hand::Free, params.sensors.control_period_s);
            let e = energy(&lp);
            // 1e-12 J of rounding slack on energies of order 1 J.
            assert!(
                e <= last + 1e-12,
                "ω0 = {omega0}: energy rose from {last} to {e}"
            );
            last = e;
        }
        // And the unpowered weight ends on the floor.
        assert_eq!(lp.contact(), power_assist::plant::Contact::AtFloor);
    }
}
