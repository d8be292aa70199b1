//! Property-based tests of every subcommand's argument parser (issue 28): any sequence of its
//! flags with any values, or of junk, ends with exit 0 and output, or exit 2 and one line
//! that says why; never a panic (exit 101), never a NaN in the output.

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use std::process::Command;

/// The property tests' seed (the date they were written).
const SEED: u64 = 20_261_220;

/// A subcommand's flags (the slow ones left out: `reproduce`, `--nonlinear`), and what each
/// may be followed by.
const COMMANDS: [(&str, &[&str]); 7] = [
    (
        "simulate",
        &[
            "--law",
            "--alpha",
            "--beta",
            "--gamma",
            "--delta",
            "--gain",
            "--aux-mass-kg",
            "--initial-velocity-rad-s",
            "--hand-torque-nm",
            "--home-stiffness-nm-per-rad",
            "--ideal-sensors",
            "--hat-error",
            "--torque-source",
            "--help",
        ],
    ),
    (
        "stability",
        &[
            "--alpha",
            "--beta",
            "--law",
            "--gain",
            "--aux-mass-kg",
            "--hat-error",
            "--cutoff-hz",
            "--filter-order",
            "--differentiator-rolloff-hz",
            "--delay-samples",
            "--hand-mass-kg",
            "--hand-stiffness-n-per-m",
            "--hand-damping-n-s-per-m",
            "--json",
        ],
    ),
    (
        "bode",
        &[
            "--alpha",
            "--beta",
            "--law",
            "--gain",
            "--hat-error",
            "--filter-order",
            "--delay-samples",
            "--hand-mass-kg",
            "--hand-stiffness-n-per-m",
            "--json",
        ],
    ),
    (
        "stability-map",
        &[
            "--beta",
            "--alpha-steps",
            "--beta-steps",
            "--cutoff-hz",
            "--json",
        ],
    ),
    (
        "estimators",
        &[
            "--scenario",
            "--ideal-sensors",
            "--dob-bandwidth-rad-s",
            "--momentum-gain-per-s",
            "--kalman-drift-nm-per-sqrt-s",
            "--json",
        ],
    ),
    (
        "identify",
        &[
            "--excitation",
            "--ideal-sensors",
            "--noise-rad-s",
            "--known-weight-kg",
            "--json",
        ],
    ),
    ("inverse-dynamics", &["--arm", "--q", "--qd", "--qdd"]),
];

/// A value after a flag: numbers of every kind, names the flags take, junk.
const VALUES: [&str; 24] = [
    "0",
    "0.5",
    "1",
    "-1",
    "1.2",
    "50",
    "1e308",
    "-1e308",
    "NaN",
    "inf",
    "",
    "x",
    "2",
    "4",
    "3",
    "variable",
    "gain-current",
    "gain-voltage",
    "off",
    "fig7a",
    "drag",
    "chirp",
    "J=0.1",
    "Kt=-0.5",
];

fn argv() -> impl Strategy<Value = Vec<String>> {
    (0..COMMANDS.len()).prop_flat_map(|c| {
        let (name, flags) = COMMANDS[c];
        let token = prop_oneof![
            3 => proptest::sample::select(flags).prop_map(str::to_string),
            3 => proptest::sample::select(&VALUES[..]).prop_map(str::to_string),
            1 => Just(env!("CARGO_MANIFEST_DIR").to_string() + "/../power-assist/arms/two-link.json"),
            1 => "[ -~]{0,12}",
        ];
        proptest::collection::vec(token, 0..8).prop_map(move |mut t| {
            t.insert(0, name.to_string());
            if name == "simulate" {
                // Short records: the parser is under test, not the loop's speed.
                t.extend(["--duration-s".to_string(), "0.05".to_string()]);
            }
            t
        })
    })
}

#[test]
fn any_arguments_end_in_output_or_one_line_of_refusal() {
    let mut runner = TestRunner::new(Config {
        cases: 300,
        failure_persistence: None,
        // One fixed seed: the same cases on every run, so that a run in CI is the run here
        // (change SEED to explore others).
        rng_seed: proptest::test_runner::RngSeed::Fixed(SEED),
        ..Config::default()
    });
    let counts = std::cell::RefCell::new((0usize, 0usize));
    runner
        .run(&argv(), |args| {
            let out = Command::new(env!("CARGO_BIN_EXE_power-assist"))
                .args(&args)
                .output()
                .expect("runs");
            let err = String::from_utf8_lossy(&out.stderr);
            let text = String::from_utf8_lossy(&out.stdout);
            let mut c = counts.borrow_mut();
            c.0 += 1;
            match out.status.code() {
                Some(0) => {
                    c.1 += 1;
                    prop_assert!(!text.is_empty(), "{args:?}: no output");
                    prop_assert!(
                        !text.contains("NaN") && !text.contains("inf,"),
                        "{args:?}: {text:.300}"
                    );
                }
                Some(2) => {
                    prop_assert_eq!(err.trim_end().lines().count(), 1, "{:?}: {}", args, err);
                    prop_assert!(err.starts_with("power-assist: "), "{:?}: {}", args, err);
                }
                other => prop_assert!(false, "{:?} ended with {:?}: {}", args, other, err),
            }
            Ok(())
        })
        .unwrap();
    let (tried, ran) = *counts.borrow();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("reliability");
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(
        dir.join("cli.txt"),
        format!(
            "CLI arguments (6 subcommands): {tried} argument lists tried, {ran} ran with output, {} refused in one line (exit 2); 0 panics, 0 NaN in any output\n",
            tried - ran
        ),
    );
}
