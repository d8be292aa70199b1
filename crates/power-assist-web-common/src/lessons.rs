//! The guided lessons, as data: each a question, a prediction to commit to, a task in a set-up
//! state, an observation measured from the student's own run, and an explanation with its
//! equation and figure. Predict, try, observe, explain.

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
    /// The linear loop rings at a frequency within this band.
    HuntsInBand {
        /// Lowest frequency, Hz.
        lo_hz: f64,
        /// Highest frequency, Hz.
        hi_hz: f64,
    },
}

/// One lesson.
#[derive(Debug, Clone, Copy)]
pub struct Lesson {
    /// Stable id (`data-lesson`).
    pub id: &'static str,
    /// Short title for the list.
    pub title: &'static str,
    /// The question, in plain words.
    pub question: &'static str,
    /// The predictions to choose from (recorded, never graded).
    pub choices: [&'static str; 3],
    /// Which choice the run bears out (shown after the task, beside the student's).
    pub answer: usize,
    /// The state the task starts in.
    pub setup: Setup,
    /// What to do, with a clear end.
    pub task: &'static str,
    /// When the task is done.
    pub goal: Goal,
    /// Why, short.
    pub explain: &'static str,
    /// The one equation it is about.
    pub equation: &'static str,
    /// The paper's figure or section.
    pub figure: &'static str,
    /// One change to try next.
    pub now_try: &'static str,
    /// What the lesson's claim is shown against: the same set-up without the compensation it
    /// is about, with the student's own hand (replayed) or the same protocol.
    pub baseline: Option<Baseline>,
}

/// A lesson's baseline: the set-up changed in one respect.
#[derive(Debug, Clone, Copy)]
pub struct Baseline {
    /// What differs, in words ("α = 0").
    pub what: &'static str,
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

fn locus_start(s: &mut Settings) {
    s.alpha = 0.5;
    s.aux_weight = true;
}

fn paper_hunting(s: &mut Settings) {
    s.alpha = 0.93;
    s.aux_weight = true;
}

/// The lessons, in teaching order.
pub static LESSONS: [Lesson; 13] = [
    Lesson {
        id: "feel-the-hand",
        title: "How can the motor feel your hand?",
        question: "The winch has no force sensor. Can its motor still tell how hard you pull?",
        choices: ["No: without a sensor it cannot know", "Roughly: it guesses from the speed", "Yes: from its current and its speed sensors"],
        answer: 2,
        setup: Setup::Custom(free),
        task: "Pull the weight down 20 cm and watch the two arrows.",
        goal: Goal::PullDown { metres: 0.2 },
        explain: "The detector adds up what the motor must be fighting: inertia Ĵθ̈, drag F̂_bθ̇, friction F̂_c and gravity ĝ, minus the motor's own torque K̂_t I. What is left over is your hand.",
        equation: "eq. (5): T̂_o = Ĵθ̈ + F̂_bθ̇ + F̂_c + ĝ(θ) − T̂_m(I)",
        figure: "Sec. 2.2, Fig. 2",
        now_try: "Pull faster: the detected arrow lags a little (the 10 Hz filter).",
        baseline: None,
    },
    Lesson {
        id: "blind-spot",
        title: "The blind spot: a push below static friction",
        question: "Push gently on a weight that sticks. What does the detector see?",
        choices: ["Your full push", "Nothing at all", "About half of it"],
        answer: 1,
        setup: Setup::Custom(no_coulomb),
        task: "Coulomb compensation is off. Press and hold ↓ push down (or the ↓ key on the focused scene) for 2 s: a 1 N push.",
        goal: Goal::PushAtRest { seconds: 2.0 },
        explain: "At rest the friction can be anything up to its static level, so the detector cannot tell your push from friction and reports the smallest force that fits: zero. Every sensorless detector shares this.",
        equation: "eq. (3): at θ̇ = 0 the friction is static, |F_c| ≤ F_s",
        figure: "Sec. 2.1, the exception after eq. (4)",
        now_try: "Switch γ back on (the Intro's brush-friction switch, or γ under the Lab's Assist law): the same push now moves the weight, and the detector sees it.",
        baseline: None,
    },
    Lesson {
        id: "gravity-coulomb",
        title: "Gravity δ and Coulomb γ (Fig. 7a)",
        question: "With gravity and friction cancelled, what does a 0.1 kg weight do to a 1 kg one?",
        choices: ["Nothing: it is too light", "Speeds up for ever", "Speeds up, then settles at a steady speed"],
        answer: 2,
        setup: Setup::Preset("fig7a"),
        task: "Watch the paper's step test run to its end (4 s).",
        goal: Goal::Protocol,
        explain: "With γ = δ = 1 only inertia and drag are left: the speed rises at T_o/J and settles where the drag balances the pull, T_o/F_b. The paper read 61 rad/s² and 28 rad/s, which set this model's J and F_b.",
        equation: "eqs. (24), (25): θ̈(0) = T_o/((1−α)J), θ̇(∞) = T_o/((1−β)F_b)",
        figure: "Fig. 7(a)",
        now_try: "Turn δ off in the Lab: the weight falls by itself.",
        baseline: Some(Baseline {
            what: "γ = 0, no Coulomb compensation",
            setup: BaselineSetup::Winch(no_gamma),
            measure: Measure::FirstReading,
        }),
    },
    Lesson {
        id: "viscous-runaway",
        title: "Viscous β and the runaway at β = 1 (Fig. 7c)",
        question: "Cancel all of the drag (β = 1). What happens to the speed?",
        choices: ["It settles a little higher than with half the drag cancelled", "It rises at a steady rate: nothing balances the pull", "It oscillates"],
        answer: 1,
        setup: Setup::Preset("fig7c"),
        task: "Watch the step test with β = 1 to its end (3 s).",
        goal: Goal::Protocol,
        explain: "With nothing left to balance the pull the speed rises at a steady rate (Fig. 7(c)'s 58 rad/s²), as long as the computer can see it. At 66 rad/s the velocity's A/D converter saturates: βF̂_bθ̇ stops growing, the drag above 66 rad/s is no longer cancelled, and the true speed (the plot's true line) levels where that drag balances the pull, near 66 + 28 = 94 rad/s, while the recorded speed stays flat at 66.",
        equation: "eq. (23) with β = 1: θ̇(t) = T_o t/((1−α)J)",
        figure: "Fig. 7(c)",
        now_try: "In the Lab set β = 0.8, as the paper advised for positioning.",
        baseline: Some(Baseline {
            what: "β = 0, no viscous compensation",
            setup: BaselineSetup::Winch(no_beta),
            measure: Measure::TopSpeed,
        }),
    },
    Lesson {
        id: "inertia",
        title: "Inertia α: lighter to start and stop (Fig. 7d)",
        question: "Compensate half the inertia (α = 0.5). How does the start change?",
        choices: ["Twice as fast", "The same", "Half as fast"],
        answer: 0,
        setup: Setup::Preset("fig7d"),
        task: "Watch the step test with α = 0.5 to its end (2 s).",
        goal: Goal::Protocol,
        explain: "α removes a share of the inertia the hand feels, so the same pull accelerates the weight 1/(1−α) = 2 times faster; the 10 Hz filter's lag trims it to about 110 of the theory's 121 rad/s².",
        equation: "eq. (24): θ̈(0) = T_o/((1−α)J)",
        figure: "Fig. 7(d), Fig. 8(c)",
        now_try: "Try α = 0.85 and 0.92 in the Lab (Fig. 9).",
        baseline: Some(Baseline {
            what: "α = 0, no inertia compensation",
            setup: BaselineSetup::Winch(no_alpha),
            measure: Measure::FirstReading,
        }),
    },
    Lesson {
        id: "hunting",
        title: "Why α near 1 hunts (Fig. 9)",
        question: "Compensate 92 % of the inertia. What does the weight do after the step?",
        choices: ["Settles smoothly", "Overshoots and rings", "Stops"],
        answer: 1,
        setup: Setup::Preset("fig9c"),
        task: "Watch the step test with α = 0.92 to its end (4 s).",
        goal: Goal::Protocol,
        explain: "The inertia compensation uses a filtered, differentiated speed that lags the truth; as α nears 1 the little inertia left cannot hide that lag, and a lightly damped mode near 1.5 Hz rings. The paper saw it from α = 0.9-0.95.",
        equation: "eq. (22): the denominator (1−α)Js + (1−β)F_b nears zero",
        figure: "Fig. 9(c), Sec. 4.4",
        now_try: "Run Fig. 9(a) (α = 0.85): a large overshoot, no ringing.",
        baseline: Some(Baseline {
            what: "α = 0",
            setup: BaselineSetup::Winch(no_alpha),
            measure: Measure::FirstReading,
        }),
    },
    Lesson {
        id: "constant-gain",
        title: "Constant gain G: which compensation is it?",
        question: "Double your force with G = 2 (eq. 7). Which compensation is that?",
        choices: ["α = β = γ = 0.5", "α = β = γ = 2", "only gravity"],
        answer: 0,
        setup: Setup::Custom(gain_two),
        task: "With G = 2, pull the weight down 20 cm.",
        goal: Goal::PullDown { metres: 0.2 },
        explain: "The motor adds (G − 1) times the detected force; substituting eq. (5) shows that is the same as compensating every term by 1 − 1/G, here 0.5.",
        equation: "eqs. (7), (13): T_m = (1 − 1/G)(Ĵθ̈ + F̂_bθ̇ + F̂_c) + ĝ",
        figure: "Sec. 3.1, Figs. 3, 4",
        now_try: "Compare in the Lab with eq. (16) and α = β = γ = 0.5.",
        baseline: Some(Baseline {
            what: "G = 1, no gain",
            setup: BaselineSetup::Winch(gain_one),
            measure: Measure::FirstReading,
        }),
    },
    Lesson {
        id: "wrong-hats",
        title: "What a wrong F̂_c does",
        question: "The identified Coulomb friction F̂_c is 50 % too high, and the motor cancels friction with it (γ = 1). What does the weight do when nobody holds it?",
        choices: ["It stays where it is: friction holds it", "It moves off by itself, then keeps a steady speed", "It moves off by itself, faster and faster"],
        answer: 1,
        setup: Setup::Custom(wrong_coulomb_hat),
        task: "The weight may already be moving. Catch it with your hand (drag it, or hold a push button) for a moment, then let go and watch it for 3 s without touching; press Check.",
        goal: Goal::LetGo { watch_s: 3.0 },
        // The numbers (the model, untouched): 14.4 rad/s, 0.144 m/s at the cord, and 0.49 N
        // detected; with the true F̂_c the weight stays put and the detector reads 0.
        explain: "The motor pushes with γF̂_c = 1.5 F_c in the direction the weight last moved, more than the 1.2 F_c of static friction: the weight breaks away by itself. It speeds up until the uncompensated viscous friction takes the excess, F_b θ̇ = 0.5 F_c: about 14 rad/s, 0.14 m/s at the cord, a steady speed. The detector subtracts the same wrong model (eq. 15): its error, F̂_c − F_c = 0.5 F_c, reads in full as a hand, about 0.49 N with nobody touching. Your result replays your own hand with the true F̂_c: the weight stays where you leave it, and the detector reads nothing.",
        equation: "eq. (15): T̂_o − T_o = (Ĵ − J)θ̈ + (F̂_b − F_b)θ̇ + (F̂_c − F_c) + …",
        figure: "Sec. 3.2",
        now_try: "In Sensors and identification set the F̂_c error to −50 %: the weight stays put, and your pull reads less than it is.",
        baseline: Some(Baseline {
            what: "the true F̂_c (the same hand)",
            setup: BaselineSetup::Winch(true_coulomb_hat),
            measure: Measure::Untouched,
        }),
    },
    Lesson {
        id: "root-locus",
        title: "Where do the poles go as α rises?",
        question: "Each cross in the Stability lab is a mode of the loop; the circled one is the slowest to die out. As you raise inertia compensation α from 0.5 to 0.95, where does it go?",
        choices: ["Left: more compensation, more damping", "Right, towards the red line: it loses its damping", "Nowhere: α only changes the feel"],
        answer: 1,
        setup: Setup::Custom(locus_start),
        task: "In the Stability lab (the page brings it into view), raise α (its slider there or in Assist law) from 0.5 to 0.95, watching the circled mode.",
        goal: Goal::AlphaReached { alpha: 0.95 },
        explain: "The motor adds αĴ times the filtered, differentiated velocity. The 10 Hz filter delays that push. Written for the speed ω (not the position), a delayed push acts like an extra mass on the speed, and the drag F_b like a spring pulling the speed back: together a new swinging mode near 1.5 Hz. The only thing that damps it is the inertia left uncompensated, (1 − α)J: as α nears 1 that damping goes to zero, the slow pair's damping ratio falls towards zero and the grey locus crosses the red line at α ≈ 1.03.",
        equation: "eq. (16) through the filter, for slow swings: (√2αJ/ω_c) ω̈ + (1 − α)J ω̇ + (1 − β)F_b ω = T_o",
        figure: "Sec. 4.4, Fig. 9",
        now_try: "Raise β to 0.5: the crossing moves a little and the pair slows down.",
        baseline: None,
    },
    Lesson {
        id: "mismatch-hunting",
        title: "Match the paper's hunting frequency",
        question: "The model rings from α ≈ 0.92, as the paper's winch did, but at 1.5 Hz; the paper saw 0.7-1.3 Hz. Which hardware detail would bring the frequency down?",
        choices: ["A heavier weight on the cord", "A differentiator that rolls off sooner (10-20 Hz)", "A faster computer"],
        answer: 1,
        setup: Setup::Custom(paper_hunting),
        task: "In the Stability lab (the page brings it into view), set the differentiator roll-off between 10 and 20 Hz and watch the frequency of the circled mode.",
        goal: Goal::HuntsInBand { lo_hz: 0.7, hi_hz: 1.3 },
        explain: "A real analogue differentiator is rolled off to keep tacho ripple out. Its lag adds to the filter's, and a delayed push acts like an extra mass on the speed: a longer delay, a larger mass, and the swing it makes with the drag as its spring is slower. The hunting frequency falls into the paper's range while the α where it starts hardly moves.",
        equation: "D(s) = k s / ((τ s + 1)(s/ω_d + 1)), ω_d = 2π × roll-off",
        figure: "Sec. 4.4",
        now_try: "Put a hand on it: set the hand mass to 1 kg. Ringing now needs α above 1.1: why α = 0.85 felt fine by hand.",
        baseline: None,
    },
    Lesson {
        id: "which-detector",
        title: "Which detector beside people?",
        question: "A robot works beside people and must notice a bump at once, without a force sensor. Which detector would you put on it?",
        choices: ["The paper's, eq. (6) on an arm (eq. 5 on the winch): the model subtracted from the motor torque", "The momentum observer: no acceleration signal, and fast", "The Kalman filter: the quickest on a step"],
        answer: 1,
        setup: Setup::Custom(arena_start),
        task: "In the Estimators panel (the page brings it into view), run the standard input \"the arm: link 1 falls onto a post\".",
        goal: Goal::DetectorsCompared {
            scenario: "arm-collision",
        },
        explain: "Eq. (6) needs θ̈, which only the 10 Hz filter makes usable, and that filter starts slowly: on the arm, eq. (6) crosses the threshold several milliseconds after the momentum observer (your result gives both times). The momentum observer integrates the motor torque against the change of momentum instead: no θ̈, its own bandwidth K (a first-order lag, which answers at once), and the coupling between the joints is in its model, so a bump on link 1 shows at joint 1 only. The Kalman filter is quick on the winch's step only because its default setting (how fast it lets the force drift) makes it follow about 6 times faster than the others: it pays with about 2.5 times the scatter, and tuned to follow as slowly it is no better. None of them sees a push below static friction.",
        equation: "r = K (p − ∫(T̂_m + Cᵀθ̇ − ĝ − F̂ + r) dt), p = M(θ) θ̇",
        figure: "beyond the paper: its Sec. 5, future work",
        now_try: "Run \"a push of half the static friction at rest\": every detector misses it by the whole push.",
        baseline: None,
    },
    Lesson {
        id: "arm-collision",
        title: "The arm: a bump on link 1 is seen at joint 1 only",
        question: "Link 1 falls onto a post at its middle. Which joints' detectors see it?",
        choices: ["Both joints", "Joint 1 only", "Neither: there is no force sensor"],
        answer: 1,
        setup: Setup::ArmPreset("collision"),
        task: "Watch link 1 settle onto the post (3 s).",
        goal: Goal::ArmRuns { seconds: 3.0 },
        explain: "A force on link 1 turns joint 1 only (Jᵀ F has no row for joint 2), and each joint's detector, eq. (6), sees exactly its own share. A force sensor at the tip would read nothing at all.",
        equation: "eq. (6): T̂_oi = Σ_j Ĵ_ij θ̈_j + Σ_jk D̂_ijk θ̇_j θ̇_k + F̂_bi θ̇_i + F̂_ci + ĝ_i − T̂_mi",
        figure: "Sec. 2.3",
        now_try: "Drag link 2 instead: now both joints feel it.",
        baseline: None,
    },
    Lesson {
        id: "virtual-manipulator",
        title: "The virtual manipulator: does a lighter arm feel lighter?",
        question: "The motors make the arm feel like one with 30 % of its link masses and less friction. Does the same drag load your hand less?",
        // Three answers as specific as each other (the right one alone was specific, and a
        // student read the answer from that).
        choices: ["Yes, on any drag: about 70 % less, as the links weigh 30 %", "No, on any drag: the motors' extra torque loads your hand more", "Within its reach yes: clearly less effort, not 70 % less; pulled out straight, no: more"],
        answer: 2,
        setup: Setup::ArmPreset("guiding-virtual"),
        task: "Grab the arm's tip and drag it 15 cm sideways in about a second (the 10 cm bar under the arm shows the scale; the arm reaches 70 cm), let go, then press Check.",
        goal: Goal::ArmTipMoved { metres: 0.15 },
        // The numbers: 15 cm drags of a smooth (minimum-jerk) hand in T s, then 1 s held,
        // joint 1's hand effort (its torque smoothed above 2 Hz, RMS) virtual / plain: T = 0.3:
        // 0.49, 0.5: 0.32, 1: 0.31, 2: 0.31; in whole-pixel steps about the same (0.31-0.48),
        // where the unsmoothed RMS (0.80, 0.38, 0.33, 0.43) rose to 0.76 at 2 s: the steps
        // ring the light arm; 30 cm out past the reach in 0.5 s: 1.53 (unsmoothed 2.88). An
        // independent model (its own code) found all of these within 15 %, and the modes.
        explain: "The motors supply the difference between the real arm and a virtual one with 30 % of its link masses (α_l = 0.7), a fifth of its viscous friction (β = 0.8), no Coulomb friction (γ = 1) and its weight held (δ_l = 1). Within the reach a 15 cm drag takes clearly less effort than plain guiding, slow or quick: 31 to 49 % with a smooth scripted hand, 33 to 57 % in students' mouse and finger drags (your result gives yours). Not the full 70 %: the inertia compensation uses θ̈ through the 10 Hz filter and comes about 23 ms late, so at each start your hand still pushes the whole inertia, and the late push leaves the hand-and-arm swing lightly damped (ζ = 0.13 against 0.45): the light arm rings at each of the pointer's pixel steps (your result smooths that ripple out of your effort). Pulled out straight, your hand beyond the arm's 0.7 m reach and held there, the elbow swings sideways with almost nothing to damp it, and the late compensation feeds that swing (it grows e-fold every 0.3 s): the arm shakes, and the effort comes out more than plain guiding's, the more the longer it shakes (from a tenth more to over 8 times in students' pulls). Let go of an arm that moves, or shakes, and it whirls on with what it has (its weight held, its friction compensated), slowing only over tens of seconds; let go of an arm at rest and it stays. Your result replays your own hand through both arms.",
        equation: "eq. (18): T_m = (Ĵ − J')θ̈ + (D̂ − D')θ̇θ̇ + (ĝ − g') + β F̂_b θ̇ + γ F̂_c",
        figure: "Sec. 3.2, eqs. (18)-(20)",
        now_try: "Press Start the task again and pull the tip out past the arm's reach: the light arm shakes. Then pick the guiding preset (gravity only) and do the same.",
        baseline: Some(Baseline {
            what: "plain guiding, the real arm's weight held only",
            setup: BaselineSetup::ArmPreset("guiding"),
            measure: Measure::FirstReading,
        }),
    },
];

impl Lesson {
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
    /// lab or the estimators; none for a task on the scene itself (any winch screen will do).
    pub fn panel(&self) -> Option<&'static str> {
        match (self.setup, self.goal) {
            (Setup::ArmPreset(_), _) => None,
            (_, Goal::AlphaReached { .. } | Goal::HuntsInBand { .. }) => Some("stability"),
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
            for text in [
                l.title, l.question, l.task, l.explain, l.equation, l.figure, l.now_try,
            ] {
                assert!(!text.is_empty(), "{}", l.id);
            }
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
        }
    }
}
