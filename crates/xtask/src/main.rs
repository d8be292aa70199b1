//! `cargo xtask`: the project's automation, written in Rust with no dependencies.
//!
//! - `cargo xtask test`: installs what is missing, then runs every check: format, clippy,
//!   native tests, the model's wasm32 build (the page's two modules) and the browser tests
//!   (among them the modules' exports driven from node, `tests/browser/wasm-*.test.mjs`).
//! - `cargo xtask serve [--port N]`: installs what is missing, builds the page into `dist/`
//!   and serves it on 127.0.0.1.
//! - `cargo xtask dist`: builds `dist/`, the static site for any web host, with the
//!   single-file page `dist/power-assist-lab.html` (see `dist.rs`).
//! - `cargo xtask build-web`: only builds `web/pkg/`.
//! - `cargo xtask bench-anchors`: the arm's dynamics timed beside Pinocchio and MuJoCo
//!   (installed into a local virtual environment; see `bench.rs`). Not part of `test`.
//! - `cargo xtask bench-wasm`: the closed loop in the page's wasm (node) against native.
//!
//! Every install step is idempotent: a tool already present at the pinned version is used.

mod bench;
mod catalog;
mod dist;
mod install;
mod serve;
mod sha256;
mod zip;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The pinned wasm-bindgen version: the crate (`=` in Cargo.toml) and the CLI must match.
pub const WASM_BINDGEN_VERSION: &str = "0.2.130";
/// The pinned wasm-pack version.
pub const WASM_PACK_VERSION: &str = "0.15.1";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("test") => test(&args[1..]),
        Some("serve") => serve::serve(&args[1..]),
        Some("dist") => dist::dist(&args[1..]),
        Some("build-web") => build_web_command(&args[1..]),
        Some("bench-anchors") => bench::bench_anchors(&args[1..]),
        Some("bench-wasm") => bench::bench_wasm(&args[1..]),
        _ => Err("usage: cargo xtask test [--no-browser] | serve [--port N] [--no-build] [--dir DIR] | dist [--no-build] [--out DIR] [--stamp WORD] [--web DIR] | build-web [--test-hooks] | bench-anchors | bench-wasm".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (two levels above this crate).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("xtask lives in crates/xtask")
        .to_path_buf()
}

/// Runs a command in the workspace root, echoing it; fails on a non-zero exit.
pub fn run(program: &str, args: &[&str]) -> Result<(), String> {
    run_in(&root(), program, args)
}

/// Runs a command in the workspace root with extra environment variables, echoing it.
pub fn run_env(program: &str, args: &[&str], env: &[(&str, &str)]) -> Result<(), String> {
    run_with(&root(), program, args, env)
}

/// Runs a command in `dir`, echoing it; fails on a non-zero exit.
pub fn run_in(dir: &Path, program: &str, args: &[&str]) -> Result<(), String> {
    run_with(dir, program, args, &[])
}

fn run_with(dir: &Path, program: &str, args: &[&str], env: &[(&str, &str)]) -> Result<(), String> {
    eprintln!("$ {program} {}", args.join(" "));
    let status = Command::new(program)
        .args(args)
        .envs(env.iter().copied())
        .current_dir(dir)
        .status()
        .map_err(|e| format!("cannot start {program}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{program} {} failed ({status})", args.join(" ")))
    }
}

/// The page's two wasm modules: the crate and the folder of `web/` wasm-pack writes it to.
/// The main module loads with the page; the on-demand module only when a student first opens the
/// Estimators panel.
pub const MODULES: [(&str, &str); 2] = [
    ("crates/power-assist-web-main", "pkg"),
    ("crates/power-assist-web-on-demand", "pkg-on-demand"),
];

/// Builds the page's wasm modules into `web/pkg/` and `web/pkg-on-demand/` with wasm-pack
/// (`--target web`, wasm-opt off), in the workspace's `wasm-release` profile (whole-program
/// LTO, the model optimised for speed, the rest for size), as the page ships them.
pub fn build_web() -> Result<(), String> {
    build_web_with(false)
}

/// `cargo xtask build-web [--test-hooks]`: the page's modules as shipped, or with the test
/// hooks as `cargo xtask test` builds them (then `dist --no-build` and the browser tests).
fn build_web_command(args: &[String]) -> Result<(), String> {
    let hooks = match args {
        [] => false,
        [a] if a == "--test-hooks" => true,
        _ => return Err(format!("build-web takes only --test-hooks, got {args:?}")),
    };
    install::web_tools()?;
    build_web_with(hooks)
}

/// [`build_web`], with the exports only the end-to-end tests call when `test_hooks` (the
/// crates' `test-hooks` feature: `recorded_samples`, `benchmark`, `recent_means`). Only
/// `cargo xtask test` builds them; the 250 KB first-load budget is checked on that build, the
/// larger of the two.
pub fn build_web_with(test_hooks: bool) -> Result<(), String> {
    install::build_tools()?;
    for (krate, dir) in MODULES {
        let features: &[&str] = if test_hooks {
            &["--", "--features", "test-hooks"]
        } else {
            &[]
        };
        run(
            "wasm-pack",
            &[
                "build",
                krate,
                "--profile",
                "wasm-release",
                "--target",
                "web",
                "--mode",
                "no-install",
                "--no-pack",
                "--out-dir",
                &format!("../../web/{dir}"),
            ]
            .iter()
            .chain(features)
            .copied()
            .collect::<Vec<_>>(),
        )?;
        wasm_opt(&root().join("web").join(dir).join(format!(
            "{}_bg.wasm",
            krate.trim_start_matches("crates/").replace('-', "_")
        )))?;
    }
    Ok(())
}

