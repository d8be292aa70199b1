//! Power Assist Lab's model: the block diagrams of "Force detection and active power
//! assistance of a direct-drive manipulator" (Figs. 1-5) in code, with the experiments of its
//! Sec. 4 and their theory.
//!
//! - [`plant`]: the winch, eqs. (1)-(3) (Fig. 1).
//! - [`sensors`]: tacho, differentiator, A/D, low-pass, D/A, servo amplifier (Sec. 2.4, 4.1).
//! - [`detector`]: the manual torque detector, eq. (5) (Fig. 2).
//! - [`assist`]: the assist laws, eqs. (7), (11), (13), (16) (Figs. 3-5).
//! - [`closed_loop`]: everything wired as in Fig. 5.
//! - [`theory`]: eqs. (21)-(26) and the linearised loop with its filters.
//! - [`experiments`]: Sec. 4's protocols and metrics; [`report`]: the paper-versus-model table.
//! - [`arm`]: the n-link arm of eqs. (6), (19) and its plant; [`arm_loop`]: per-joint detection
//!   (eq. 6), constant gain per joint (eq. 14) and the virtual manipulator (eqs. 18-20).
//!
//! The crate has no I/O, no clock and no OS randomness; it builds for wasm32 unchanged.
//! Equations are the corrected forms listed in docs/equations.md (the recovered text of the
//! paper lost the dots over θ̈).

pub mod arm;
pub mod arm_loop;
pub mod assist;
pub mod closed_loop;
pub mod detector;
pub mod error;
pub mod experiments;
pub mod paper;
pub mod plant;
pub mod report;
pub mod sensors;
pub mod theory;
