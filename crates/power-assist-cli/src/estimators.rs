//! `power-assist estimators` (the arena's table for one test input) and `power-assist
//! identify` (the excitation experiment and least squares).

use power_assist::error::echo;
use power_assist::estimators::{self as est, ArenaScenario, ArenaTable, EstimatorSettings};
use power_assist::identification::{identify as run_identify, Excitation, Experiment, Waveform};
use power_assist::params::{self, Spec};
use power_assist::sensors::SensorParams;

use crate::simulate::value;
use crate::{json_str, num};

/// The known weight for K̂_t (kg). Up to 0.15 kg: heavier, the excitation's soft position
/// loop lets the weight out of the velocity A/D's range within the first 0.25 s (measured on
/// the rig's sensors: the chirp holds up to 0.15 kg, the multisine up to 0.36 kg), and the
/// run cannot identify anything. A defect accepted up to 2 kg and then failed without naming
/// the flag.
const KNOWN_MASS: Spec = Spec {
    name: "known_mass_kg",
    unit: "kg",
    min: 0.01,
    max: 0.15,
    default: 0.1,
    doc: "a known weight hung for a second run, which identifies K̂_t",
};

fn scenario_ids() -> String {
    est::ARENA_SCENARIOS
        .iter()
        .map(|s| s.id())
        .collect::<Vec<_>>()
        .join(", ")
}

fn estimators_help() -> String {
    format!(
        "usage: power-assist estimators --scenario NAME [--ideal-sensors] [--dob-bandwidth-rad-s G] [--momentum-gain-per-s K] [--kalman-drift-nm-per-sqrt-s Q] [--json] [--svg FILE]\n  --svg: the true and estimated torques over time (the winch's scenarios)\n  NAME: {}\n  G in [{}, {}] (default {}), K in [{}, {}] (default {}), Q in [{}, {}] (default {})\n",
        scenario_ids(),
        params::DOB_BANDWIDTH.min,
        params::DOB_BANDWIDTH.max,
        params::DOB_BANDWIDTH.default,
        params::MOMENTUM_GAIN.min,
        params::MOMENTUM_GAIN.max,
        params::MOMENTUM_GAIN.default,
        params::KALMAN_DRIFT.min,
        params::KALMAN_DRIFT.max,
        params::KALMAN_DRIFT.default,
    )
}

/// `power-assist estimators`.
pub fn estimators(args: &[String]) -> Result<String, String> {
    let (mut scenario, mut json, mut ideal) = (None, false, false);
    let mut svg: Option<String> = None;
    let mut settings = EstimatorSettings::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--help" | "-h" => return Ok(estimators_help()),
            "--json" => json = true,
            "--ideal-sensors" => ideal = true,
            "--svg" => svg = Some(it.next().ok_or("--svg needs a file to write")?.clone()),
            "--scenario" => {
                let name = it
                    .next()
                    .ok_or_else(|| format!("--scenario needs a name: one of {}", scenario_ids()))?;
                scenario = Some(ArenaScenario::from_id(name).ok_or_else(|| {
                    format!(
                        "--scenario must be one of {}, got '{}'",
                        scenario_ids(),
                        echo(name)
                    )
                })?);
            }
            "--dob-bandwidth-rad-s" => {
                settings.dob_bandwidth_rad_s = value(a, it.next(), &params::DOB_BANDWIDTH)?
            }
            "--momentum-gain-per-s" => {
                settings.momentum_gain_per_s = value(a, it.next(), &params::MOMENTUM_GAIN)?
            }
            "--kalman-drift-nm-per-sqrt-s" => {
                settings.kalman_drift_nm_per_sqrt_s = value(a, it.next(), &params::KALMAN_DRIFT)?
            }
            other => {
                return Err(format!(
                    "estimators: unknown flag '{}' (valid: --scenario, --ideal-sensors, --dob-bandwidth-rad-s, --momentum-gain-per-s, --kalman-drift-nm-per-sqrt-s, --json, --svg; see --help)",
                    echo(other)
                ))
            }
        }
    }
    let scenario = scenario
        .ok_or_else(|| format!("estimators needs --scenario: one of {}", scenario_ids()))?;
    let sensors = if ideal {
        SensorParams::ideal()
    } else {
        SensorParams::default()
    };
    if let Some(file) = &svg {
        if scenario == ArenaScenario::ArmCollision {
            return Err("--svg draws the winch's scenarios (fig7a, drag, below-static); arm-collision runs the arm and has no SVG: use --json".into());
        }
        write_overlay(file, scenario, &settings, sensors)?;
    }
    let table = est::table(scenario, &settings, sensors).map_err(|e| e.to_string())?;
    Ok(if json {
        table_json(&table, &settings)
    } else {
        table_text(&table)
    })
}

