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
use power_assist_i18n::{tr, trf};
use serde::Serialize;
use serde_json::{Map, Value};

/// The laws by their page names.
pub const LAWS: [&str; 4] = ["off", "gain-current", "gain-voltage", "variable"];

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

const fn later_whole(key: &'static str, spec: &'static Spec) -> NumberSetting {
    later(key, spec, true)
}

const fn later_real(key: &'static str, spec: &'static Spec) -> NumberSetting {
    later(key, spec, false)
}

/// Declares a scene's settings once: each entry is the struct's field (its name is the JSON
/// and URL key and the HTML control's `data-key`), its doc, and for a number the one
/// definition of its range ([`Spec`]), how a file without it is read (`num`: refused;
/// `later_real`, `later_whole`: the default, for a setting added after the first release)
/// and its default. The macro writes the struct, its `Default`, the table of its numbers
/// (`$numbers`, which the slider test reads) and the strict reader; adding a setting is one
/// entry here (after its `Spec` in `power_assist::params`) plus its control in
/// web/index.html.
macro_rules! settings {
    (
        $(#[$doc:meta])*
        $name:ident, $numbers:ident;
        choices { $( $(#[$cdoc:meta])* $c:ident in $choices:expr, default $cdefault:expr; )* }
        numbers { $( $(#[$ndoc:meta])* $n:ident: $kind:ident($spec:expr) = $ndefault:expr; )* }
        flags { $( $(#[$fdoc:meta])* $f:ident = $fdefault:expr; )* }
    ) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Serialize)]
        pub struct $name {
            $( $(#[$cdoc])* pub $c: String, )*
            $( $(#[$ndoc])* pub $n: f64, )*
            $( $(#[$fdoc])* pub $f: bool, )*
        }

        impl Default for $name {
            fn default() -> Self {
                Self {
                    $( $c: $cdefault.into(), )*
                    $( $n: $ndefault, )*
                    $( $f: $fdefault, )*
                }
            }
        }

        #[doc = concat!("The number settings of [`", stringify!($name), "`], in its order.")]
        pub const $numbers: [NumberSetting; [$(stringify!($n)),*].len()] =
            [$( $kind(stringify!($n), &$spec), )*];

        impl $name {
            /// Every key a file may hold.
            fn keys() -> Vec<&'static str> {
                vec![$(stringify!($c),)* $(stringify!($n),)* $(stringify!($f),)*]
            }

            /// Reads every setting strictly (see [`Reader`]).
            fn read(r: &Reader<'_>) -> Result<Self, String> {
                Ok(Self {
                    $( $c: r.choice(stringify!($c), &$choices)?, )*
                    $( $n: r.number(&$kind(stringify!($n), &$spec))?, )*
                    $( $f: r.flag(stringify!($f))?, )*
                })
            }
        }
    };
}

settings! {
    /// The winch scene's settings.
    Settings, NUMBERS;
    choices {
        /// Assist law: one of [`LAWS`].
        law in LAWS, default "variable";
        /// The detector's motor-torque source: `current` or `voltage`.
        torque_source in TORQUE_SOURCES, default "current";
        /// The preset these settings came from (an id of the model's registry), or `custom`.
        preset in preset_ids(), default "custom";
    }
    numbers {
        /// α of eq. (16).
        alpha: num(params::ALPHA) = 0.0;
        /// β of eq. (16).
        beta: num(params::BETA) = 0.0;
        /// γ of eq. (16).
        gamma: num(params::GAMMA) = 1.0;
        /// δ of eq. (16).
        delta: num(params::DELTA) = 1.0;
        /// G of eqs. (7), (13).
        gain: num(params::GAIN) = params::GAIN.default;
        /// Low-pass cut-off.
        cutoff_hz: num(params::CUTOFF_HZ) = params::CUTOFF_HZ.default;
        /// Tacho ripple fraction.
        tacho_ripple: num(params::TACHO_RIPPLE) = 0.0;
        /// Velocity-channel noise (the acceleration channel gets ten times as much, in rad/s²).
        noise_rad_s: num(params::VELOCITY_NOISE) = 0.0;
        /// Relative error of Ĵ.
        hat_j: num(params::HAT_J) = 0.0;
        /// Relative error of F̂_b.
        hat_fb: num(params::HAT_FB) = 0.0;
        /// Relative error of F̂_c.
        hat_fc: num(params::HAT_FC) = 0.0;
        /// Relative error of K̂_t.
        hat_kt: num(params::HAT_KT) = 0.0;
        /// Stiffness of the home potential.
        home_stiffness: num(params::HOME_STIFFNESS) = 0.0;
        /// Force of the arrow keys.
        key_force_n: num(params::KEY_FORCE) = params::KEY_FORCE.default;
        /// The low-pass filter's order, 2 or 4 (stability lab).
        filter_order: later_whole(params::FILTER_ORDER) = params::FILTER_ORDER.default;
        /// A second roll-off of the differentiator, 0 for none (stability lab).
        rolloff_hz: later_real(params::DIFF_ROLLOFF_HZ) = params::DIFF_ROLLOFF_HZ.default;
        /// Computation delay in control periods (stability lab).
        delay_samples: later_whole(params::DELAY_SAMPLES) = params::DELAY_SAMPLES.default;
        /// Mass of a hand holding the weight in the linear picture, 0 for none (stability lab).
        hand_mass_kg: later_real(params::HAND_MASS) = params::HAND_MASS.default;
        /// Its stiffness.
        hand_stiffness: later_real(params::HAND_STIFFNESS) = params::HAND_STIFFNESS.default;
        /// Its damping.
        hand_damping: later_real(params::HAND_DAMPING) = params::HAND_DAMPING.default;
        /// Relative error of ĝ (the detector's gravity), as identification may leave it.
        hat_g: later_real(params::HAT_G) = 0.0;
        /// The disturbance observer's bandwidth g (estimator arena).
        dob_bandwidth_rad_s: later_real(params::DOB_BANDWIDTH) = params::DOB_BANDWIDTH.default;
        /// The momentum observer's gain K (estimator arena).
        momentum_gain_per_s: later_real(params::MOMENTUM_GAIN) = params::MOMENTUM_GAIN.default;
        /// The Kalman filter's random-walk rate of T_o (estimator arena).
        kalman_drift_nm_per_sqrt_s: later_real(params::KALMAN_DRIFT) = params::KALMAN_DRIFT.default;
    }
    flags {
        /// α switched on.
        alpha_on = true;
        /// β switched on.
        beta_on = true;
        /// γ switched on.
        gamma_on = true;
        /// δ switched on.
        delta_on = true;
        /// The 0.1 kg auxiliary weight hangs.
        aux_weight = false;
        /// Ideal sensors.
        ideal_sensors = false;
    }
}

/// The detector's motor-torque sources by their page names.
pub const TORQUE_SOURCES: [&str; 2] = ["current", "voltage"];

settings! {
    /// The arm scene's settings.
    ArmSettings, ARM_NUMBERS;
    choices {
        /// One of [`ARM_LAWS`].
        law in ARM_LAWS, default "gravity";
    }
    numbers {
        /// α of link 1 (eq. 18).
        alpha1: num(params::ALPHA) = 0.0;
        /// α of link 2.
        alpha2: num(params::ALPHA) = 0.0;
        /// δ of link 1.
        delta1: num(params::DELTA) = 1.0;
        /// δ of link 2.
        delta2: num(params::DELTA) = 1.0;
        /// β of both joints.
        beta: num(params::BETA) = 0.0;
        /// γ of both joints.
        gamma: num(params::GAMMA) = 0.0;
        /// G of both joints (eq. 14).
        gain: num(params::GAIN) = params::GAIN.default;
        /// The Estimators panel's momentum observer gain K (it watches; it does not control).
        momentum_gain_per_s: later_real(params::MOMENTUM_GAIN) = params::MOMENTUM_GAIN.default;
    }
    flags {
        /// Compensate the coupling terms (Sec. 3.2).
        coupling = true;
    }
}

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
pub static ARM_PRESETS: [ArmPreset; 4] = [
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
    trf!(
        "refusal.range",
        [("min", &number(s.min)), ("max", &number(s.max))]
    )
}

fn number_of(key: &str, v: &Value, s: &Spec) -> Result<f64, String> {
    let x = match v {
        Value::Number(n) => n.as_f64(),
        Value::String(t) => t.trim().parse::<f64>().ok(),
        _ => None,
    };
    match x {
        Some(x) if s.contains(x) => Ok(x),
        _ => Err(trf!(
            "refusal.number",
            [
                ("key", &key),
                ("what", &range_text(s)),
                ("got", &echo(&v.to_string())),
            ],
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
        _ => Err(trf!(
            "refusal.flag",
            [("key", &key), ("got", &echo(&v.to_string()))]
        )),
    }
}

fn choice_of(key: &str, v: &Value, choices: &[&str]) -> Result<String, String> {
    match v {
        Value::String(t) if choices.contains(&t.as_str()) => Ok(t.clone()),
        _ => Err(trf!(
            "refusal.choice",
            [
                ("key", &key),
                ("choices", &choices.join(", ")),
                ("got", &echo(&v.to_string())),
            ],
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
            .map_err(|e| trf!("refusal.not-json", [("error", &echo(&e.to_string()))]))?;
        let Value::Object(obj) = v else {
            return Err(tr("refusal.not-object"));
        };
        if let Some(key) = obj.keys().find(|k| !known.contains(&k.as_str())) {
            return Err(trf!("refusal.unknown-setting", [("key", &echo(key))]));
        }
        Ok(obj)
    }

    fn get(&self, key: &str, what: &str) -> Result<&'a Value, String> {
        self.obj
            .get(key)
            .ok_or_else(|| trf!("refusal.missing-setting", [("key", &key), ("what", &what)]))
    }

    fn number(&self, n: &NumberSetting) -> Result<f64, String> {
        if n.optional && !self.obj.contains_key(n.key) {
            return Ok(n.spec.default);
        }
        let x = number_of(n.key, self.get(n.key, &range_text(n.spec))?, n.spec)?;
        if n.whole && x.fract() != 0.0 {
            return Err(trf!(
                "refusal.whole",
                [
                    ("key", &n.key),
                    ("min", &number(n.spec.min)),
                    ("max", &number(n.spec.max)),
                    ("got", &number(x)),
                ],
            ));
        }
        Ok(x)
    }

    fn flag(&self, key: &str) -> Result<bool, String> {
        flag_of(key, self.get(key, &tr("refusal.true-false"))?)
    }

    fn choice(&self, key: &str, choices: &[&str]) -> Result<String, String> {
        let what = trf!("refusal.one-of", [("choices", &choices.join(", "))]);
        choice_of(key, self.get(key, &what)?, choices)
    }
}

/// The page's preset ids: the model's registry, then `custom`.
pub fn preset_ids() -> Vec<&'static str> {
    ex::PRESETS.iter().map(|p| p.id).chain(["custom"]).collect()
}

impl Settings {
    /// Parses a JSON object holding every setting. Unknown or missing keys are errors.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let obj = Reader::parse(text, &Self::keys())?;
        let s = Self::read(&Reader { obj: &obj })?;
        // The whole run must be buildable too (cross-parameter rules).
        power_assist::closed_loop::ClosedLoop::new(s.loop_params())
            .map_err(|e| crate::model_text::param_error(&e))?;
        let mut s = s;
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
            trf!(
                "refusal.unknown-preset",
                [("id", &echo(id)), ("valid", &preset_ids().join(", "))],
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

impl ArmSettings {
    /// Parses a JSON object holding every arm setting, strictly.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let obj = Reader::parse(text, &Self::keys())?;
        Self::read(&Reader { obj: &obj })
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

    /// One table entry is the field, its JSON key, its reader and its default: what the JSON
    /// holds is what the reader knows, each default lies in its range, and a file written is
    /// read back as the same settings.
    #[test]
    fn each_setting_is_one_entry_of_its_table() {
        let keys_of = |json: &str| -> Vec<String> {
            let v: Value = serde_json::from_str(json).unwrap();
            v.as_object().unwrap().keys().cloned().collect()
        };
        let sorted = |mut k: Vec<&str>| {
            k.sort_unstable();
            k.into_iter().map(String::from).collect::<Vec<_>>()
        };
        let winch = Settings::default();
        assert_eq!(keys_of(&winch.to_json()), sorted(Settings::keys()));
        assert_eq!(Settings::from_json(&winch.to_json()), Ok(winch));
        let arm = ArmSettings::default();
        assert_eq!(keys_of(&arm.to_json()), sorted(ArmSettings::keys()));
        assert_eq!(ArmSettings::from_json(&arm.to_json()), Ok(arm));
        for (numbers, json) in [
            (&NUMBERS[..], Settings::default().to_json()),
            (&ARM_NUMBERS[..], ArmSettings::default().to_json()),
        ] {
            let v: Value = serde_json::from_str(&json).unwrap();
            for n in numbers {
                let x = v.get(n.key).and_then(Value::as_f64).unwrap();
                assert!(n.spec.contains(x), "{}'s default {x}", n.key);
            }
        }
    }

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
        let mut seen: Vec<String> = Vec::new();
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
                seen.push(k.to_string());
                NUMBERS.iter().find(|n| n.key == k).map(|n| n.spec)
            } else if let Some(k) = key("data-arm") {
                seen.push(format!("arm {k}"));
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
        let missing: Vec<String> = NUMBERS
            .iter()
            .map(|n| n.key.to_string())
            .chain(ARM_NUMBERS.iter().map(|n| format!("arm {}", n.key)))
            .filter(|k| !seen.contains(k))
            .collect();
        assert!(
            missing.is_empty(),
            "settings without a slider in web/index.html (data-key, or data-arm for the arm): {missing:?}"
        );
        assert_eq!(
            checked,
            NUMBERS.len() + ARM_NUMBERS.len() + 1,
            "every setting has one slider"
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
