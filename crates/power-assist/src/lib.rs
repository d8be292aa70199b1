//! Power Assist Lab's model: the block diagrams of "Force detection and active power
//! assistance of a direct-drive manipulator" (Figs. 1-5) in code, with the experiments of its
//! Sec. 4 and their theory.
//!
//! The source is grouped by role; each module is also re-exported at the root, the path the
//! other crates use (`power_assist::closed_loop`, `power_assist::sensors`, ...):
//!
//! - [`blocks`]: what the winch and the arm share: [`sensors`] (tacho, differentiator, A/D,
//!   low-pass, D/A, servo amplifier; Sec. 2.4, 4.1), [`detector`] (eq. 5, Fig. 2), [`assist`]
//!   (eqs. 7, 11, 13, 16; Figs. 3-5) and the operator's hand.
//! - [`winch`]: [`plant`] (eqs. 1-3, Fig. 1), [`closed_loop`] (Fig. 5 wired up), [`theory`]
//!   (eqs. 21-26 and the linearised loop with its filters), [`calibration`] (J and F_b solved
//!   from Fig. 7(a) through the model's own D/A).
//! - [`arm`]: the n-link arm of eqs. (6), (19) and its plant; [`arm_loop`]: per-joint detection
//!   (eq. 6), constant gain per joint (eq. 14) and the virtual manipulator (eqs. 18-20).
//! - [`analysis`]: [`stability`] (the stability lab), [`estimators`] (eq. 5 beside the
//!   disturbance observer, the momentum observer and a Kalman filter on the same signals) and
//!   [`identification`] (an excitation experiment and least squares for the hats).
//! - [`experiments`]: Sec. 4's protocols and metrics; [`report`]: the paper-versus-model table.
//! - [`params`]: one definition (name, unit, range, default) per user-settable parameter;
//!   [`paper`]: every number the paper reports; [`shared`]: numerics and friction helpers.
//!
//! The crate has no I/O, no clock and no OS randomness; it builds for wasm32 unchanged.
//!
//! Fig. 7(a) in four lines: the auxiliary weight hung at rest under Coulomb and gravity
//! compensation, read as the paper read its record (eq. 24's initial rate, eq. 25's velocity):
//!
//! ```
//! use power_assist::experiments as ex;
//! let sc = ex::fig7('a').unwrap();
//! let record = sc.run().unwrap();
//! let rate = ex::first_order_initial_rate(&record).unwrap();
//! assert!((rate - 61.0).abs() < 0.05 * 61.0); // the paper's 61 rad/s², within reading
//! assert!((ex::final_velocity(&record, 0.5) - 28.0).abs() < 0.05 * 28.0);
//! ```
//!
//! Start with `cargo run --example fig7a`; the architecture is in ARCHITECTURE.md and the
//! equations as implemented, with their sources, in docs/.
//! Equations are the corrected forms listed in docs/equations.md (the recovered text of the
//! paper lost the dots over θ̈).

pub mod analysis;
pub mod arm;
pub mod blocks;
pub mod error;
pub mod experiments;
pub mod paper;
pub mod parallel;
pub mod params;
pub mod report;
pub mod shared;
pub mod winch;

// The flat paths the CLI, the page, the tests and the docs use: each module is one block of
// the paper's diagrams or one analysis, wherever its role puts its source.
pub use analysis::{estimators, frequency, identification, stability};
pub use arm::closed_loop as arm_loop;
pub use blocks::{assist, detector, sensors};
pub use winch::{calibration, closed_loop, plant, probe, theory};
