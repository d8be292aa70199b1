//! Property-based tests of the page's settings format (issue 28): a settings object from a
//! file, the browser's storage or a link (whose values arrive as text) is refused with a
//! message or accepted whole, and an accepted one writes and reads back unchanged.

use power_assist_web_common::settings::Settings;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

/// The property tests' seed (the date they were written).
const SEED: u64 = 20_261_220;

/// A value a settings field may be given: a number of any size or sign, one written as text
/// (a link's), not a number at all, a flag, null, or a nested value.
fn any_value() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::Value;
    prop_oneof![
        4 => (-2.0f64..2.0).prop_map(Value::from),
        1 => prop_oneof![Just(0.0), Just(1e308), Just(-1e308), Just(4.0), Just(60.0), Just(1e-12)]
            .prop_map(Value::from),
        2 => prop_oneof![
            Just("0.5"), Just("1e309"), Just("NaN"), Just(" 1"), Just("x"), Just(""), Just("variable"),
            Just("gain-current"), Just("fig7a"), Just("custom"), Just("true"),
        ]
        .prop_map(Value::from),
        1 => any::<bool>().prop_map(Value::from),
        1 => Just(Value::Null),
        1 => Just(serde_json::json!([1, 2])),
        1 => Just(serde_json::json!({"a": 1})),
    ]
}

/// The default settings with up to four fields changed, up to two removed and maybe an
/// unknown one added.
fn any_settings() -> impl Strategy<Value = serde_json::Value> {
    let base: serde_json::Value = serde_json::from_str(&Settings::default().to_json()).unwrap();
    let keys: Vec<String> = base.as_object().unwrap().keys().cloned().collect();
    let n = keys.len();
    (
        proptest::collection::vec((0..n, any_value()), 0..=4),
        proptest::collection::vec(0..n, 0..=2),
        prop::option::of(any_value()),
    )
        .prop_map(move |(changes, removed, unknown)| {
            let mut v = base.clone();
            let obj = v.as_object_mut().unwrap();
            for (k, x) in changes {
                obj.insert(keys[k].clone(), x);
            }
            for k in removed {
                obj.remove(&keys[k]);
            }
            if let Some(x) = unknown {
                obj.insert("no_such_setting".into(), x);
            }
            v
        })
}

#[test]
fn any_settings_object_is_refused_with_a_message_or_read_back_unchanged() {
    let mut runner = TestRunner::new(Config {
        cases: 2000,
        failure_persistence: None,
        // One fixed seed: the same cases on every run, so that a run in CI is the run here
        // (change SEED to explore others).
        rng_seed: proptest::test_runner::RngSeed::Fixed(SEED),
        ..Config::default()
    });
    let counts = std::cell::RefCell::new((0usize, 0usize));
    runner
        .run(&any_settings(), |v| {
            let mut c = counts.borrow_mut();
            c.0 += 1;
            match Settings::from_json(&v.to_string()) {
                Err(m) => {
                    prop_assert!(!m.is_empty() && !m.contains('\n'), "{v}: {m}");
                }
                Ok(s) => {
                    c.1 += 1;
                    let again = Settings::from_json(&s.to_json());
                    prop_assert_eq!(again.as_ref(), Ok(&s), "{}", v);
                }
            }
            Ok(())
        })
        .unwrap();
    let (tried, accepted) = *counts.borrow();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("reliability");
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(
        dir.join("settings.txt"),
        format!(
            "settings JSON (files, storage, links): {tried} objects tried, {accepted} accepted and read back unchanged, {} refused with a one-line message; 0 panics\n",
            tried - accepted
        ),
    );
}

/// Any text at all (not only objects) is refused or read, never a panic.
#[test]
fn any_text_is_refused_or_read() {
    proptest!(ProptestConfig { cases: 1000, failure_persistence: None,
        // One fixed seed: the same cases on every run, so that a run in CI is the run here
        // (change SEED to explore others).
        rng_seed: proptest::test_runner::RngSeed::Fixed(SEED), ..ProptestConfig::default() },
    |(text in "\\PC{0,200}")| {
        let _ = Settings::from_json(&text);
    });
}
