// One fixed seed for the JavaScript property tests, as for the Rust ones (the same cases in
// CI as here; a failure names its counterexample and replays with this seed).
export const SEED = 20_261_220;
