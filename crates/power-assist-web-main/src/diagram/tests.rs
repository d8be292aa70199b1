//! The block diagram's handle side, natively.

use crate::settings::Settings;
use crate::Lab;

/// The scope's charts: the hand's torque, true and detected, on a chart apart from the
/// torques the motor and the model carry (about ten times the hand's: on one axis the hand's
/// read as a flat line), and one for each other quantity; at most four probes, each once,
/// and a wrong list refused by name with nothing changed.
#[test]
fn the_scope_draws_the_hands_torque_apart_and_refuses_a_wrong_list() {
    let mut lab = Lab::build(Settings::default()).unwrap();
    lab.advance(0.2).map_err(|_| ()).unwrap();
    lab.set_probes_text("hand measured-torque model detected")
        .unwrap();
    let charts = lab.scope_charts();
    let series: Vec<usize> = charts.iter().map(|c| c.series.len()).collect();
    assert_eq!(
        series,
        [2, 2],
        "hand + detected, then measured torque + model"
    );
    lab.set_probes_text("hand velocity current").unwrap();
    assert_eq!(lab.scope_charts().len(), 3);
    for (bad, says) in [
        ("hand hand", "named twice"),
        ("hand motor velocity tacho current", "at most 4 probes"),
        ("force", "probe must be one of"),
    ] {
        let e = lab.set_probes_text(bad).unwrap_err();
        assert!(e.contains(says), "{bad}: {e}");
    }
    let names: Vec<&str> = lab.probes.iter().map(|(p, _)| p.name()).collect();
    assert_eq!(
        names,
        ["hand", "velocity", "current"],
        "a refusal changes nothing"
    );
}
