//! The page's settings: what the controls, the URL and an imported JSON file hold. Parsed
//! strictly: every value must be present, of the right kind and within its range; a message
//! names the first one that is not, and nothing is applied.

use power_assist::assist::{AssistLaw, Compensation, BETA_RANGE, GAMMA_DELTA_RANGE};
use power_assist::closed_loop::LoopParams;
use power_assist::detector::{HatErrors, TorqueSource};
use power_assist::error::echo;
use power_assist::experiments::{Protocol, Scenario, START_THETA_RAD};
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;
use serde_json::{Map, Value};

/// A number setting: its key, range and slider step, shared with the page's controls.
pub struct NumberSetting {
    /// JSON / URL key, and the id of the page's range input.
    pub key: &'static str,
    /// Lowest valid value.
    pub min: f64,
    /// Highest valid value.
    pub max: f64,
}

/// α's range on the page: up to 1.1, past the stability limit (Sec. 4.4).
pub const NUMBERS: [NumberSetting; 14] = [
    NumberSetting {
        key: "alpha",
        min: 0.0,
        max: 1.1,
    },
    NumberSetting {
        key: "beta",
        min: BETA_RANGE.0,
        max: BETA_RANGE.1,
    },
    NumberSetting {
        key: "gamma",
        min: GAMMA_DELTA_RANGE.0,
        max: GAMMA_DELTA_RANGE.1,
    },
    NumberSetting {
        key: "delta",
        min: GAMMA_DELTA_RANGE.0,
        max: GAMMA_DELTA_RANGE.1,
    },
    NumberSetting {
        key: "gain",
        min: 1.0,
        max: 20.0,
    },
    NumberSetting {
        key: "cutoff_hz",
        min: 1.0,
        max: 100.0,
    },
    NumberSetting {
        key: "tacho_ripple",
        min: 0.0,
        max: 0.2,
    },
    NumberSetting {
        key: "noise_rad_s",
        min: 0.0,
        max: 2.0,
    },
    NumberSetting {
        key: "hat_j",
        min: -0.5,
        max: 0.5,
    },
    NumberSetting {
        key: "hat_fb",
        min: -0.5,
        max: 0.5,
    },
    NumberSetting {
        key: "hat_fc",
        min: -0.5,
        max: 0.5,
    },
    NumberSetting {
        key: "hat_kt",
        min: -0.5,
        max: 0.5,
    },
    NumberSetting {
        key: "home_stiffness",
        min: 0.0,
        max: 1.0e-3,
    },
    NumberSetting {
        key: "key_force_n",
        min: 0.1,
        max: 10.0,
    },
];

/// Boolean settings.
pub const FLAGS: [&str; 6] = [
    "alpha_on",
    "beta_on",
    "gamma_on",
    "delta_on",
    "aux_weight",
    "ideal_sensors",
];

/// The laws by their page names.
pub const LAWS: [&str; 4] = ["off", "gain-current", "gain-voltage", "variable"];

/// Every setting of the page.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Assist law: one of [`LAWS`].
    pub law: String,
    /// Number settings, in [`NUMBERS`] order.
    pub numbers: [f64; 14],
    /// Boolean settings, in [`FLAGS`] order.
    pub flags: [bool; 6],
    /// The detector's motor-torque source: `current` or `voltage`.
    pub torque_source: String,
    /// The preset these settings came from, or `custom`.
    pub preset: String,
}

fn index(key: &str) -> usize {
    NUMBERS
        .iter()
        .position(|n| n.key == key)
        .expect("known number key")
}

fn flag_index(key: &str) -> usize {
    FLAGS
        .iter()
        .position(|f| *f == key)
        .expect("known flag key")
}

impl Default for Settings {
    /// Fig. 7(a)'s gains without the auxiliary weight: a light weight to drag by hand.
    fn default() -> Self {
        let mut s = Self {
            law: "variable".into(),
            numbers: [
                0.0, 0.0, 1.0, 1.0, 2.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
            ],
            flags: [true, true, true, true, false, false],
            torque_source: "current".into(),
            preset: "custom".into(),
        };
        s.numbers[index("cutoff_hz")] = power_assist::paper::FILTER_CUTOFF_HZ;
        s
    }
}

