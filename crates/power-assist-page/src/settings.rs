//! The page's settings, one typed struct per scene: what the controls, the URL and an imported
//! JSON file hold. JSON in, JSON out (serde). Parsed strictly: every value must be present, of
//! the right kind and within its range (the model's one table, `power_assist::params`); a
//! message names the first one that is not, and nothing is applied. Numbers may come as
//! numeric strings and flags as `true`/`false`/`1`/`0`, as a URL gives them.

use power_assist::arm::MAX_LINKS;
use power_assist::arm_loop::{ArmLaw, VirtualArm};
use power_assist::assist::{AssistLaw, Compensation};
use power_assist::closed_loop::LoopParams;
use power_assist::detector::{HatErrors, TorqueSource};
use power_assist::error::{echo, number};
use power_assist::experiments::{self as ex, Protocol, START_THETA_RAD};
use power_assist::params::{self, Spec};
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;
use serde::Serialize;
use serde_json::{Map, Value};

/// The laws by their page names.
pub const LAWS: [&str; 4] = ["off", "gain-current", "gain-voltage", "variable"];

/// The winch scene's settings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Settings {
    /// Assist law: one of [`LAWS`].
    pub law: String,
    /// The detector's motor-torque source: `current` or `voltage`.
    pub torque_source: String,
    /// The preset these settings came from (an id of the model's registry), or `custom`.
    pub preset: String,
    /// α of eq. (16).
    pub alpha: f64,
    /// β of eq. (16).
    pub beta: f64,
    /// γ of eq. (16).
    pub gamma: f64,
    /// δ of eq. (16).
    pub delta: f64,
    /// G of eqs. (7), (13).
    pub gain: f64,
    /// Low-pass cut-off.
    pub cutoff_hz: f64,
    /// Tacho ripple fraction.
    pub tacho_ripple: f64,
    /// Velocity-channel noise (the acceleration channel gets ten times as much, in rad/s²).
    pub noise_rad_s: f64,
    /// Relative error of Ĵ.
    pub hat_j: f64,
    /// Relative error of F̂_b.
    pub hat_fb: f64,
    /// Relative error of F̂_c.
    pub hat_fc: f64,
    /// Relative error of K̂_t.
    pub hat_kt: f64,
    /// Stiffness of the home potential.
    pub home_stiffness: f64,
    /// Force of the arrow keys.
    pub key_force_n: f64,
    /// α switched on.
    pub alpha_on: bool,
    /// β switched on.
    pub beta_on: bool,
    /// γ switched on.
    pub gamma_on: bool,
    /// δ switched on.
    pub delta_on: bool,
    /// The 0.1 kg auxiliary weight hangs.
    pub aux_weight: bool,
    /// Ideal sensors.
    pub ideal_sensors: bool,
    /// The low-pass filter's order, 2 or 4 (stability lab).
    pub filter_order: f64,
    /// A second roll-off of the differentiator, 0 for none (stability lab).
    pub rolloff_hz: f64,
    /// Computation delay in control periods (stability lab).
    pub delay_samples: f64,
    /// Mass of a hand holding the weight in the linear picture, 0 for none (stability lab).
    pub hand_mass_kg: f64,
    /// Its stiffness.
    pub hand_stiffness: f64,
    /// Its damping.
    pub hand_damping: f64,
    /// Relative error of ĝ (the detector's gravity), as identification may leave it.
    pub hat_g: f64,
    /// The disturbance observer's bandwidth g (estimator arena).
    pub dob_bandwidth_rad_s: f64,
    /// The momentum observer's gain K (estimator arena).
    pub momentum_gain_per_s: f64,
    /// The Kalman filter's random-walk rate of T_o (estimator arena).
    pub kalman_drift_nm_per_sqrt_s: f64,
}

/// A number setting of the page: its key (JSON, URL and the slider's `data-key`) and the one
/// definition of its range.
pub struct NumberSetting {
    /// JSON / URL key.
    pub key: &'static str,
    /// Its range and default.
    pub spec: &'static Spec,
    /// Added after settings were first saved: a file, a link or a stored state without it
    /// takes the default instead of being refused (nothing a student saved is lost).
    pub optional: bool,
    /// Only whole numbers are valid.
    pub whole: bool,
}

const fn num(key: &'static str, spec: &'static Spec) -> NumberSetting {
    NumberSetting {
        key,
        spec,
        optional: false,
        whole: false,
    }
}

