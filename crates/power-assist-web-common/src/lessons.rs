//! The guided lessons, as data: each a question, a prediction to commit to, a task in a set-up
//! state, an observation measured from the student's own run, and an explanation with its
//! equation and figure. Predict, try, observe, explain.

use power_assist_i18n::tr;

use crate::settings::Settings;

/// How a lesson sets the winch up.
#[derive(Debug, Clone, Copy)]
pub enum Setup {
    /// A preset of the registry, whose protocol then runs.
    Preset(&'static str),
    /// The default free-play settings changed by this function.
    Custom(fn(&mut Settings)),
    /// A preset of the arm scene.
    ArmPreset(&'static str),
}

/// When a lesson's task is done.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Goal {
    /// The weight has been pulled this far down from where the lesson started.
    PullDown {
        /// Metres.
        metres: f64,
    },
    /// The hand has been on the weight (at least [`LET_GO_HELD_S`]) and let go, and the
    /// weight has run this long since with nobody's hand on it.
    LetGo {
        /// Seconds since the release.
        watch_s: f64,
    },
    /// The hand has pushed this long while the weight stayed put.
    PushAtRest {
        /// Seconds.
        seconds: f64,
    },
    /// The preset's protocol has run to its end.
    Protocol,
    /// The arm has run this long since the lesson started (it settles by itself).
    ArmRuns {
        /// Seconds.
        seconds: f64,
    },
    /// The arm's tip has been moved this far from where the lesson started.
    ArmTipMoved {
        /// Metres.
        metres: f64,
    },
    /// α (eq. 16) has been raised to at least this.
    AlphaReached {
        /// The α.
        alpha: f64,
    },
    /// The student has run this standard input (an id of the Estimators panel's menu, which
    /// the page selects when the task starts).
    DetectorsCompared {
        /// The standard input's id.
        scenario: &'static str,
    },
    /// α (eq. 16) has been raised to at least this, with the Bode plots on screen: the task
    /// reads the loop gain's margins.
    MarginRead {
        /// The α.
        alpha: f64,
    },
    /// These probes have been on the block diagram's scope while the hand moved the weight
    /// for this long.
    ProbesFollowed {
        /// The probes' names ([`power_assist::probe::Probe::name`]).
        probes: &'static [&'static str],
        /// Seconds of motion with them all on.
        seconds: f64,
    },
    /// The linear loop rings at a frequency within this band.
    HuntsInBand {
        /// Lowest frequency, Hz.
        lo_hz: f64,
        /// Highest frequency, Hz.
        hi_hz: f64,
    },
}

/// One lesson. Its words (title, question, choices, task, explanation, equation, figure, what
/// to try next, and what its baseline changes) are the catalogs': `lesson.<id>.<text>` for
/// each of [`LESSON_TEXTS`], and `lesson.<id>.baseline` for a lesson with a baseline.
#[derive(Debug, Clone, Copy)]
pub struct Lesson {
    /// Stable id (`data-lesson`).
    pub id: &'static str,
    /// Which choice the run bears out (shown after the task, beside the student's).
    pub answer: usize,
    /// The state the task starts in.
    pub setup: Setup,
    /// When the task is done.
    pub goal: Goal,
    /// What the lesson's claim is shown against: the same set-up without the compensation it
    /// is about, with the student's own hand (replayed) or the same protocol.
    pub baseline: Option<Baseline>,
}

/// The texts every lesson has in the catalogs, `lesson.<id>.<text>`: a short title for the
/// list, the question in plain words, the three predictions to choose from (recorded, never
/// graded), what to do (with a clear end), why (short), the one equation it is about, the
/// paper's figure or section, and one change to try next.
pub const LESSON_TEXTS: [&str; 10] = [
    "title", "question", "choice1", "choice2", "choice3", "task", "explain", "equation", "figure",
    "now_try",
];

/// A lesson's baseline: the set-up changed in one respect (what differs, in words, is the
/// catalogs' `lesson.<id>.baseline`: "α = 0").
#[derive(Debug, Clone, Copy)]
pub struct Baseline {
    /// The baseline's set-up.
    pub setup: BaselineSetup,
    /// What is compared (a pull lesson always compares the hand's mean force).
    pub measure: Measure,
}

