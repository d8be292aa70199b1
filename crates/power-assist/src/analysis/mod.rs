//! What the page's labs and the CLI analyse the loop with: the stability lab (linearised loop,
//! poles, the α-β map) and its frequency response, identification of the hats, and the estimator arena.

pub mod estimators;
pub mod frequency;
pub mod identification;
pub mod stability;
