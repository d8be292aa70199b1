//! What the page's labs and the CLI analyse the loop with: the stability lab (linearised loop,
//! poles, the α-β map), identification of the hats, and the estimator arena.

pub mod estimators;
pub mod identification;
pub mod stability;