/// How a baseline differs from its lesson's set-up.
#[derive(Debug, Clone, Copy)]
pub enum BaselineSetup {
    /// The winch lesson's settings changed by this function.
    Winch(fn(&mut Settings)),
    /// Another of the arm's presets.
    ArmPreset(&'static str),
}

/// The number a protocol lesson compares with its baseline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// The preset's first reading (Fig. 7's initial rate, Fig. 9's overshoot).
    FirstReading,
    /// The fastest true speed of the run (a runaway has no final velocity to read).
    TopSpeed,
    /// The detected force in the last second with nobody's hand on the weight (a
    /// [`Goal::LetGo`] lesson, the student's hand replayed).
    Untouched,
    /// The delay by which the detected force follows the hand's (a [`Goal::ProbesFollowed`]
    /// lesson, the student's hand replayed).
    DetectionLag,
}

/// A [`Goal::LetGo`] task needs the hand on the weight this long (s) before it lets go: a
/// task the student does, not one that completes untouched.
pub const LET_GO_HELD_S: f64 = 0.3;

/// `x` with `decimals` decimals and never a negative zero ("-0.00" reads "0.00").
pub fn fixed(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    // A small negative number rounds to "-0.00": a minus on nothing, which a student reads
    // as a sign to explain.
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.into(),
        _ => s,
    }
}