/// binaryen's `wasm-opt -O3` on a module wasm-pack built, in place (wasm-pack's own would
/// download binaryen, which this machine cannot, so it is off in the crates' metadata; the npm
/// package is pinned beside terser; `build_web` installs it first). Measured on the page
/// module: 468 KB to 435 KB as served (dist strips the function names either way), 2 KB more
/// gzip, and the closed loop in node 4 % to 47 % faster in five alternating runs. The floating-point operations are kept as they
/// are (binaryen does no fast-math), so the page's numbers stay the CLI's (a browser test).
fn wasm_opt(wasm: &Path) -> Result<(), String> {
    let tool = root().join("crates/xtask/minify/node_modules/.bin/wasm-opt");
    let file = wasm.to_str().ok_or("build-web: a wasm path is not UTF-8")?;
    run(&tool.to_string_lossy(), &["-O3", file, "-o", file])
}

/// `cargo xtask test`: installs what is missing, then every check in turn.
fn test(args: &[String]) -> Result<(), String> {
    let browser = !args.iter().any(|a| a == "--no-browser");
    install::rust_target()?;
    let web = root().join("crates/power-assist-web-main").exists();
    if web {
        install::web_tools()?;
    }
    let browser = browser && web && root().join("tests/browser/package.json").exists();
    // Debian's Chromium installs while cargo compiles.
    let apt = browser.then(install::chromium_in_background);
    native_checks()?;
    if web {
        build_web_with(true)?;
        dist::dist(&["--no-build".to_owned()])?;
        install::chromium_wait(apt)?;
    }
    if root().join("tests/browser/package.json").exists() {
        install::npm_packages()?;
        lint_page()?;
        if web {
            type_check_page()?;
        }
        // The page's pure modules, unit-tested in node (tests/browser/unit); with the
        // browser, every test of the folder (these included).
        let only_units = ["--test", "--test-concurrency=1", "unit/"];
        let all = ["--test", "--test-concurrency=1"];
        // The CLI the native tests built, for the page's comparison with `reproduce`.
        let cli = target_dir().join("release/power-assist");
        run_with(
            &root().join("tests/browser"),
            "node",
            if browser { &all[..] } else { &only_units[..] },
            &[("POWER_ASSIST_CLI", &cli.to_string_lossy())],
        )?;
    }
    eprintln!("xtask: all checks passed");
    Ok(())
}

/// Format, clippy, the native tests and the docs without a warning (intra-doc links stay
/// honest). The model's wasm32 build is the page modules' (`build_web`), which compile it
/// unchanged.
fn native_checks() -> Result<(), String> {
    run("cargo", &["fmt", "--all", "--", "--check"])?;
    run(
        "cargo",
        &[
            "clippy",
            "--workspace",
            "--all-targets",
            "--features",
            "power-assist-web-main/test-hooks,power-assist-web-on-demand/test-hooks",
            "--release",
            "--",
            "-D",
            "warnings",
        ],
    )?;
    run("cargo", &["test", "--workspace", "--release"])?;
    print_reliability_figures();
    run_env(
        "cargo",
        &["doc", "--workspace", "--no-deps", "--release"],
        &[("RUSTDOCFLAGS", "-D warnings")],
    )
}

/// Cargo's target folder (`CARGO_TARGET_DIR`, else `target/`).
fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root().join("target"), PathBuf::from)
}

/// The property-based tests' figures (cases tried, accepted, refused; panics, NaN), which each
/// writes to `target/tmp/reliability/` (docs/reliability.md records them).
fn print_reliability_figures() {
    let dir = target_dir().join("tmp/reliability");
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return;
    };
    let mut files: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    files.sort();
    eprintln!("xtask: property-based tests:");
    for f in files {
        if let Ok(text) = std::fs::read_to_string(&f) {
            eprintln!("  {}", text.trim_end());
        }
    }
}

/// The page's JavaScript type-checked by TypeScript from its JSDoc (web/tsconfig.json; the
/// wasm modules' types are wasm-bindgen's, generated by `build_web`); an error fails.
fn type_check_page() -> Result<(), String> {
    install::build_tools()?;
    run(
        "crates/xtask/minify/node_modules/.bin/tsc",
        &["--noEmit", "-p", "web"],
    )
}

/// The page's JavaScript, linted by ESLint (config in tests/browser/); a finding fails.
fn lint_page() -> Result<(), String> {
    run(
        "tests/browser/node_modules/.bin/eslint",
        &[
            "-c",
            "tests/browser/eslint.config.mjs",
            "--max-warnings",
            "0",
            "web",
            "tests/browser",
        ],
    )
}