/// A setting added after settings were first saved (the stability lab's, the estimators'):
/// optional, see [`NumberSetting::optional`].
const fn later(key: &'static str, spec: &'static Spec, whole: bool) -> NumberSetting {
    NumberSetting {
        key,
        spec,
        optional: true,
        whole,
    }
}

/// The winch scene's number settings.
pub const NUMBERS: [NumberSetting; 24] = [
    num("alpha", &params::ALPHA),
    num("beta", &params::BETA),
    num("gamma", &params::GAMMA),
    num("delta", &params::DELTA),
    num("gain", &params::GAIN),
    num("cutoff_hz", &params::CUTOFF_HZ),
    num("tacho_ripple", &params::TACHO_RIPPLE),
    num("noise_rad_s", &params::VELOCITY_NOISE),
    num("hat_j", &params::HAT_J),
    num("hat_fb", &params::HAT_FB),
    num("hat_fc", &params::HAT_FC),
    num("hat_kt", &params::HAT_KT),
    num("home_stiffness", &params::HOME_STIFFNESS),
    num("key_force_n", &params::KEY_FORCE),
    later("filter_order", &params::FILTER_ORDER, true),
    later("rolloff_hz", &params::DIFF_ROLLOFF_HZ, false),
    later("delay_samples", &params::DELAY_SAMPLES, true),
    later("hand_mass_kg", &params::HAND_MASS, false),
    later("hand_stiffness", &params::HAND_STIFFNESS, false),
    later("hand_damping", &params::HAND_DAMPING, false),
    later("hat_g", &params::HAT_G, false),
    later("dob_bandwidth_rad_s", &params::DOB_BANDWIDTH, false),
    later("momentum_gain_per_s", &params::MOMENTUM_GAIN, false),
    later("kalman_drift_nm_per_sqrt_s", &params::KALMAN_DRIFT, false),
];

/// The winch scene's flags.
pub const FLAGS: [&str; 6] = [
    "alpha_on",
    "beta_on",
    "gamma_on",
    "delta_on",
    "aux_weight",
    "ideal_sensors",
];

/// The arm scene's number settings (α and δ per link, β and γ and G for both joints).
pub const ARM_NUMBERS: [NumberSetting; 8] = [
    num("alpha1", &params::ALPHA),
    num("alpha2", &params::ALPHA),
    num("delta1", &params::DELTA),
    num("delta2", &params::DELTA),
    num("beta", &params::BETA),
    num("gamma", &params::GAMMA),
    num("gain", &params::GAIN),
    later("momentum_gain_per_s", &params::MOMENTUM_GAIN, false),
];

/// One of the Arm screen's scenarios: the law and gains it sets, and whether the post stands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmPreset {
    /// Stable id (the page's menu value, a lesson's `ArmPreset`).
    pub id: &'static str,
    /// The law, one of [`ARM_LAWS`].
    pub law: &'static str,
    /// Eq. (18)'s virtual link masses for inertia, per link.
    pub alpha: [f64; 2],
    /// Eq. (18)'s virtual link masses for gravity, per link.
    pub delta: [f64; 2],
    /// The viscous compensation.
    pub beta: f64,
    /// A post stands under link 1's middle.
    pub post: bool,
}

/// The Arm screen's scenarios, in the menu's order: a typed registry, as the winch's presets
/// are (nothing dispatches on an id).
pub const ARM_PRESETS: [ArmPreset; 4] = [
    ArmPreset {
        id: "guiding",
        law: "gravity",
        alpha: [0.7, 0.7],
        delta: [1.0, 1.0],
        beta: 0.8,
        post: false,
    },
    ArmPreset {
        id: "guiding-virtual",
        law: "virtual",
        alpha: [0.7, 0.7],
        delta: [1.0, 1.0],
        beta: 0.8,
        post: false,
    },
    // Link 1 falls onto the post: no inertia compensation, half its weight held.
    ArmPreset {
        id: "collision",
        law: "virtual",
        alpha: [0.0, 0.0],
        delta: [0.5, 1.0],
        beta: 0.0,
        post: true,
    },
    ArmPreset {
        id: "apparent-mass",
        law: "virtual",
        alpha: [0.7, 0.7],
        delta: [1.0, 1.0],
        beta: 0.8,
        post: false,
    },
];

/// The arm preset of this id.
pub fn arm_preset(id: &str) -> Option<&'static ArmPreset> {
    ARM_PRESETS.iter().find(|p| p.id == id)
}

