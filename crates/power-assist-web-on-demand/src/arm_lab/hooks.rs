//! Exports only the end-to-end tests call (the `test-hooks` feature, which `cargo xtask test`
//! builds and the shipped page does not carry).

use super::*;

#[wasm_bindgen]
impl ArmLab {
    /// Mean true and detected torques per joint over the last `seconds` of the plot history,
    /// as JSON `{"external":[..],"detected":[..]}`.
    pub fn recent_means(&self, seconds: f64) -> String {
        let end = self.history.back().map_or(0.0, |s| s.t_s);
        let tail: Vec<&ArmSample> = self
            .history
            .iter()
            .filter(|s| s.t_s >= end - seconds)
            .collect();
        let n = tail.len().max(1) as f64;
        let mean = |f: &dyn Fn(&ArmSample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / n;
        serde_json::json!({
            "external": [mean(&|s| s.external[0]), mean(&|s| s.external[1])],
            "detected": [mean(&|s| s.detected[0]), mean(&|s| s.detected[1])],
        })
        .to_string()
    }
}
