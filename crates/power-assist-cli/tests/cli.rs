//! The CLI's promises: `reproduce --json` has every required id; `simulate` writes the CSV
//! header; bad flags print one line naming the flag and its range, exit 2, and write nothing.

use std::process::Command;

fn cli(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_power-assist"))
        .args(args)
        .output()
        .expect("runs")
}

#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a table: every id the report must carry"
)]
fn reproduce_json_has_every_required_id() {
    let out = cli(&["reproduce", "--json"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("{\"rows\":["));
    for id in [
        "gravity_only.final_velocity",
        "fig7a.initial_rate",
        "fig7a.final_velocity",
        "fig7b.initial_rate",
        "fig7b.final_velocity",
        "fig7c.rate",
        "fig7c.saturation_velocity",
        "fig7d.initial_rate",
        "fig8a.time_constant",
        "fig8b.time_constant",
        "fig8c.time_constant",
        "fig8_beta1.velocity_change",
        "fig9.hunting_alpha",
        "fig9.hunting_frequency",
        "fig9.ringing_alpha",
        "fig9.ringing_frequency",
        "fig9.ringing_alpha_beta05",
        "fig9.ringing_frequency_beta05",
        "fig9.hunting_alpha_beta05",
        "fig9.hunting_alpha_jhat_with_aux",
        "fig9.stick_band_alpha",
        "fig9.hunting_again_alpha",
        "fig7b.final_velocity_from_above",
        "gain_current.max_stable_gain",
        "gain_current.ringing_frequency",
        "gain_voltage.max_stable_gain",
    ] {
        assert!(text.contains(&format!("\"id\":\"{id}\"")), "missing {id}");
    }
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let row = |id: &str| {
        v["rows"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["id"] == id)
            .unwrap()
            .clone()
    };
    // Null where the paper reports nothing.
    assert!(row("fig8a.time_constant")["paper"].is_null());
    // Calibration inputs say so.
    for id in [
        "fig7a.initial_rate",
        "fig7a.final_velocity",
        "fig7c.saturation_velocity",
        "gravity_only.final_velocity",
    ] {
        assert_eq!(row(id)["role"], "input", "{id}");
    }
    assert_eq!(row("fig7b.final_velocity")["role"], "output");
    // Fig. 7(b)'s quantisation band, calibrated at each D/A offset, stays below 58 by more
    // than the reading tolerance (a named deviation), and the equilibrium reached from above
    // is one D/A level higher.
    let b = row("fig7b.final_velocity");
    let (lo, hi) = (
        b["model_min"].as_f64().unwrap(),
        b["model_max"].as_f64().unwrap(),
    );
    let nominal = b["model"].as_f64().unwrap();
    assert!(
        (lo..=hi).contains(&nominal) && nominal < 0.95 * 58.0 && hi < 58.0,
        "{lo}..{hi}"
    );
    let above = row("fig7b.final_velocity_from_above")["model"]
        .as_f64()
        .unwrap();
    assert!(above > hi, "{above} vs {lo}..{hi}");
    // A reported range, not a midpoint.
    let r = row("fig9.ringing_alpha");
    assert_eq!(
        (r["paper_min"].as_f64(), r["paper_max"].as_f64()),
        (Some(0.9), Some(0.95))
    );
    assert!(row("fig9.ringing_frequency_beta05")["paper_min"].is_null());
    // The sweeps' bands and the criterion's sensitivity, as top-level lists.
    let sweeps = v["alpha_bands"].as_array().unwrap();
    assert_eq!(sweeps.len(), 3);
    let step = sweeps.iter().find(|s| s["id"] == "step_beta0").unwrap();
    let regimes: Vec<&str> = step["bands"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["regime"].as_str().unwrap())
        .collect();
    assert!(
        regimes.contains(&"sticks") && regimes.contains(&"hunts"),
        "{regimes:?}"
    );
    let sens = v["ringing_sensitivity"].as_array().unwrap();
    assert_eq!(sens.len(), 9);
    assert!(sens
        .iter()
        .all(|e| e["swing_rad_s"].is_number() && e["reversals"].is_u64()));
}

#[test]
fn reproduce_writes_the_three_figures() {
    let dir = std::env::temp_dir().join(format!("power-assist-svg-{}", std::process::id()));
    let out = cli(&["reproduce", "--svg", dir.to_str().unwrap()]);
    assert!(out.status.success());
    for f in ["fig7.svg", "fig8.svg", "fig9.svg"] {
        let svg = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(svg.contains("<svg") && svg.contains("theory"), "{f}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn simulate_writes_the_documented_csv() {
    let out = cli(&[
        "simulate",
        "--law",
        "variable",
        "--alpha",
        "0.5",
        "--beta",
        "1",
        "--duration-s",
        "0.1",
        "--hat-error",
        "J=0.05",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,theta_rad,omega_rad_s,omega_meas_rad_s,accel_meas_rad_s2,motor_torque_nm,manual_torque_nm,detected_manual_torque_nm"
    );
    // One sample per whole 0.26 ms period in 0.1 s, the first at t = 0 (once, not twice).
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 384);
    assert_eq!(
        rows.iter().filter(|r| r.starts_with("0.000000,")).count(),
        1
    );
}

#[test]
fn simulate_runs_as_long_as_asked_up_to_a_minute() {
    // Before: anything over 10 s stopped silently at 10 s.
    let out = cli(&["simulate", "--duration-s", "30"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let last: f64 = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((last - 30.0).abs() < 1e-3, "last sample at {last} s");
}

#[test]
fn output_errors_are_errors_and_a_closed_pipe_is_quiet() {
    use std::process::Stdio;
    // A full device: exit 1 with one line.
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_power-assist"))
        .args(["simulate", "--duration-s", "1"])
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with("power-assist: cannot write the output"),
        "{err}"
    );
    // A reader that goes away: no panic (exit 101 before), no message.
    let mut child = Command::new(env!("CARGO_BIN_EXE_power-assist"))
        .args(["simulate", "--duration-s", "20"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn non_utf8_arguments_are_refused_by_position() {
    use std::os::unix::ffi::OsStrExt;
    let bad = std::ffi::OsStr::from_bytes(b"--alpha\xff");
    let out = Command::new(env!("CARGO_BIN_EXE_power-assist"))
        .arg("simulate")
        .arg(bad)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("argument 2 is not valid UTF-8"), "{err}");
}

#[test]
fn long_values_are_cut_in_messages() {
    let long = format!("1{}", "0".repeat(300));
    let out = cli(&["simulate", "--alpha", &long]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1);
    assert!(err.len() < 120, "{err}");
    let out = cli(&["simulate", "--law", "a\nb"]);
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
}

#[test]
fn bad_flags_name_the_flag_and_range_and_write_nothing() {
    for (args, expect) in [
        (
            vec!["simulate", "--alpha", "2"],
            "--alpha must be a number in [0, 1.2], got 2",
        ),
        (
            vec!["simulate", "--beta", "abc"],
            "--beta must be a number in [0, 1.2], got 'abc'",
        ),
        (
            vec!["simulate", "--law", "magic"],
            "--law must be one of off, gain-current, gain-voltage, variable",
        ),
        (
            vec!["simulate", "--hat-error", "Q=0.1"],
            "--hat-error: hat error name must be one of J, Fb, Fc, g, Kt, Ka",
        ),
        (
            vec!["simulate", "--duration-s", "NaN"],
            "--duration-s must be a number in [0.00026, 60]",
        ),
        (
            vec!["simulate", "--frobnicate"],
            "unknown flag '--frobnicate'",
        ),
        (vec!["reproduce", "--svg"], "--svg needs a directory"),
    ] {
        let out = cli(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?} wrote to stdout");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(expect), "{args:?}: {err}");
    }
}

#[test]
fn inverse_dynamics_answers_for_the_shipped_arm() {
    let arm = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../power-assist/arms/two-link.json"
    );
    let out = cli(&[
        "inverse-dynamics",
        "--arm",
        arm,
        "--q",
        "0.3,-1.1",
        "--qd",
        "0.5,1",
        "--qdd",
        "0,0",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for k in ["tau", "mass_matrix", "coriolis", "gravity"] {
        assert!(v.get(k).is_some(), "{k}");
    }
    // With θ̈ = 0, τ = Coriolis + gravity.
    for i in 0..2 {
        let sum = v["coriolis"][i].as_f64().unwrap() + v["gravity"][i].as_f64().unwrap();
        assert!((v["tau"][i].as_f64().unwrap() - sum).abs() < 1e-12);
    }
    // The shipped file is the page's arm.
    let file: power_assist::arm::ArmParams =
        serde_json::from_str(&std::fs::read_to_string(arm).unwrap()).unwrap();
    assert_eq!(file, power_assist::arm::ArmParams::two_link());
}

#[test]
fn inverse_dynamics_refuses_bad_input_by_name() {
    let arm = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../power-assist/arms/two-link.json"
    );
    let out = cli(&[
        "inverse-dynamics",
        "--arm",
        arm,
        "--q",
        "0.3",
        "--qd",
        "0,0",
        "--qdd",
        "0,0",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("--q must be 2 comma-separated finite numbers"));
    let bad = std::env::temp_dir().join(format!("bad-arm-{}.json", std::process::id()));
    std::fs::write(&bad, r#"{"gravity_m_s2": 9.81, "links": [{"length_m": 0.4, "mass_kg": -1, "com_m": 0.2, "inertia_kg_m2": 0.01, "viscous_nm_s_per_rad": 0, "coulomb_nm": 0}]}"#).unwrap();
    let out = cli(&[
        "inverse-dynamics",
        "--arm",
        bad.to_str().unwrap(),
        "--q",
        "0",
        "--qd",
        "0",
        "--qdd",
        "0",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("link 1: mass_kg must be > 0, got -1"));
    std::fs::write(
        &bad,
        r#"{"gravity_m_s2": 9.81, "links": [{"length_m": 0.4}]}"#,
    )
    .unwrap();
    let out = cli(&[
        "inverse-dynamics",
        "--arm",
        bad.to_str().unwrap(),
        "--q",
        "0",
        "--qd",
        "0",
        "--qdd",
        "0",
    ]);
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("missing field `mass_kg`"));
    let _ = std::fs::remove_file(bad);
}

#[test]
fn stability_json_reports_modes_of_its_matrix_and_the_limits() {
    let out = cli(&["stability", "--beta", "0.5", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), v["state_matrix"].as_array().unwrap().len());
    for m in modes {
        for k in ["re", "im", "frequency_hz", "damping_ratio"] {
            assert!(m[k].as_f64().unwrap().is_finite(), "{k} in {m}");
        }
    }
    // The README's numbers at β = 0.5: limit 1.038 at 1.07 Hz, ringing from 0.948.
    let limit = v["alpha_limit"].as_f64().unwrap();
    assert!((limit - 1.0376).abs() < 1e-3, "{limit}");
    assert!((v["limit_frequency_hz"].as_f64().unwrap() - 1.070).abs() < 0.01);
    assert!((v["ringing_alpha"].as_f64().unwrap() - 0.948).abs() < 2e-3);
}

/// `bode --json`: the issue's fields, finite; at β = 0 its gain margin takes α = 0.85 to the
/// α limit of `stability` (1.026, docs/frequency-response.md).
#[test]
fn bode_json_has_the_responses_and_the_margins() {
    let out = cli(&["bode", "--alpha", "0.85", "--beta", "0", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for curve in ["admittance", "rig", "ideal", "loop"] {
        let n = v[curve]["frequency_hz"].as_array().unwrap().len();
        assert_eq!(n, 161, "{curve}");
        for k in ["frequency_hz", "magnitude_db", "phase_deg"] {
            let values = v[curve][k].as_array().unwrap();
            assert_eq!(values.len(), n);
            assert!(
                values.iter().all(|x| x.as_f64().unwrap().is_finite()),
                "{curve}.{k}"
            );
        }
    }
    let gm = v["gain_margin_db"].as_f64().unwrap();
    let limit = v["alpha_limit"].as_f64().unwrap();
    assert!(
        (0.85 * 10f64.powf(gm / 20.0) / limit - 1.0).abs() < 1e-4,
        "{gm} dB, {limit}"
    );
    assert!((v["phase_crossover_hz"].as_f64().unwrap() - 1.514).abs() < 0.01);
    // At β = 0, L(0) = 0: the margin to hunting is the gain margin.
    assert_eq!(v["hunting_margin_db"], v["gain_margin_db"]);
    // Below α ≈ 1 the loop gain stays under 1: no phase margin.
    assert!(v["phase_margin_deg"].is_null() && v["gain_crossover_hz"].is_null());
    // With the law off there is no loop gain, and the SVG is one document.
    let off: serde_json::Value =
        serde_json::from_slice(&cli(&["bode", "--alpha", "0", "--beta", "0", "--json"]).stdout)
            .unwrap();
    assert!(off["loop"].is_null() && off["gain_margin_db"].is_null());
    let file = std::env::temp_dir().join(format!("bode-{}.svg", std::process::id()));
    let out = cli(&["bode", "--svg", file.to_str().unwrap()]);
    assert!(out.status.success());
    let svg = std::fs::read_to_string(&file).unwrap();
    assert_eq!(svg.matches("</svg>").count(), 1, "one SVG document");
    let _ = std::fs::remove_file(file);
}

#[test]
fn stability_flags_are_refused_by_name_with_their_range() {
    for (args, msg) in [
        (
            &["stability", "--beta", "1.5"][..],
            "--beta must be a number in [0, 1.2]",
        ),
        (
            &["bode", "--alpha", "2.5"][..],
            "--alpha must be a number in [0, 1.2]",
        ),
        (
            &["stability", "--filter-order", "3"][..],
            "--filter-order must be a whole number (2 or 4)",
        ),
        (
            &["stability", "--law", "gain-current"][..],
            "--law must be variable or gain-voltage",
        ),
        (
            &["stability-map", "--alpha-steps", "1"][..],
            "--alpha-steps must be a whole number in [2, 100]",
        ),
        (
            &["stability", "--hat-error", "J=0.9"][..],
            "--hat-error must be a number in [-0.5, 0.5]",
        ),
    ] {
        let out = cli(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(msg), "{args:?}: {err}");
    }
}

#[test]
fn the_nonlinear_map_fills_every_cell_and_reports_its_wall_time() {
    let out = cli(&[
        "stability-map",
        "--nonlinear",
        "--alpha-steps",
        "4",
        "--beta-steps",
        "3",
        "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 12);
    assert!(cells
        .iter()
        .all(|c| ["stable", "rings", "hunts", "runs away"].contains(&c.as_str().unwrap())));
    assert!(v["wall_time_s"].as_f64().unwrap() > 0.0 && v["threads"].as_u64().unwrap() >= 1);
    // β = 1.2 (the top row) has negative damping: it runs away at every α.
    assert!(cells[8..].iter().all(|c| c == "runs away"), "{cells:?}");
}

#[test]
fn estimators_prints_the_arena_table_as_json() {
    let out = cli(&["estimators", "--scenario", "fig7a", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["scenario"], "fig7a");
    let rows = v["rows"].as_array().unwrap();
    let ids: Vec<&str> = rows.iter().map(|r| r["id"].as_str().unwrap()).collect();
    assert_eq!(ids, ["eq5", "dob", "momentum", "kalman"]);
    for r in rows {
        // Every estimator covers 63 % of the 9.81 mN m step within 50 ms at its default.
        let lag = r["lag_63_s"].as_f64().unwrap();
        assert!(lag > 0.0 && lag < 0.05, "{r}");
        assert!(r.get("bias_nm").is_none(), "no bias window in a step: {r}");
    }
    let out = cli(&["estimators", "--scenario", "nowhere"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("fig7a, drag, below-static, arm-collision"),
        "{err}"
    );
}

#[test]
fn identify_prints_the_four_hats_with_standard_errors() {
    let out = cli(&["identify", "--ideal-sensors", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // The bare rig as calibrated (power_assist::calibration): J = 5.272e-5 + M r² =
    // 1.527e-4 kg m², F_b = 3.545e-4 N m s/rad, F_c = 9.81e-3 N m, g = −M g r = −0.0981 N m
    // (within 0.5 %, the identification test's bound).
    let rig = power_assist::plant::WinchParams::default();
    for (key, truth) in [
        ("inertia_kg_m2", rig.inertia_kg_m2()),
        ("viscous_nm_s_per_rad", rig.viscous_nm_s_per_rad),
        ("coulomb_nm", 9.81e-3),
        ("gravity_nm", -0.0981),
    ] {
        let x = v[key].as_f64().unwrap();
        assert!((x - truth).abs() <= 0.005 * truth.abs(), "{key}: {x}");
        assert!(v["std"][key].as_f64().unwrap() > 0.0, "{key}'s std");
    }
    let out = cli(&["identify", "--excitation", "square"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("multisine or chirp"));
}

/// `identify --known-weight-kg` takes what the excitation can hold: up to 0.15 kg, with the
/// chirp and the multisine alike. A defect accepted up to 2 kg and failed above about 0.36 kg
/// (0.15 with the chirp) with "velocity A/D saturated" and no flag named.
#[test]
fn identify_takes_the_known_weights_the_excitation_can_hold() {
    for excitation in ["multisine", "chirp"] {
        let out = cli(&[
            "identify",
            "--known-weight-kg",
            "0.15",
            "--excitation",
            excitation,
        ]);
        assert!(
            out.status.success(),
            "{excitation}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let out = cli(&["identify", "--known-weight-kg", "0.4"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--known-weight-kg must be a number in [0.01, 0.15], got 0.4"),
        "{err}"
    );
}

/// Issue 28's smaller refusals: each names the flag the user typed, with its range, on one
/// line (they named an internal parameter, printed a whole usage, named a library function,
/// or wrote a header-only CSV with exit 0).
#[test]
fn refusals_name_the_flag_on_one_line() {
    let refused = |args: &[&str], expect: &str| {
        let out = cli(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        assert!(err.contains(expect), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    };
    refused(
        &["stability", "--differentiator-rolloff-hz", "0.5"],
        "--differentiator-rolloff-hz must be 0 (none) or in [1, 50] Hz, got 0.5",
    );
    refused(
        &[
            "stability",
            "--hat-error",
            "Kt=-0.5",
            "--hat-error",
            "Ka=-0.5",
        ],
        "the hat errors Kt and Ka together (--hat-error Kt=, Ka=)",
    );
    refused(
        &["estimators", "--bogus"],
        "unknown flag '--bogus' (valid: --scenario",
    );
    refused(
        &["identify", "--bogus"],
        "unknown flag '--bogus' (valid: --excitation",
    );
    refused(
        &[
            "estimators",
            "--scenario",
            "arm-collision",
            "--svg",
            "/tmp/never.svg",
        ],
        "arm-collision runs the arm and has no SVG",
    );
    refused(
        &["simulate", "--duration-s", "1e-4"],
        "--duration-s must be a number in [0.00026, 60], got 1e-4",
    );
    refused(
        &["simulate", "--alpha", "1", "--ideal-sensors"],
        "--alpha (with ideal sensors",
    );
    // From the second reliability review: an endless file read without bound (3 GB in 4 s),
    // two output forms at once, and a subcommand without --help.
    refused(
        &["inverse-dynamics", "--arm", "/dev/zero"],
        "an arm description must be at most 1048576 bytes",
    );
    refused(
        &["reproduce", "--json", "--markdown"],
        "--json and --markdown: choose one",
    );
    let help = cli(&["inverse-dynamics", "--help"]);
    assert!(help.status.success() && String::from_utf8_lossy(&help.stdout).starts_with("usage:"));
}

/// docs/reproduction.md carries the report's table as `reproduce --markdown` writes it, between
/// its two markers: a number the model changes must change there too, or this fails.
#[test]
fn the_reproduction_doc_holds_the_reports_table() {
    let out = cli(&["reproduce", "--markdown"]);
    assert!(out.status.success());
    let table = String::from_utf8(out.stdout).unwrap();
    let doc = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../docs/reproduction.md"
    ))
    .unwrap();
    let inside = doc
        .split("<!-- reproduce --markdown: begin -->\n")
        .nth(1)
        .and_then(|rest| rest.split("<!-- reproduce --markdown: end -->").next())
        .expect("docs/reproduction.md has the table's markers");
    assert_eq!(
        inside.trim_end(),
        table.trim_end(),
        "regenerate it with `power-assist reproduce --markdown`"
    );
}
