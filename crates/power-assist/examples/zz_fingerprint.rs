//! Scratch: a bit fingerprint of every preset's samples and the arm runs. Not committed.
use power_assist::arm_loop::{collision, hand_guiding, ArmLaw};
use power_assist::closed_loop::Hand;
use power_assist::experiments::{presets, run};
use power_assist::sensors::SensorParams;
fn h(s: &str) -> u64 {
    s.bytes().fold(0xcbf29ce484222325u64, |a, b| {
        (a ^ b as u64).wrapping_mul(0x100000001b3)
    })
}
fn main() {
    let spring = Hand::Spring {
        anchor_depth_m: 0.8,
        anchor_velocity_m_s: 0.0,
        stiffness_n_per_m: 300.0,
        damping_n_s_per_m: 20.0,
    };
    let mut all = 0u64;
    for sc in presets() {
        let a = run(sc.params, Hand::Free, sc.duration_s).unwrap();
        let mut p = sc.params;
        p.sensors = SensorParams {
            ideal: true,
            ..SensorParams::ideal()
        };
        let b = run(p, Hand::Free, sc.duration_s.min(3.0)).unwrap();
        let mut q = sc.params;
        q.sensors.filter_order = 4;
        q.sensors.delay_samples = 3;
        q.sensors.differentiator_rolloff_hz = 40.0;
        let c = run(q, spring, sc.duration_s.min(4.0)).unwrap();
        let f = h(&format!("{a:?}{b:?}{c:?}"));
        println!("{:10} {f:016x} n={}", sc.id, a.len());
        all ^= f.rotate_left(all.count_ones());
    }
    let g = hand_guiding(ArmLaw::GravityOnly).unwrap();
    let c = collision().unwrap();
    let fa = h(&format!("{:?}{:?}", g.2, c));
    println!("arm        {fa:016x}");
    println!("ALL        {:016x}", all ^ fa);
}
