//! The record of every control period for the CSV export (the last [`RECORD_S`] seconds).

use super::*;

#[wasm_bindgen]
impl Lab {
    /// The recorded run as CSV, the columns of `power-assist simulate`.
    pub fn csv(&self) -> String {
        let mut out = String::with_capacity(self.recording.len() * 90 + 200);
        out.push_str(CSV_HEADER);
        out.push('\n');
        for s in &self.recording {
            out.push_str(&s.csv_row());
        }
        out
    }

    /// Whether the recorded run holds a force on the weight (a hand's or a hung weight's): a
    /// run a reload would lose, so the page asks before it reloads in another language.
    pub fn recorded_force(&self) -> bool {
        self.recording.iter().any(|s| s.manual_torque_nm != 0.0)
    }
}

impl Lab {
    pub(crate) fn clear_records(&mut self) {
        self.protocol_clock.reset();
        self.run_start_s = self.lp.time_s();
        self.recording.clear();
        self.history.clear();
        self.dropped = false;
    }

    /// The recording as one slice: borrowed while the deque is contiguous (until the 60 s cap
    /// starts dropping the oldest samples), copied only after that.
    pub(crate) fn record(&self) -> std::borrow::Cow<'_, [Sample]> {
        match self.recording.as_slices() {
            (all, []) => std::borrow::Cow::Borrowed(all),
            _ => std::borrow::Cow::Owned(self.recording.iter().copied().collect()),
        }
    }
}
