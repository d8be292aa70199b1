//! The blocks of the paper's loop that the winch and the arm share: the sensor chain
//! (Fig. 5), the detector (eq. 5), the assist laws (eqs. 7-16) and the hand that operates them.

pub mod assist;
pub mod detector;
pub mod hand;
pub mod noise;
pub mod sensors;
