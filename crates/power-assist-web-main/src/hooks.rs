//! Exports only the end-to-end tests call (the `test-hooks` feature, which `cargo xtask test`
//! builds and the shipped page does not carry).

use super::*;

#[wasm_bindgen]
impl Lab {
    /// Number of recorded control periods.
    pub fn recorded_samples(&self) -> usize {
        self.recording.len()
    }

    /// Runs the Fig. 7(d) closed loop for `seconds` of simulated time off-screen (for the page's
    /// speed measurement; the page times it). Returns the final velocity.
    pub fn benchmark(seconds: f64) -> Result<f64, JsError> {
        if !seconds.is_finite() || !(0.0..=60.0).contains(&seconds) {
            return Err(js(format!(
                "seconds must be a number in [0, 60], got {}",
                power_assist::error::number(seconds)
            )));
        }
        let sc = ex::fig7('d').ok_or_else(|| js("fig7d preset missing"))?;
        let mut lp = ClosedLoop::new(sc.params).map_err(js)?;
        lp.step(Hand::Free, seconds);
        Ok(lp.sample().omega_rad_s)
    }

    /// Panics, for the test that the page shows a panic's message (`#panic`).
    pub fn panic_for_test() {
        panic!("a panic the end-to-end test asked for");
    }
}