/// A value in three significant digits, plain notation, trailing zeros of a fraction kept
/// (0.449, 28.0, 110, 0.00312): how the lessons' observations write a measured number.
pub fn significant(x: f64) -> String {
    if !x.is_finite() {
        return "–".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let digits = 3 - 1 - x.abs().log10().floor() as i32;
    if digits > 0 {
        format!("{x:.prec$}", prec = digits as usize)
    } else {
        let scale = 10f64.powi(-digits);
        format!("{:.0}", (x / scale).round() * scale)
    }
}

/// A unit as an observation writes it after a number: " rad/s²", or nothing for a ratio.
pub fn unit_text(unit: &str) -> String {
    if unit == "1" || unit.is_empty() {
        String::new()
    } else {
        format!(" {}", unit.replace("^2", "²"))
    }
}

fn no_coulomb(s: &mut Settings) {
    s.gamma_on = false;
    s.key_force_n = 1.0;
}

fn gain_two(s: &mut Settings) {
    s.law = "gain-current".into();
    s.gain = 2.0;
}

fn wrong_coulomb_hat(s: &mut Settings) {
    s.hat_fc = 0.5;
}

fn true_coulomb_hat(s: &mut Settings) {
    s.hat_fc = 0.0;
}

fn free(_: &mut Settings) {}

fn no_gamma(s: &mut Settings) {
    s.gamma = 0.0;
}

fn no_beta(s: &mut Settings) {
    s.beta = 0.0;
}

fn no_alpha(s: &mut Settings) {
    s.alpha = 0.0;
}

fn gain_one(s: &mut Settings) {
    s.gain = 1.0;
}

/// The estimators' lesson: Fig. 7(b)'s gains (β = 0.5), a stable assist to drag against.
fn arena_start(s: &mut Settings) {
    s.beta = 0.5;
}

/// The detector's lesson: Coulomb and gravity compensated (the defaults), the filters at
/// 40 Hz for its baseline.
fn quick_filters(s: &mut Settings) {
    s.cutoff_hz = 40.0;
}

fn locus_start(s: &mut Settings) {
    s.alpha = 0.5;
    s.aux_weight = true;
}

fn paper_hunting(s: &mut Settings) {
    s.alpha = 0.93;
    s.aux_weight = true;
}

/// The lessons, in teaching order.
pub static LESSONS: [Lesson; 15] = [
    Lesson {
        id: "feel-the-hand",
        answer: 2,
        setup: Setup::Custom(free),
        goal: Goal::PullDown { metres: 0.2 },
        baseline: None,
    },
    Lesson {
        id: "follow-the-detector",
        answer: 1,
        setup: Setup::Custom(free),
        // The numbers (the model, tests/tests/paper/probes.rs: a smooth 25 cm drag and back):
        // the detected force trails the true one by 21.8 ms (the 10 Hz Butterworth's 22.5 ms);
        // the model's share and the measured motor torque each reach about 11-12 N at the
        // cord (they carry the weight), the hand's force is their difference (1.2 N RMS of
        // change). An independent model found the same (docs/block-diagram.md).
        goal: Goal::ProbesFollowed {
            probes: &["hand", "measured-torque", "model", "detected"],
            seconds: 1.5,
        },
        baseline: Some(Baseline {
            setup: BaselineSetup::Winch(quick_filters),
            measure: Measure::DetectionLag,
        }),
    },
    Lesson {
        id: "blind-spot",
        answer: 1,
        setup: Setup::Custom(no_coulomb),
        goal: Goal::PushAtRest { seconds: 2.0 },
        baseline: None,
    },
    Lesson {
        id: "gravity-coulomb",
        answer: 2,
        setup: Setup::Preset("fig7a"),
        goal: Goal::Protocol,
        baseline: Some(Baseline {
            setup: BaselineSetup::Winch(no_gamma),
            measure: Measure::FirstReading,
        }),
    },
    Lesson {
        id: "viscous-runaway",
        answer: 1,
        setup: Setup::Preset("fig7c"),
        goal: Goal::Protocol,
        baseline: Some(Baseline {
            setup: BaselineSetup::Winch(no_beta),
            measure: Measure::TopSpeed,
        }),
    },
    Lesson {
        id: "inertia",
        answer: 0,
        setup: Setup::Preset("fig7d"),
        goal: Goal::Protocol,
        baseline: Some(Baseline {
            setup: BaselineSetup::Winch(no_alpha),
            measure: Measure::FirstReading,
        }),
    },
    Lesson {
        id: "hunting",
        answer: 1,
        setup: Setup::Preset("fig9c"),
        goal: Goal::Protocol,
        baseline: Some(Baseline {
            setup: BaselineSetup::Winch(no_alpha),
            measure: Measure::FirstReading,
        }),
    },
    Lesson {
        id: "constant-gain",
        answer: 0,
        setup: Setup::Custom(gain_two),
        goal: Goal::PullDown { metres: 0.2 },
        baseline: Some(Baseline {
            setup: BaselineSetup::Winch(gain_one),
            measure: Measure::FirstReading,
        }),
    },
    Lesson {
        id: "wrong-hats",
        answer: 1,
        setup: Setup::Custom(wrong_coulomb_hat),
        goal: Goal::LetGo { watch_s: 3.0 },
        // The numbers (the model, untouched): 14.4 rad/s, 0.144 m/s at the cord, and 0.49 N
        // detected; with the true F̂_c the weight stays put and the detector reads 0.
        baseline: Some(Baseline {
            setup: BaselineSetup::Winch(true_coulomb_hat),
            measure: Measure::Untouched,
        }),
    },
    Lesson {
        id: "root-locus",
        answer: 1,
        setup: Setup::Custom(locus_start),
        goal: Goal::AlphaReached { alpha: 0.95 },
        baseline: None,
    },
    Lesson {
        id: "loop-gain",
        answer: 1,
        setup: Setup::Custom(locus_start),
        // The numbers (the linear loop with the auxiliary weight, β = 0, the model's own
        // `power-assist bode`): the gain margin 6.2 dB at α = 0.5, 1.64 at 0.85, 0.95 at 0.92,
        // 0.67 at 0.95, always at 1.51 Hz; min |1 − L| 0.17 at 0.85, 0.10 at 0.92, 0.07 at
        // 0.95 (the felt admittance 15-23 dB over the rig's there); no phase margin below
        // α ≈ 1.01 (|L| peaks at about 0.99 α). An independent model found them.
        goal: Goal::MarginRead { alpha: 0.95 },
        baseline: None,
    },
    Lesson {
        id: "mismatch-hunting",
        answer: 1,
        setup: Setup::Custom(paper_hunting),
        goal: Goal::HuntsInBand {
            lo_hz: 0.7,
            hi_hz: 1.3,
        },
        baseline: None,
    },
    Lesson {
        id: "which-detector",
        answer: 1,
        setup: Setup::Custom(arena_start),
        goal: Goal::DetectorsCompared {
            scenario: "arm-collision",
        },
        baseline: None,
    },
    Lesson {
        id: "arm-collision",
        answer: 1,
        setup: Setup::ArmPreset("collision"),
        goal: Goal::ArmRuns { seconds: 3.0 },
        baseline: None,
    },
    Lesson {
        id: "virtual-manipulator",
        // Three answers as specific as each other (the right one alone was specific, and a
        // student read the answer from that).
        answer: 2,
        setup: Setup::ArmPreset("guiding-virtual"),
        goal: Goal::ArmTipMoved { metres: 0.15 },
        // The numbers: 15 cm drags of a smooth (minimum-jerk) hand in T s, then 1 s held,
        // joint 1's hand effort (its torque smoothed above 2 Hz, RMS) virtual / plain: T = 0.3:
        // 0.49, 0.5: 0.32, 1: 0.31, 2: 0.31; in whole-pixel steps about the same (0.31-0.48),
        // where the unsmoothed RMS (0.80, 0.38, 0.33, 0.43) rose to 0.76 at 2 s: the steps
        // ring the light arm; 30 cm out past the reach in 0.5 s: 1.53 (unsmoothed 2.88). An
        // independent model (its own code) found all of these within 15 %, and the modes.
        baseline: Some(Baseline {
            setup: BaselineSetup::ArmPreset("guiding"),
            measure: Measure::FirstReading,
        }),
    },
];

impl Lesson {
    /// Its text `text` (one of [`LESSON_TEXTS`], or `baseline`) in the page's language.
    fn text(&self, text: &str) -> String {
        tr(&format!("lesson.{}.{text}", self.id))
    }

    /// Short title for the list.
    pub fn title(&self) -> String {
        self.text("title")
    }

    /// The question, in plain words.
    pub fn question(&self) -> String {
        self.text("question")
    }

    /// The predictions to choose from.
    pub fn choices(&self) -> [String; 3] {
        ["choice1", "choice2", "choice3"].map(|c| self.text(c))
    }

    /// What to do, with a clear end.
    pub fn task(&self) -> String {
        self.text("task")
    }

    /// Why, short.
    pub fn explain(&self) -> String {
        self.text("explain")
    }

    /// The one equation it is about.
    pub fn equation(&self) -> String {
        self.text("equation")
    }

    /// The paper's figure or section.
    pub fn figure(&self) -> String {
        self.text("figure")
    }

    /// One change to try next.
    pub fn now_try(&self) -> String {
        self.text("now_try")
    }

    /// What its baseline changes, in words ("α = 0"); none without a baseline.
    pub fn baseline_what(&self) -> Option<String> {
        self.baseline.map(|_| self.text("baseline"))
    }

    /// What ends its task, by name (`pull-down`, `let-go`, ...): the page's tests do a task by
    /// it, in any language.
    pub fn goal_name(&self) -> &'static str {
        match self.goal {
            Goal::PullDown { .. } => "pull-down",
            Goal::LetGo { .. } => "let-go",
            Goal::PushAtRest { .. } => "push-at-rest",
            Goal::Protocol => "protocol",
            Goal::ArmRuns { .. } => "arm-runs",
            Goal::ArmTipMoved { .. } => "arm-tip-moved",
            Goal::AlphaReached { .. } => "alpha-reached",
            Goal::MarginRead { .. } => "margin-read",
            Goal::DetectorsCompared { .. } => "detectors-compared",
            Goal::HuntsInBand { .. } => "hunts-in-band",
            Goal::ProbesFollowed { .. } => "probes-followed",
        }
    }

    /// `arm` for a lesson on the arm scene, else `winch`.
    pub fn screen(&self) -> &'static str {
        match self.setup {
            Setup::ArmPreset(_) => "arm",
            _ => "winch",
        }
    }

    /// The winch's settings the lesson starts from: its preset's, or the defaults changed by
    /// its set-up; an error for an arm lesson.
    pub fn winch_settings(&self) -> Result<Settings, String> {
        match self.setup {
            Setup::Preset(p) => Settings::preset(p),
            Setup::Custom(f) => {
                let mut s = Settings::default();
                f(&mut s);
                Ok(s)
            }
            Setup::ArmPreset(_) => Err(format!("lesson '{}' is on the arm scene", self.id)),
        }
    }

    /// Where on the Lab screen the task is done, which the page opens and brings into view
    /// from whichever screen the lesson was started: the experiment's plots, the stability
    /// lab, its Bode plots or the estimators; none for a task on the scene itself (any winch
    /// screen will do).
    pub fn panel(&self) -> Option<&'static str> {
        match (self.setup, self.goal) {
            (Setup::ArmPreset(_), _) => None,
            (_, Goal::AlphaReached { .. } | Goal::HuntsInBand { .. }) => Some("stability"),
            (_, Goal::MarginRead { .. }) => Some("bode"),
            (_, Goal::ProbesFollowed { .. }) => Some("diagram"),
            (_, Goal::DetectorsCompared { .. }) => Some("estimators"),
            (Setup::Preset(_), _) => Some("plots"),
            _ => None,
        }
    }
}