/// Preset ids of the page: the paper's scenarios plus free handling (Sec. 4.5).
pub const PRESETS: [&str; 15] = [
    "gravity-only",
    "fig7a",
    "fig7b",
    "fig7c",
    "fig7d",
    "fig8a",
    "fig8b",
    "fig8c",
    "fig8-beta1",
    "fig9a",
    "fig9b",
    "fig9c",
    "fig9d",
    "free-handling",
    "custom",
];

fn number_of(key: &str, v: &Value, s: &NumberSetting) -> Result<f64, String> {
    let range = format!("a number in [{}, {}]", s.min, s.max);
    let x = match v {
        Value::Number(n) => n.as_f64(),
        Value::String(t) => t.trim().parse::<f64>().ok(),
        _ => None,
    };
    match x {
        Some(x) if x.is_finite() && x >= s.min && x <= s.max => Ok(x),
        _ => Err(format!(
            "{key} must be {range}, got {}",
            echo(&v.to_string())
        )),
    }
}

fn flag_of(key: &str, v: &Value) -> Result<bool, String> {
    match v {
        Value::Bool(b) => Ok(*b),
        Value::String(t) if t == "true" || t == "1" => Ok(true),
        Value::String(t) if t == "false" || t == "0" => Ok(false),
        Value::Number(n) if n.as_f64() == Some(1.0) => Ok(true),
        Value::Number(n) if n.as_f64() == Some(0.0) => Ok(false),
        _ => Err(format!(
            "{key} must be true or false, got {}",
            echo(&v.to_string())
        )),
    }
}

fn choice_of(key: &str, v: &Value, choices: &[&str]) -> Result<String, String> {
    match v {
        Value::String(t) if choices.contains(&t.as_str()) => Ok(t.clone()),
        _ => Err(format!(
            "{key} must be one of {}, got {}",
            choices.join(", "),
            echo(&v.to_string())
        )),
    }
}

