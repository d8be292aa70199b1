//! The winch scene of Sec. 4.1 (Fig. 6) drawn to scale on a 2D canvas: drum, cord, main and
//! auxiliary weights, a depth ruler, the floor, the manual-force arrow, and a magnified drum.
//! The view follows the weight when it leaves the middle of the canvas.

mod draw;

pub use draw::draw;

/// Metres of cord the canvas shows top to bottom (sets the scale: CSS height / 1.2 m).
pub const VIEW_HEIGHT_M: f64 = 1.2;
/// Main weight: a 1 kg steel cylinder, Ø 50 mm × 65 mm (7.8 t/m³ gives 1.0 kg).
pub const MAIN_WEIGHT_SIZE_M: (f64, f64) = (0.05, 0.065);
/// Auxiliary weight: a 0.1 kg steel block, 30 × 15 × 28 mm, hung below the main weight.
pub const AUX_WEIGHT_SIZE_M: (f64, f64) = (0.03, 0.028);
/// Arrow length per newton of manual force.
pub const ARROW_PX_PER_N: f64 = 25.0;
/// The smallest the main weight is drawn (CSS px, width and height): a target to grab and a
/// shape to see from the back of a classroom; the scene says it is not to scale.
pub const MIN_WEIGHT_PX: (f64, f64) = (56.0, 64.0);
/// The true force's colour: the same blue in the scene, the readouts and the plots; 5.3:1 on
/// the scene's background.
pub const TRUE_COLOUR: &str = "#0072b2";
/// The detected force's colour (a darker Okabe-Ito green, 5.5:1 on the background).
pub const DETECTED_COLOUR: &str = "#007a5a";
/// The hand's spring (a darker Okabe-Ito vermilion, 4.9:1).
const HAND_COLOUR: &str = "#b34f00";
/// Scene text size (CSS px): 16 px reads from the back of a classroom.
/// The scene's font at `px` CSS px times the text scale (present mode's larger text), bold or
/// not.
fn scene_font(px: f64, bold: bool) -> String {
    let size = px * power_assist_web_common::text_scale();
    format!("{}{size:.0}px sans-serif", if bold { "bold " } else { "" })
}

/// What the scene needs from the model each frame.
#[derive(Debug, Clone)]
pub struct SceneState {
    /// Weight depth below the top stop.
    pub depth_m: f64,
    /// Drum angle.
    pub theta_rad: f64,
    /// Cord travel (floor depth).
    pub travel_m: f64,
    /// Auxiliary weight hung.
    pub aux: bool,
    /// True manual force on the weight (positive down).
    pub manual_force_n: f64,
    /// Detected manual force (positive down).
    pub detected_force_n: f64,
    /// Where the hand's spring is anchored, if grabbed.
    pub anchor_depth_m: Option<f64>,
    /// A cue to show beside the weight, or empty.
    pub cue: String,
}

/// The view: which depth is at the top of the canvas and the scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Depth at the canvas top (m); the drum sits at depth 0.
    pub top_m: f64,
    /// CSS pixels per metre.
    pub px_per_m: f64,
    /// Canvas width in CSS px.
    pub width_px: f64,
    /// Canvas height in CSS px.
    pub height_px: f64,
}

impl Camera {
    /// A camera for a canvas of this CSS size, with the drum near the top.
    pub fn new(width_px: f64, height_px: f64) -> Self {
        Self {
            top_m: -0.1,
            px_per_m: height_px / VIEW_HEIGHT_M,
            width_px,
            height_px,
        }
    }

    /// Moves the view so that `depth_m` stays in the middle 50 % of the canvas.
    pub fn follow(&mut self, depth_m: f64, travel_m: f64) {
        let view = self.height_px / self.px_per_m;
        let lo = self.top_m + 0.25 * view;
        let hi = self.top_m + 0.75 * view;
        if depth_m < lo {
            self.top_m -= lo - depth_m;
        } else if depth_m > hi {
            self.top_m += depth_m - hi;
        }
        self.top_m = self.top_m.clamp(-0.1, travel_m + 0.15 - view);
    }

    /// CSS y of a depth.
    pub fn y(&self, depth_m: f64) -> f64 {
        (depth_m - self.top_m) * self.px_per_m
    }

    /// Depth at a CSS y.
    pub fn depth_at(&self, y_px: f64) -> f64 {
        self.top_m + y_px / self.px_per_m
    }

    /// CSS x of the cord.
    pub fn cord_x(&self) -> f64 {
        0.5 * self.width_px
    }

    /// CSS position of the main weight's centre.
    pub fn weight_centre(&self, depth_m: f64) -> (f64, f64) {
        (self.cord_x(), self.y(depth_m) + 0.5 * self.weight_px().1)
    }

    /// The main weight's vertical axis on screen, top to bottom (for hit-testing).
    pub fn weight_span(&self, depth_m: f64) -> ((f64, f64), (f64, f64)) {
        let (x, top) = (self.cord_x(), self.y(depth_m));
        ((x, top), (x, top + self.weight_px().1))
    }

    /// The main weight as drawn (CSS px): to scale where that is large enough to grab and to
    /// read from the back of a classroom, else at least [`MIN_WEIGHT_PX`].
    pub fn weight_px(&self) -> (f64, f64) {
        let k = self.px_per_m;
        (
            (MAIN_WEIGHT_SIZE_M.0 * k).max(MIN_WEIGHT_PX.0),
            (MAIN_WEIGHT_SIZE_M.1 * k).max(MIN_WEIGHT_PX.1),
        )
    }

    /// The auxiliary weight as drawn (CSS px).
    pub fn aux_px(&self) -> (f64, f64) {
        let k = self.px_per_m;
        (
            (AUX_WEIGHT_SIZE_M.0 * k).max(0.6 * MIN_WEIGHT_PX.0),
            (AUX_WEIGHT_SIZE_M.1 * k).max(0.4 * MIN_WEIGHT_PX.1),
        )
    }
}