/// The metric columns: JSON key, table heading, scale to the table's unit, which `applies`.
const COLUMNS: [(&str, &str, f64, Option<usize>); 6] = [
    ("rms_error_nm", "RMS error mN m", 1e3, None),
    ("lag_63_s", "lag 63% ms", 1e3, Some(0)),
    ("noise_rms_nm", "noise mN m", 1e3, Some(1)),
    ("bias_nm", "bias mN m", 1e3, Some(2)),
    ("detection_delay_s", "detect ms", 1e3, Some(3)),
    (
        "peak_before_contact_nm",
        "peak pre-contact N m",
        1.0,
        Some(3),
    ),
];

fn metric_values(m: &est::Metrics) -> [Option<f64>; 6] {
    [
        Some(m.rms_error_nm),
        m.lag_63_s,
        m.noise_rms_nm,
        m.bias_nm,
        m.detection_delay_s,
        m.peak_before_contact_nm,
    ]
}

/// `{"scenario":…,"title":…,"settings":{…},"threshold_nm":…,"rows":[{"id":…,"name":…,
/// "rms_error_nm":…,…}]}`; a metric that does not apply is absent, one never reached is null.
fn table_json(t: &ArenaTable, s: &EstimatorSettings) -> String {
    let rows: Vec<String> = t
        .rows
        .iter()
        .map(|r| {
            let mut fields = vec![
                format!("\"id\":{}", json_str(&r.id)),
                format!("\"name\":{}", json_str(&r.name)),
            ];
            for ((key, _, _, applies), v) in COLUMNS.iter().zip(metric_values(&r.metrics)) {
                if applies.is_none_or(|i| t.applies[i]) {
                    fields.push(format!("\"{key}\":{}", num(v)));
                }
            }
            format!("{{{}}}", fields.join(","))
        })
        .collect();
    format!(
        "{{\"scenario\":{},\"title\":{},\"settings\":{{\"dob_bandwidth_rad_s\":{},\"momentum_gain_per_s\":{},\"kalman_drift_nm_per_sqrt_s\":{}}},\"threshold_nm\":{},\"rows\":[{}]}}\n",
        json_str(t.scenario.id()),
        json_str(t.scenario.title()),
        num(Some(s.dob_bandwidth_rad_s)),
        num(Some(s.momentum_gain_per_s)),
        num(Some(s.kalman_drift_nm_per_sqrt_s)),
        num(Some(est::COLLISION_THRESHOLD_NM)),
        rows.join(",")
    )
}

fn table_text(t: &ArenaTable) -> String {
    let cols: Vec<_> = COLUMNS
        .iter()
        .enumerate()
        .filter(|(_, c)| c.3.is_none_or(|i| t.applies[i]))
        .collect();
    let mut out = format!(
        "{}: {}\n{:<28}",
        t.scenario.id(),
        t.scenario.title(),
        "estimator"
    );
    for (_, c) in &cols {
        out.push_str(&format!(" {:>20}", c.1));
    }
    out.push('\n');
    for r in &t.rows {
        let v = metric_values(&r.metrics);
        out.push_str(&format!("{:<28}", r.name));
        for (i, c) in &cols {
            let cell = v[*i].map_or_else(|| "never".to_string(), |x| format!("{:.3}", x * c.2));
            out.push_str(&format!(" {cell:>20}"));
        }
        out.push('\n');
    }
    if t.applies[3] {
        out.push_str(&format!(
            "detection threshold {} N m (a crossing before contact is a false alarm)\n",
            est::COLLISION_THRESHOLD_NM
        ));
    }
    out
}

fn identify_help() -> String {
    "usage: power-assist identify [--excitation multisine|chirp] [--ideal-sensors] [--noise-rad-s X] [--known-weight-kg M] [--json]\n  the bare rig (no auxiliary weight); X: tacho noise in [0, 2] rad/s; M in [0.01, 0.15] kg identifies K_t from a second run\n".to_string()
}

/// `power-assist identify`.
pub fn identify(args: &[String]) -> Result<String, String> {
    let mut x = Experiment::default();
    let (mut json, mut ideal, mut noise) = (false, false, 0.0);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--help" | "-h" => return Ok(identify_help()),
            "--json" => json = true,
            "--ideal-sensors" => ideal = true,
            "--excitation" => {
                let name = it
                    .next()
                    .ok_or("--excitation needs a waveform: multisine or chirp")?;
                x.excitation = Excitation {
                    waveform: Waveform::from_name(name).ok_or_else(|| {
                        format!(
                            "--excitation must be multisine or chirp, got '{}'",
                            echo(name)
                        )
                    })?,
                    ..x.excitation
                };
            }
            "--noise-rad-s" => noise = value(a, it.next(), &params::VELOCITY_NOISE)?,
            "--known-weight-kg" => x.known_mass_kg = Some(value(a, it.next(), &KNOWN_MASS)?),
            other => {
                return Err(format!(
                    "identify: unknown flag '{}' (valid: --excitation, --ideal-sensors, --noise-rad-s, --known-weight-kg, --json; see --help)",
                    echo(other)
                ))
            }
        }
    }
    x.sensors = if ideal {
        SensorParams::ideal()
    } else {
        SensorParams {
            velocity_noise_rad_s: noise,
            ..SensorParams::default()
        }
    };
    if ideal && noise > 0.0 {
        return Err(
            "--noise-rad-s adds noise to the rig's sensors; ideal sensors have none".into(),
        );
    }
    let r = run_identify(&x).map_err(|e| e.to_string())?;
    Ok(if json {
        identify_json(&r)
    } else {
        identify_text(&r)
    })
}