/// A lesson by id.
pub fn lesson(id: &str) -> Option<&'static Lesson> {
    LESSONS.iter().find(|l| l.id == id)
}

#[cfg(test)]
mod tests {

    /// The defect: a detector's -0.001 N read "-0.00 N" in an observation.
    #[test]
    fn a_fixed_number_never_reads_minus_zero() {
        assert_eq!(fixed(-0.001, 2), "0.00");
        assert_eq!(fixed(-0.0, 1), "0.0");
        assert_eq!(fixed(-0.006, 2), "-0.01");
        assert_eq!(fixed(1.234, 2), "1.23");
        assert_eq!(fixed(-12.0, 0), "-12");
    }

    use super::*;

    /// The README names the number of lessons (twice); adding one must change both.
    #[test]
    fn the_readme_counts_the_lessons() {
        let readme = include_str!("../../../README.md");
        let n = LESSONS.len();
        for phrase in [format!("and {n} lessons"), format!("{n} of them")] {
            assert!(
                readme.contains(&phrase),
                "README.md should say \"{phrase}\": there are {n} lessons in LESSONS"
            );
        }
    }

    #[test]
    fn observations_write_three_significant_digits_and_no_unit_for_a_ratio() {
        for (x, text) in [
            (0.449_2, "0.449"),
            (28.004, "28.0"),
            (109.66, "110"),
            (0.003_123, "0.00312"),
            (-54.46, "-54.5"),
            (1234.0, "1230"),
            (0.0, "0"),
        ] {
            assert_eq!(significant(x), text, "{x}");
        }
        assert_eq!(significant(f64::NAN), "–");
        // "overshoot of the step response 0.449 1." was what a ratio's unit printed.
        assert_eq!(unit_text("1"), "");
        assert_eq!(unit_text("rad/s^2"), " rad/s²");
    }

