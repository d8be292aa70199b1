//! Power Assist Lab's results section: the paper's Sec. 4 claims, one module per figure or
//! claim, each asserting the paper's numbers against the model (or, where the model honestly
//! does not reach them, the model's own value with the deviation named).

mod arm_assistance;
mod arm_dynamics;
mod bad_input;
mod detection;
mod docs;
mod energy;
mod estimator_arena;
mod fig7_step_response;
mod fig8_damping;
mod fig9_hunting;
mod frequency_response;
mod gain_laws;
mod gravity_only;
mod home_potential;
mod ideal_sensors;
mod manual_handling;
mod probes;
mod properties;
mod stability_lab;

/// Reading tolerance for the paper's numbers: a line width on the printed figures, about 5 %.
pub const READING: f64 = power_assist::report::READING_TOLERANCE;