/// The four (or five) values as JSON fields.
fn estimate_fields(e: &power_assist::identification::Estimate, with_kt: bool) -> String {
    let mut s = format!(
        "\"inertia_kg_m2\":{:e},\"viscous_nm_s_per_rad\":{:e},\"coulomb_nm\":{:e},\"gravity_nm\":{:e}",
        e.inertia_kg_m2, e.viscous_nm_s_per_rad, e.coulomb_nm, e.gravity_nm
    );
    if with_kt {
        s.push_str(&format!(
            ",\"torque_constant_nm_per_a\":{:e}",
            e.torque_constant_nm_per_a
        ));
    }
    s
}

fn identify_json(r: &power_assist::identification::Identification) -> String {
    let kt = r.torque_constant_identified;
    let notes: Vec<String> = r.notes.iter().map(|n| json_str(n)).collect();
    format!(
        "{{{},\"std\":{{{}}},\"samples_used\":{},\"residual_rms\":{:e},\"notes\":[{}]}}\n",
        estimate_fields(&r.value, kt),
        estimate_fields(&r.std, kt),
        r.samples_used,
        r.residual_rms,
        notes.join(",")
    )
}

fn identify_text(r: &power_assist::identification::Identification) -> String {
    let (v, s) = (&r.value, &r.std);
    let mut out = String::from("parameter                 value          std error   unit\n");
    let mut line = |name: &str, x: f64, sd: f64, unit: &str| {
        out.push_str(&format!("{name:<25} {x:<14.6e} {sd:<11.2e} {unit}\n"));
    };
    line("inertia J", v.inertia_kg_m2, s.inertia_kg_m2, "kg m^2");
    line(
        "viscous F_b",
        v.viscous_nm_s_per_rad,
        s.viscous_nm_s_per_rad,
        "N m s/rad",
    );
    line("Coulomb F_c", v.coulomb_nm, s.coulomb_nm, "N m");
    line("gravity g", v.gravity_nm, s.gravity_nm, "N m");
    if r.torque_constant_identified {
        line(
            "torque constant K_t",
            v.torque_constant_nm_per_a,
            s.torque_constant_nm_per_a,
            "N m/A",
        );
    } else {
        out.push_str(
            "torque constant K_t       assumed (Table 1); --known-weight-kg identifies it\n",
        );
    }
    out.push_str(&format!(
        "{} samples, residual RMS {:.3e} {}; static friction is not identifiable from sliding data\n",
        r.samples_used,
        r.residual_rms,
        if r.torque_constant_identified { "A" } else { "N m" }
    ));
    for n in &r.notes {
        out.push_str(&format!("note: {n}\n"));
    }
    out
}

/// The true T_o and every estimate of a winch scenario as an SVG chart (mN m over time).
fn write_overlay(
    file: &str,
    scenario: ArenaScenario,
    settings: &EstimatorSettings,
    sensors: SensorParams,
) -> Result<(), String> {
    use power_assist::estimators::EstimatorKind;
    use power_assist_plot::{Chart, Series, Style};
    let run = est::run_scenario(scenario, settings, sensors).map_err(|e| e.to_string())?;
    // A step: its first 0.3 s, where the lags differ.
    let x_range = (scenario == ArenaScenario::Fig7aStep).then_some((0.0, 0.3));
    let t_end = x_range.map_or(f64::INFINITY, |r| r.1);
    let curve = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
        (0..run.samples.len())
            .filter(|i| run.samples[*i].t_s <= t_end)
            .map(|i| (run.samples[i].t_s, 1e3 * f(i)))
            .collect()
    };
    // The noisiest (the Kalman filter at its default) first, underneath; the truth on top.
    let mut series: Vec<Series> = EstimatorKind::ALL
        .iter()
        .enumerate()
        .rev()
        .map(|(k, kind)| Series {
            label: kind.name().into(),
            points: curve(&|i| run.estimates[i][k]),
            style: Style::Truth(k),
        })
        .collect();
    series.push(Series {
        label: "true T_o".into(),
        points: curve(&|i| run.samples[i].manual_torque_nm),
        style: Style::Theory,
    });
    let chart = Chart {
        title: format!("Estimators: {}", scenario.title()),
        x_label: "t (s)".into(),
        y_label: "manual torque (mN m)".into(),
        x_range,
        y_range: None,
        min_span: 1.0,
        series,
    };
    crate::stability::write_svg(file, |area| {
        power_assist_plot::draw(area, &chart, 16).map_err(|e| e.to_string())
    })
}
