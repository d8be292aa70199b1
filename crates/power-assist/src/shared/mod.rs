//! Helpers shared by several parts of the model: numerics and friction.

pub mod friction;
pub mod math;
