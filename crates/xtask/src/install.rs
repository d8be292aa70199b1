//! Idempotent installation of what the project needs: the wasm32 target, the pinned
//! wasm-bindgen CLI and wasm-pack, Debian's Chromium, the browser tests' npm packages and
//! the build's npm tools (terser and wasm-opt).

use std::path::Path;
use std::process::{Child, Command, Stdio};

use crate::{root, run, run_in, WASM_BINDGEN_VERSION, WASM_PACK_VERSION};

/// `rustup target add wasm32-unknown-unknown` (0.1 s when present).
pub fn rust_target() -> Result<(), String> {
    run("rustup", &["target", "add", "wasm32-unknown-unknown"])
}

/// The `--version` output of `program`, or `None` if it does not run.
pub(crate) fn version_of(program: &str) -> Option<String> {
    let out = Command::new(program).arg("--version").output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Installs `krate` at `version` with `cargo install --force` unless every one of `programs`
/// reports that version already.
fn cargo_tool(programs: &[&str], krate: &str, version: &str, extra: &[&str]) -> Result<(), String> {
    if programs
        .iter()
        .all(|p| version_of(p).is_some_and(|v| v.contains(version)))
    {
        return Ok(());
    }
    let mut args = vec!["install", krate, "--version", version, "--force"];
    args.extend_from_slice(extra);
    run("cargo", &args)
}

/// The pinned wasm-bindgen CLI (no `--locked`: its lockfile pins a crate the registry lacks)
/// and wasm-pack.
pub fn web_tools() -> Result<(), String> {
    rust_target()?;
    cargo_tool(
        &["wasm-bindgen"],
        "wasm-bindgen-cli",
        WASM_BINDGEN_VERSION,
        &["--no-default-features", "--bin", "wasm-bindgen"],
    )?;
    cargo_tool(
        &["wasm-pack"],
        "wasm-pack",
        WASM_PACK_VERSION,
        &["--locked"],
    )
}

/// A Japanese font for the browser tests (the page in Japanese uses the system's fonts; a
/// fresh Debian has none, and Chromium would draw boxes). IPA Gothic, Debian's
/// `fonts-ipafont-gothic`, 3.5 MB.
const JAPANESE_FONT: &str = "/usr/share/fonts/opentype/ipafont-gothic/ipag.ttf";

/// Starts `apt-get install chromium fonts-ipafont-gothic` in the background if Chromium or the
/// Japanese font is missing, so that it overlaps the compiles. `None` when nothing needs
/// installing.
pub fn chromium_in_background() -> Option<Child> {
    if Path::new("/usr/bin/chromium").exists() && Path::new(JAPANESE_FONT).exists() {
        return None;
    }
    eprintln!(
        "$ apt-get update && apt-get install -y chromium fonts-ipafont-gothic (in the background)"
    );
    Command::new("sh")
        .args([
            "-c",
            "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver fonts-ipafont-gothic",
        ])
        .stdout(Stdio::null())
        .spawn()
        .ok()
}

/// Waits for [`chromium_in_background`] and checks that Chromium is there.
pub fn chromium_wait(child: Option<Option<Child>>) -> Result<(), String> {
    if let Some(Some(mut c)) = child {
        let status = c.wait().map_err(|e| format!("apt-get: {e}"))?;
        if !status.success() {
            return Err(format!("apt-get install chromium failed ({status})"));
        }
    }
    Ok(())
}

/// `npm ci` in tests/browser unless node_modules matches package-lock.json already.
pub fn npm_packages() -> Result<(), String> {
    npm_ci(&root().join("tests/browser"))
}

/// The build's npm tools, pinned in crates/xtask/minify/package-lock.json: terser (the
/// scripts) and binaryen's wasm-opt (the wasm).
pub fn build_tools() -> Result<(), String> {
    npm_ci(&root().join("crates/xtask/minify"))
}

/// `npm ci` in `dir` unless its node_modules matches its package-lock.json already.
fn npm_ci(dir: &Path) -> Result<(), String> {
    let lock = std::fs::read(dir.join("package-lock.json")).ok();
    let stamp = std::fs::read(dir.join("node_modules/.installed-lock.json")).ok();
    if lock.is_some() && lock == stamp {
        return Ok(());
    }
    run_in(dir, "npm", &["ci", "--no-audit", "--no-fund"])?;
    if let Some(lock) = lock {
        std::fs::write(dir.join("node_modules/.installed-lock.json"), lock)
            .map_err(|e| format!("writing the npm stamp: {e}"))?;
    }
    Ok(())
}