    #[test]
    fn a_lesson_whose_task_is_in_a_panel_names_it() {
        let panel = |id: &str| lesson(id).and_then(Lesson::panel);
        assert_eq!(panel("root-locus"), Some("stability"));
        assert_eq!(panel("mismatch-hunting"), Some("stability"));
        assert_eq!(panel("loop-gain"), Some("bode"));
        assert_eq!(panel("follow-the-detector"), Some("diagram"));
        assert_eq!(panel("which-detector"), Some("estimators"));
        assert_eq!(panel("gravity-coulomb"), Some("plots"));
        assert_eq!(panel("feel-the-hand"), None);
        assert_eq!(panel("virtual-manipulator"), None);
    }

    #[test]
    fn every_lesson_is_whole_and_its_preset_exists() {
        let mut ids: Vec<&str> = LESSONS.iter().map(|l| l.id).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), LESSONS.len(), "ids are unique");
        for l in &LESSONS {
            if let Setup::Preset(p) = l.setup {
                assert!(
                    power_assist::experiments::preset(p).is_some(),
                    "{}: {p}",
                    l.id
                );
            }
            if let Setup::ArmPreset(p) = l.setup {
                assert!(crate::settings::arm_preset(p).is_some(), "{}: {p}", l.id);
            }
            if let Goal::ProbesFollowed { probes, .. } = l.goal {
                for p in probes {
                    assert!(
                        power_assist::probe::Probe::parse(p).is_ok(),
                        "{}: {p}",
                        l.id
                    );
                }
            }
        }
    }

    fn lesson_keys(lang: &str) -> Vec<(String, String)> {
        crate::catalog_family(lang, "lesson.")
    }

    #[test]
    fn every_lesson_has_its_texts_in_every_catalog_and_no_catalog_has_others() {
        // The page's catalogs test (tests/browser/unit/catalogs.test.mjs) leaves the
        // `lesson.` keys to this one: they are named from the lessons' ids, not in the code.
        for lang in ["en", "ja"] {
            let keys = lesson_keys(lang);
            let mut wanted: Vec<String> = Vec::new();
            for l in &LESSONS {
                let texts = LESSON_TEXTS
                    .iter()
                    .chain(l.baseline.as_ref().map(|_| &"baseline"));
                wanted.extend(texts.map(|t| format!("lesson.{}.{t}", l.id)));
            }
            let mut have: Vec<String> = keys.iter().map(|(k, _)| k.clone()).collect();
            have.sort();
            wanted.sort();
            assert_eq!(have, wanted, "web/i18n/{lang}.json's lesson texts");
            assert!(
                keys.iter().all(|(_, m)| !m.trim().is_empty()),
                "{lang}: an empty lesson text"
            );
        }
    }

    #[test]
    fn natively_a_lesson_reads_in_english() {
        let l = lesson("inertia").unwrap();
        assert_eq!(l.title(), "Inertia α: lighter to start and stop (Fig. 7d)");
        assert_eq!(l.choices()[0], "Twice as fast");
        assert_eq!(
            l.baseline_what().as_deref(),
            Some("α = 0, no inertia compensation")
        );
        assert_eq!(lesson("feel-the-hand").unwrap().baseline_what(), None);
    }
}
