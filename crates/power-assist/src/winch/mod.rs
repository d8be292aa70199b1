//! The 1-DOF direct-drive winch of Sec. 4: its plant (eqs. 1-3), the closed loop of Fig. 5,
//! the theory of eqs. (21)-(26) and the calibration of J and F_b from Fig. 7(a).

pub mod calibration;
pub mod closed_loop;
pub mod period;
pub mod plant;
pub mod probe;
pub mod theory;