/// The arm's laws by their page names.
pub const ARM_LAWS: [&str; 4] = ["off", "gravity", "gain", "virtual"];

fn range_text(s: &Spec) -> String {
    format!("a number in [{}, {}]", number(s.min), number(s.max))
}

fn number_of(key: &str, v: &Value, s: &Spec) -> Result<f64, String> {
    let x = match v {
        Value::Number(n) => n.as_f64(),
        Value::String(t) => t.trim().parse::<f64>().ok(),
        _ => None,
    };
    match x {
        Some(x) if s.contains(x) => Ok(x),
        _ => Err(format!(
            "{key} must be {}, got {}",
            range_text(s),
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

/// A strict reader of one JSON object: every key known, every key present.
struct Reader<'a> {
    obj: &'a Map<String, Value>,
}

impl<'a> Reader<'a> {
    fn parse(text: &str, known: &[&str]) -> Result<Map<String, Value>, String> {
        let v: Value = serde_json::from_str(text)
            .map_err(|e| format!("settings are not valid JSON: {}", echo(&e.to_string())))?;
        let Value::Object(obj) = v else {
            return Err("settings must be a JSON object".into());
        };
        if let Some(key) = obj.keys().find(|k| !known.contains(&k.as_str())) {
            return Err(format!("unknown setting '{}'", echo(key)));
        }
        Ok(obj)
    }

    fn get(&self, key: &str, what: &str) -> Result<&'a Value, String> {
        self.obj
            .get(key)
            .ok_or_else(|| format!("missing setting '{key}' ({what})"))
    }

    fn number(&self, n: &NumberSetting) -> Result<f64, String> {
        if n.optional && !self.obj.contains_key(n.key) {
            return Ok(n.spec.default);
        }
        let x = number_of(n.key, self.get(n.key, &range_text(n.spec))?, n.spec)?;
        if n.whole && x.fract() != 0.0 {
            return Err(format!(
                "{} must be a whole number in [{}, {}], got {}",
                n.key,
                number(n.spec.min),
                number(n.spec.max),
                number(x)
            ));
        }
        Ok(x)
    }

    fn flag(&self, key: &str) -> Result<bool, String> {
        flag_of(key, self.get(key, "true or false")?)
    }

    fn choice(&self, key: &str, choices: &[&str]) -> Result<String, String> {
        let what = format!("one of {}", choices.join(", "));
        choice_of(key, self.get(key, &what)?, choices)
    }
}

/// The page's preset ids: the model's registry, then `custom`.
pub fn preset_ids() -> Vec<&'static str> {
    ex::PRESETS.iter().map(|p| p.id).chain(["custom"]).collect()
}

impl Default for Settings {
    /// Fig. 7(a)'s gains without the auxiliary weight: a light weight to drag by hand.
    fn default() -> Self {
        Self {
            law: "variable".into(),
            torque_source: "current".into(),
            preset: "custom".into(),
            alpha: 0.0,
            beta: 0.0,
            gamma: 1.0,
            delta: 1.0,
            gain: params::GAIN.default,
            cutoff_hz: params::CUTOFF_HZ.default,
            tacho_ripple: 0.0,
            noise_rad_s: 0.0,
            hat_j: 0.0,
            hat_fb: 0.0,
            hat_fc: 0.0,
            hat_kt: 0.0,
            home_stiffness: 0.0,
            key_force_n: params::KEY_FORCE.default,
            alpha_on: true,
            beta_on: true,
            gamma_on: true,
            delta_on: true,
            aux_weight: false,
            ideal_sensors: false,
            filter_order: params::FILTER_ORDER.default,
            rolloff_hz: params::DIFF_ROLLOFF_HZ.default,
            delay_samples: params::DELAY_SAMPLES.default,
            hand_mass_kg: params::HAND_MASS.default,
            hand_stiffness: params::HAND_STIFFNESS.default,
            hand_damping: params::HAND_DAMPING.default,
            hat_g: 0.0,
            dob_bandwidth_rad_s: params::DOB_BANDWIDTH.default,
            momentum_gain_per_s: params::MOMENTUM_GAIN.default,
            kalman_drift_nm_per_sqrt_s: params::KALMAN_DRIFT.default,
        }
    }
}

impl Settings {
    fn number_mut(&mut self, key: &str) -> Option<&mut f64> {
        Some(match key {
            "alpha" => &mut self.alpha,
            "beta" => &mut self.beta,
            "gamma" => &mut self.gamma,
            "delta" => &mut self.delta,
            "gain" => &mut self.gain,
            "cutoff_hz" => &mut self.cutoff_hz,
            "tacho_ripple" => &mut self.tacho_ripple,
            "noise_rad_s" => &mut self.noise_rad_s,
            "hat_j" => &mut self.hat_j,
            "hat_fb" => &mut self.hat_fb,
            "hat_fc" => &mut self.hat_fc,
            "hat_kt" => &mut self.hat_kt,
            "home_stiffness" => &mut self.home_stiffness,
            "key_force_n" => &mut self.key_force_n,
            "filter_order" => &mut self.filter_order,
            "rolloff_hz" => &mut self.rolloff_hz,
            "delay_samples" => &mut self.delay_samples,
            "hand_mass_kg" => &mut self.hand_mass_kg,
            "hand_stiffness" => &mut self.hand_stiffness,
            "hand_damping" => &mut self.hand_damping,
            "hat_g" => &mut self.hat_g,
            "dob_bandwidth_rad_s" => &mut self.dob_bandwidth_rad_s,
            "momentum_gain_per_s" => &mut self.momentum_gain_per_s,
            "kalman_drift_nm_per_sqrt_s" => &mut self.kalman_drift_nm_per_sqrt_s,
            _ => return None,
        })
    }

    fn flag_mut(&mut self, key: &str) -> Option<&mut bool> {
        Some(match key {
            "alpha_on" => &mut self.alpha_on,
            "beta_on" => &mut self.beta_on,
            "gamma_on" => &mut self.gamma_on,
            "delta_on" => &mut self.delta_on,
            "aux_weight" => &mut self.aux_weight,
            "ideal_sensors" => &mut self.ideal_sensors,
            _ => return None,
        })
    }

    /// Parses a JSON object holding every setting. Unknown or missing keys are errors.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let known: Vec<&str> = ["law", "torque_source", "preset"]
            .into_iter()
            .chain(NUMBERS.iter().map(|n| n.key))
            .chain(FLAGS)
            .collect();
        let obj = Reader::parse(text, &known)?;
        let r = Reader { obj: &obj };
        let mut s = Self {
            law: r.choice("law", &LAWS)?,
            torque_source: r.choice("torque_source", &["current", "voltage"])?,
            preset: r.choice("preset", &preset_ids())?,
            ..Self::default()
        };
        for n in &NUMBERS {
            let v = r.number(n)?;
            *s.number_mut(n.key)
                .ok_or("internal: a number setting without a field")? = v;
        }
        for f in FLAGS {
            let v = r.flag(f)?;
            *s.flag_mut(f).ok_or("internal: a flag without a field")? = v;
        }
        // The whole run must be buildable too (cross-parameter rules).
        power_assist::closed_loop::ClosedLoop::new(s.loop_params()).map_err(|e| e.to_string())?;
        // A preset with changed settings is no longer the paper's experiment: it is custom,
        // so that the paper's table is never shown beside a run it does not describe.
        if s.preset != "custom" && Self::preset(&s.preset)?.loop_params() != s.loop_params() {
            s.preset = "custom".into();
        }
        Ok(s)
    }

    /// The settings as a JSON object (numbers as numbers, flags as booleans).
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }

    /// The compensation gains in force: a term switched off counts as 0.
    pub fn compensation(&self) -> Compensation {
        let on = |x: f64, on: bool| if on { x } else { 0.0 };
        Compensation {
            home_stiffness_nm_per_rad: self.home_stiffness,
            home_theta_rad: START_THETA_RAD,
            ..Compensation::new(
                on(self.alpha, self.alpha_on),
                on(self.beta, self.beta_on),
                on(self.gamma, self.gamma_on),
                on(self.delta, self.delta_on),
            )
        }
    }

    /// The assist law in force.
    pub fn law(&self) -> AssistLaw {
        match self.law.as_str() {
            "off" => AssistLaw::Off,
            "gain-current" => AssistLaw::GainCurrent { gain: self.gain },
            "gain-voltage" => AssistLaw::GainVoltage { gain: self.gain },
            _ => AssistLaw::Variable(self.compensation()),
        }
    }

    /// The estimator arena's design parameters.
    pub fn estimator_settings(&self) -> power_assist::estimators::EstimatorSettings {
        power_assist::estimators::EstimatorSettings {
            dob_bandwidth_rad_s: self.dob_bandwidth_rad_s,
            momentum_gain_per_s: self.momentum_gain_per_s,
            kalman_drift_nm_per_sqrt_s: self.kalman_drift_nm_per_sqrt_s,
        }
    }

    /// The model's parameters for these settings (initial state: at rest at the start depth).
    pub fn loop_params(&self) -> LoopParams {
        LoopParams {
            winch: if self.aux_weight {
                WinchParams::with_aux_weight()
            } else {
                WinchParams::default()
            },
            sensors: SensorParams {
                ideal: self.ideal_sensors,
                cutoff_hz: self.cutoff_hz,
                tacho_ripple_fraction: self.tacho_ripple,
                velocity_noise_rad_s: self.noise_rad_s,
                accel_noise_rad_s2: 10.0 * self.noise_rad_s,
                filter_order: self.filter_order as u32,
                differentiator_rolloff_hz: self.rolloff_hz,
                delay_samples: self.delay_samples as u32,
                ..SensorParams::default()
            },
            law: self.law(),
            hat_errors: HatErrors {
                inertia: self.hat_j,
                viscous: self.hat_fb,
                coulomb: self.hat_fc,
                gravity: self.hat_g,
                torque_constant: self.hat_kt,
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

    /// The hand of the stability lab's linear picture (none at zero mass).
    pub fn hand(&self) -> Option<power_assist::stability::HandImpedance> {
        (self.hand_mass_kg > 0.0).then_some(power_assist::stability::HandImpedance {
            mass_kg: self.hand_mass_kg,
            stiffness_n_per_m: self.hand_stiffness,
            damping_n_s_per_m: self.hand_damping,
        })
    }

    /// The settings of a preset of the registry: its gains and rig, realistic sensors, exact
    /// hats, every term on.
    pub fn preset(id: &str) -> Result<Self, String> {
        let p = ex::PRESETS.iter().find(|p| p.id == id).ok_or_else(|| {
            format!(
                "unknown preset '{}'; valid: {}",
                echo(id),
                preset_ids().join(", ")
            )
        })?;
        let (alpha, beta, gamma, delta) = p.gains;
        Ok(Self {
            preset: p.id.to_string(),
            alpha,
            beta,
            gamma,
            delta,
            aux_weight: p.protocol == Protocol::Step,
            ..Self::default()
        })
    }
}

/// The arm scene's settings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArmSettings {
    /// One of [`ARM_LAWS`].
    pub law: String,
    /// α of link 1 (eq. 18).
    pub alpha1: f64,
    /// α of link 2.
    pub alpha2: f64,
    /// δ of link 1.
    pub delta1: f64,
    /// δ of link 2.
    pub delta2: f64,
    /// β of both joints.
    pub beta: f64,
    /// γ of both joints.
    pub gamma: f64,
    /// G of both joints (eq. 14).
    pub gain: f64,
    /// Compensate the coupling terms (Sec. 3.2).
    pub coupling: bool,
    /// The Estimators panel's momentum observer gain K (it watches; it does not control).
    pub momentum_gain_per_s: f64,
}

impl Default for ArmSettings {
    /// Gravity compensated, nothing else.
    fn default() -> Self {
        Self {
            law: "gravity".into(),
            alpha1: 0.0,
            alpha2: 0.0,
            delta1: 1.0,
            delta2: 1.0,
            beta: 0.0,
            gamma: 0.0,
            gain: params::GAIN.default,
            coupling: true,
            momentum_gain_per_s: params::MOMENTUM_GAIN.default,
        }
    }
}

impl ArmSettings {
    /// Parses a JSON object holding every arm setting, strictly.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let known: Vec<&str> = ["law", "coupling"]
            .into_iter()
            .chain(ARM_NUMBERS.iter().map(|n| n.key))
            .collect();
        let obj = Reader::parse(text, &known)?;
        let r = Reader { obj: &obj };
        let n = |i: usize| r.number(&ARM_NUMBERS[i]);
        Ok(Self {
            law: r.choice("law", &ARM_LAWS)?,
            alpha1: n(0)?,
            alpha2: n(1)?,
            delta1: n(2)?,
            delta2: n(3)?,
            beta: n(4)?,
            gamma: n(5)?,
            gain: n(6)?,
            momentum_gain_per_s: n(7)?,
            coupling: r.flag("coupling")?,
        })
    }

    /// The settings as JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }

    /// The arm's law for these settings.
    pub fn law(&self) -> ArmLaw {
        match self.law.as_str() {
            "off" => ArmLaw::Off,
            "gain" => ArmLaw::Gain {
                gains: [self.gain; MAX_LINKS],
            },
            "virtual" => {
                let mut v = VirtualArm::uniform(0.0, self.beta, self.gamma, 1.0);
                v.alpha[..2].copy_from_slice(&[self.alpha1, self.alpha2]);
                v.delta[..2].copy_from_slice(&[self.delta1, self.delta2]);
                v.coupling = self.coupling;
                ArmLaw::Virtual(v)
            }
            _ => ArmLaw::GravityOnly,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defect this guards against: `?preset=fig7a&alpha=1.1` ran α = 1.1 beside Fig. 7(a)'s
    /// paper table.
    #[test]
    fn a_preset_with_changed_settings_is_custom() {
        let own = Settings::preset("fig7a").unwrap();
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
        let a = ArmSettings::default();
        assert_eq!(ArmSettings::from_json(&a.to_json()).unwrap(), a);
    }

    #[test]
    fn bad_values_are_named_with_their_range() {
        let mut v: Value = serde_json::from_str(&Settings::default().to_json()).unwrap();
        v["alpha"] = Value::from("abc");
        let e = Settings::from_json(&v.to_string()).unwrap_err();
        assert_eq!(e, "alpha must be a number in [0, 1.2], got \"abc\"");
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
        let mut a: Value = serde_json::from_str(&ArmSettings::default().to_json()).unwrap();
        a["alpha2"] = Value::from(9.0);
        assert_eq!(
            ArmSettings::from_json(&a.to_string()).unwrap_err(),
            "alpha2 must be a number in [0, 1.2], got 9.0"
        );
    }

    #[test]
    fn presets_carry_the_papers_gains() {
        let s = Settings::preset("fig7d").unwrap();
        assert_eq!(s.compensation().alpha, 0.5);
        assert!(s.aux_weight);
        assert!(Settings::preset("fig99")
            .unwrap_err()
            .contains("unknown preset"));
    }

    /// Every slider of the page takes its bounds from the one table: index.html's `min`/`max`
    /// for each `data-key` (winch) and `data-arm` (arm) slider equal the model's range.
    #[test]
    fn the_html_sliders_match_the_one_table_of_ranges() {
        let html = include_str!("../../../web/index.html");
        let attr = |tag: &str, name: &str| -> Option<f64> {
            let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
            tag[start..].split('"').next()?.parse().ok()
        };
        let mut checked = 0;
        for tag in html
            .split('<')
            .filter(|t| t.starts_with("input") && t.contains("type=\"range\""))
        {
            let key = |a: &str| {
                let k = format!(" {a}=\"");
                tag.find(&k)
                    .map(|i| tag[i + k.len()..].split('"').next().unwrap_or(""))
            };
            let spec = if let Some(k) = key("data-key") {
                NUMBERS.iter().find(|n| n.key == k).map(|n| n.spec)
            } else if let Some(k) = key("data-arm") {
                ARM_NUMBERS.iter().find(|n| n.key == k).map(|n| n.spec)
            } else if key("id") == Some("arm-key-force") {
                Some(&params::ARM_KEY_FORCE)
            } else {
                continue;
            };
            let spec = spec.unwrap_or_else(|| panic!("a slider with no setting: <{tag}"));
            assert_eq!(attr(tag, "min"), Some(spec.min), "min of <{tag}");
            assert_eq!(attr(tag, "max"), Some(spec.max), "max of <{tag}");
            checked += 1;
        }
        assert_eq!(
            checked,
            NUMBERS.len() + ARM_NUMBERS.len() + 1,
            "every setting has its slider"
        );
    }

    /// The Arm screen's scenario menu lists the registry's presets, in its order.
    #[test]
    fn the_arm_menu_is_the_registry() {
        let html = include_str!("../../../web/index.html");
        let menu = html
            .split("<select id=\"arm-preset\">")
            .nth(1)
            .and_then(|rest| rest.split("</select>").next())
            .expect("index.html has the arm's menu");
        let values: Vec<&str> = menu
            .split("<option value=\"")
            .skip(1)
            .filter_map(|o| o.split('"').next())
            .collect();
        let ids: Vec<&str> = ARM_PRESETS.iter().map(|p| p.id).collect();
        assert_eq!(values, ids);
    }
}
