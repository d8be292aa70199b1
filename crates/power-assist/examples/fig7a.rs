//! Fig. 7(a), the first thing to run: the 0.1 kg auxiliary weight hung at rest, Coulomb and
//! gravity compensated (α = β = 0, γ = δ = 1), through the whole sensor chain of Fig. 5.
//! Prints the record every 0.25 s and the two numbers the paper read from it.
//!
//! `cargo run --example fig7a`

use power_assist::experiments as ex;

fn main() -> Result<(), power_assist::error::ParamError> {
    let sc = ex::fig7('a').expect("a preset of the paper");
    println!("{}", sc.title);
    let record = sc.run()?;
    println!(
        "{:>6} {:>14} {:>14}",
        "t (s)", "A/D θ̇ (rad/s)", "theory (eq. 23)"
    );
    for s in record.iter().step_by(962) {
        let theory = sc.theory_velocity(s.t_s).unwrap_or(f64::NAN);
        println!(
            "{:>6.2} {:>14.2} {:>14.2}",
            s.t_s, s.omega_meas_rad_s, theory
        );
    }
    let rate = ex::first_order_initial_rate(&record).unwrap_or(f64::NAN);
    let velocity = ex::final_velocity(&record, 0.5);
    println!(
        "initial rate {rate:.1} rad/s² (paper 61), final velocity {velocity:.1} rad/s (paper 28)"
    );
    Ok(())
}