impl Settings {
    /// Parses a JSON object holding every setting (numbers may be numeric strings, flags
    /// `true`/`false`/`1`/`0`, as a URL gives them). Unknown or missing keys are errors.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let v: Value =
            serde_json::from_str(text).map_err(|e| format!("settings are not valid JSON: {e}"))?;
        let obj = v.as_object().ok_or("settings must be a JSON object")?;
        Self::from_map(obj)
    }

    /// As [`Settings::from_json`], from a parsed object.
    pub fn from_map(obj: &Map<String, Value>) -> Result<Self, String> {
        for key in obj.keys() {
            let known = key == "law"
                || key == "torque_source"
                || key == "preset"
                || NUMBERS.iter().any(|n| n.key == key)
                || FLAGS.contains(&key.as_str());
            if !known {
                return Err(format!("unknown setting '{}'", echo(key)));
            }
        }
        let get = |key: &str, what: &str| {
            obj.get(key)
                .ok_or_else(|| format!("missing setting '{key}' ({what})"))
        };
        let mut s = Self {
            law: choice_of(
                "law",
                get("law", "one of off, gain-current, gain-voltage, variable")?,
                &LAWS,
            )?,
            torque_source: choice_of(
                "torque_source",
                get("torque_source", "current or voltage")?,
                &["current", "voltage"],
            )?,
            preset: choice_of("preset", get("preset", "a preset id or custom")?, &PRESETS)?,
            ..Self::default()
        };
        for (i, n) in NUMBERS.iter().enumerate() {
            let what = format!("a number in [{}, {}]", n.min, n.max);
            s.numbers[i] = number_of(n.key, get(n.key, &what)?, n)?;
        }
        for (i, f) in FLAGS.iter().enumerate() {
            s.flags[i] = flag_of(f, get(f, "true or false")?)?;
        }
        // The whole run must be buildable too (cross-parameter rules).
        power_assist::closed_loop::ClosedLoop::new(s.loop_params()).map_err(|e| e.to_string())?;
        // A preset with changed settings is no longer the paper's experiment: it is custom,
        // so that the paper's table is never shown beside a run it does not describe.
        if s.preset != "custom" {
            let own = Self::preset(
                &s.preset,
                power_assist::experiments::preset(&s.preset).as_ref(),
            )?;
            if own.loop_params() != s.loop_params() {
                s.preset = "custom".into();
            }
        }
        Ok(s)
    }

    /// The settings as a JSON object (numbers as numbers, flags as booleans).
    pub fn to_json(&self) -> String {
        let mut m = Map::new();
        m.insert("law".into(), Value::from(self.law.clone()));
        m.insert(
            "torque_source".into(),
            Value::from(self.torque_source.clone()),
        );
        m.insert("preset".into(), Value::from(self.preset.clone()));
        for (i, n) in NUMBERS.iter().enumerate() {
            m.insert(n.key.into(), Value::from(self.numbers[i]));
        }
        for (i, f) in FLAGS.iter().enumerate() {
            m.insert((*f).into(), Value::from(self.flags[i]));
        }
        Value::Object(m).to_string()
    }

    /// A number by key.
    pub fn number(&self, key: &str) -> f64 {
        self.numbers[index(key)]
    }

    /// A flag by key.
    pub fn flag(&self, key: &str) -> bool {
        self.flags[flag_index(key)]
    }

    fn set_number(&mut self, key: &str, v: f64) {
        self.numbers[index(key)] = v;
    }

    fn set_flag(&mut self, key: &str, v: bool) {
        self.flags[flag_index(key)] = v;
    }

    /// The compensation gains in force: a term switched off counts as 0.
    pub fn compensation(&self) -> Compensation {
        let term = |k: &str| {
            if self.flag(&format!("{k}_on")) {
                self.number(k)
            } else {
                0.0
            }
        };
        Compensation {
            home_stiffness_nm_per_rad: self.number("home_stiffness"),
            home_theta_rad: START_THETA_RAD,
            ..Compensation::new(term("alpha"), term("beta"), term("gamma"), term("delta"))
        }
    }

    /// The assist law in force.
    pub fn law(&self) -> AssistLaw {
        let gain = self.number("gain");
        match self.law.as_str() {
            "off" => AssistLaw::Off,
            "gain-current" => AssistLaw::GainCurrent { gain },
            "gain-voltage" => AssistLaw::GainVoltage { gain },
            _ => AssistLaw::Variable(self.compensation()),
        }
    }

    /// The model's parameters for these settings (initial state: at rest at the start depth).
    pub fn loop_params(&self) -> LoopParams {
        let winch = if self.flag("aux_weight") {
            WinchParams::with_aux_weight()
        } else {
            WinchParams::default()
        };
        LoopParams {
            winch,
            sensors: SensorParams {
                ideal: self.flag("ideal_sensors"),
                cutoff_hz: self.number("cutoff_hz"),
                tacho_ripple_fraction: self.number("tacho_ripple"),
                velocity_noise_rad_s: self.number("noise_rad_s"),
                accel_noise_rad_s2: 10.0 * self.number("noise_rad_s"),
                ..SensorParams::default()
            },
            law: self.law(),
            hat_errors: HatErrors {
                inertia: self.number("hat_j"),
                viscous: self.number("hat_fb"),
                coulomb: self.number("hat_fc"),
                torque_constant: self.number("hat_kt"),
                ..HatErrors::default()
            },
            torque_source: if self.torque_source == "voltage" {
                TorqueSource::Voltage
            } else {
                TorqueSource::Current
            },
            initial_theta_rad: START_THETA_RAD,
            ..LoopParams::default()
        }
    }

    /// The settings of a preset: the paper's gains and rig, realistic sensors, exact hats.
    pub fn preset(id: &str, scenario: Option<&Scenario>) -> Result<Self, String> {
        let mut s = Self {
            preset: id.to_string(),
            law: "variable".into(),
            ..Self::default()
        };
        if id == "free-handling" {
            // Sec. 4.5: α = 0.85, β = 0.8, γ = δ = 1, no auxiliary weight.
            for (k, v) in [
                ("alpha", 0.85),
                ("beta", 0.8),
                ("gamma", 1.0),
                ("delta", 1.0),
            ] {
                s.set_number(k, v);
            }
            return Ok(s);
        }
        let sc = scenario.ok_or_else(|| format!("unknown preset '{id}'"))?;
        let g = sc
            .gains()
            .ok_or_else(|| format!("preset '{id}' has no gains"))?;
        for (k, v) in [
            ("alpha", g.alpha),
            ("beta", g.beta),
            ("gamma", g.gamma),
            ("delta", g.delta),
        ] {
            s.set_number(k, v);
            s.set_flag(&format!("{k}_on"), true);
        }
        s.set_flag("aux_weight", sc.protocol == Protocol::Step);
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defect this guards against: `?preset=fig7a&alpha=1.1` ran α = 1.1 beside Fig. 7(a)'s
    /// paper table.
    #[test]
    fn a_preset_with_changed_settings_is_custom() {
        let own =
            Settings::preset("fig7a", power_assist::experiments::preset("fig7a").as_ref()).unwrap();
        let mut v: Value = serde_json::from_str(&own.to_json()).unwrap();
        assert_eq!(Settings::from_json(&v.to_string()).unwrap().preset, "fig7a");
        v["alpha"] = Value::from(1.1);
        assert_eq!(
            Settings::from_json(&v.to_string()).unwrap().preset,
            "custom"
        );
        // A setting that does not touch the physics keeps the preset.
        let mut v: Value = serde_json::from_str(&own.to_json()).unwrap();
        v["key_force_n"] = Value::from(3.0);
        assert_eq!(Settings::from_json(&v.to_string()).unwrap().preset, "fig7a");
    }

    #[test]
    fn long_values_are_cut_in_messages() {
        let mut v: Value = serde_json::from_str(&Settings::default().to_json()).unwrap();
        v["alpha"] = Value::from(format!("1{}\n", "0".repeat(300)));
        let e = Settings::from_json(&v.to_string()).unwrap_err();
        assert!(e.len() < 120 && !e.contains('\n'), "{e}");
    }

    #[test]
    fn round_trip_through_json() {
        let s = Settings::default();
        assert_eq!(Settings::from_json(&s.to_json()).unwrap(), s);
    }

    #[test]
    fn bad_values_are_named_with_their_range() {
        let mut v: Value = serde_json::from_str(&Settings::default().to_json()).unwrap();
        v["alpha"] = Value::from("abc");
        let e = Settings::from_json(&v.to_string()).unwrap_err();
        assert_eq!(e, "alpha must be a number in [0, 1.1], got \"abc\"");
        v["alpha"] = Value::from(2.0);
        assert!(Settings::from_json(&v.to_string())
            .unwrap_err()
            .starts_with("alpha must be"));
        v["alpha"] = Value::from(0.5);
        v.as_object_mut().unwrap().remove("beta");
        assert_eq!(
            Settings::from_json(&v.to_string()).unwrap_err(),
            "missing setting 'beta' (a number in [0, 1.2])"
        );
        assert!(Settings::from_json("{\"nope\":1}")
            .unwrap_err()
            .contains("nope"));
        assert!(Settings::from_json("[1]").unwrap_err().contains("object"));
    }

    #[test]
    fn presets_carry_the_papers_gains() {
        let sc = power_assist::experiments::preset("fig7d").unwrap();
        let s = Settings::preset("fig7d", Some(&sc)).unwrap();
        assert_eq!(s.compensation().alpha, 0.5);
        assert!(s.flag("aux_weight"));
    }
}
