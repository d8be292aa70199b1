//! Benchmarks against other builds and other libraries, each in one command and one run.
//!
//! `cargo xtask bench-anchors`: the arm's recursive dynamics beside Pinocchio's and MuJoCo's,
//! on the same machine in the same run.
//!
//! 1. Installs Pinocchio (`pin`) and MuJoCo (`mujoco`) at pinned versions from the Python
//!    package registry into `target/bench-anchors/venv`, with Eigen's headers (`cmeel-eigen`),
//!    which Pinocchio's headers need. Both wheels ship their C/C++ headers and compiled
//!    libraries, so both are timed from compiled code (no Python call overhead to subtract).
//! 2. Compiles `crates/xtask/bench/*.{cpp,c}` against them (again only when the source
//!    changed): the planar n-link arm of the project's criterion benchmark, built in each.
//! 3. Checks that each agrees with the project's inverse dynamics (`power-assist
//!    inverse-dynamics`) at the benchmark's state, and that their forward dynamics return its θ̈.
//! 4. Runs the project's criterion benchmarks `arm_forward_dynamics` and `arm_inverse_dynamics`,
//!    times `aba`/`rnea` and `mj_forward`/`mj_inverse`, and prints the table and the ratios
//!    (also written to `target/bench-anchors/latest.md`).
//!
//! Not part of `cargo xtask test`: the first run installs about 600 MB and compiles Pinocchio's
//! headers for two minutes.
//!
//! `cargo xtask bench-wasm`: the 1-DOF closed loop in the page's own wasm build (node, V8)
//! against the native criterion benchmark, one after the other, and their ratio.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::install::version_of;
use crate::{root, run};

/// The pinned anchors: Pinocchio, MuJoCo, and the Eigen headers Pinocchio's headers include.
const PACKAGES: [&str; 3] = ["pin==4.1.0", "mujoco==4.1.0", "cmeel-eigen==3.4.1"];

/// Pinocchio's compile definitions, as its CMake package exports them (its joint variant has
/// more alternatives than Boost's default limits), and the use of its compiled instantiations.
const PINOCCHIO_DEFINES: [&str; 5] = [
    "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
    "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
    "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
    "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
    "-DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION",
];

/// The benchmark's arm (crates/power-assist/benches/arm.rs): n copies of the 2-link arm's
/// second link (0.3 m, 1 kg, centre of mass at 0.15 m, 0.0075 kg m²) under 9.81 m/s².
const LINK: [f64; 4] = [0.3, 1.0, 0.15, 0.0075];
const GRAVITY: f64 = 9.81;
/// The benchmark's state (the first n entries): θ, θ̇, and the θ̈ of the inverse-dynamics check.
const Q: [f64; 6] = [0.3, -0.7, 0.4, 0.2, -0.1, 0.5];
const QD: [f64; 6] = [0.5, 0.1, -0.3, 0.2, 0.4, -0.2];
const QDD: [f64; 6] = [1.0, 0.5, 0.2, 0.1, 0.05, 0.02];
/// Agreement required of the anchors, relative to the largest torque: each computes the same
/// exact dynamics, so they differ only by the rounding of a few dozen operations.
const AGREEMENT: f64 = 1e-12;

/// One size's timings (ns per call) and agreement.
struct Row {
    n: usize,
    ours: [f64; 2],
    pinocchio: [f64; 2],
    mujoco: [f64; 2],
    worst_difference: f64,
}

/// The command's entry point.
pub fn bench_anchors(args: &[String]) -> Result<(), String> {
    if !args.is_empty() {
        return Err(format!("bench-anchors takes no arguments, got {args:?}"));
    }
    let dir = root().join("target/bench-anchors");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let site = install(&dir)?;
    let (pinocchio, mujoco) = compile(&dir, &site)?;
    run("cargo", &["build", "--release", "-p", "power-assist-cli"])?;
    criterion("arm", "arm_(forward|inverse)_dynamics/")?;
    let mut rows = Vec::new();
    for n in 1..=6 {
        rows.push(measure(&dir, n, &pinocchio, &mujoco)?);
    }
    let table = report(&rows);
    println!("{table}");
    let out = dir.join("latest.md");
    std::fs::write(&out, &table).map_err(|e| format!("{}: {e}", out.display()))?;
    eprintln!("written to {}", out.display());
    Ok(())
}

/// The virtual environment with the pinned packages (pip does nothing when they are there);
/// returns its site-packages folder.
fn install(dir: &Path) -> Result<PathBuf, String> {
    if version_of("g++").is_none() || version_of("gcc").is_none() {
        run("apt-get", &["install", "-y", "g++"])?;
    }
    let venv = dir.join("venv");
    let python = venv.join("bin/python");
    if !python.exists() {
        run("python3", &["-m", "venv", &venv.to_string_lossy()])?;
    }
    let py = python.to_string_lossy().into_owned();
    let mut pip = vec!["-m", "pip", "install", "--disable-pip-version-check", "-q"];
    pip.extend_from_slice(&PACKAGES);
    run(&py, &pip)?;
    let site = output(
        &py,
        &[
            "-c",
            "import sysconfig; print(sysconfig.get_paths()['purelib'])",
        ],
    )?;
    Ok(PathBuf::from(site.trim()))
}

/// Compiles both anchor programs unless their binaries are newer than their sources and the
/// libraries they link.
fn compile(dir: &Path, site: &Path) -> Result<(PathBuf, PathBuf), String> {
    let sources = root().join("crates/xtask/bench");
    let prefix = site.join("cmeel.prefix");
    let mj = site.join("mujoco");
    let libmujoco = std::fs::read_dir(&mj)
        .map_err(|e| format!("{}: {e}", mj.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| {
            p.file_name()
                .is_some_and(|f| f.to_string_lossy().starts_with("libmujoco.so"))
        })
        .ok_or("the mujoco wheel ships no libmujoco.so")?;
    let s = |p: &Path| p.to_string_lossy().into_owned();
    let pin_src = sources.join("pinocchio_bench.cpp");
    let pin_bin = dir.join("pinocchio_bench");
    if stale(
        &pin_bin,
        &[&pin_src, &prefix.join("lib/libpinocchio_default.so")],
    ) {
        let mut args: Vec<String> = ["-O3", "-DNDEBUG", "-std=c++17"]
            .iter()
            .chain(PINOCCHIO_DEFINES.iter())
            .map(|a| a.to_string())
            .collect();
        args.extend([
            format!("-I{}", s(&prefix.join("include"))),
            format!("-I{}", s(&prefix.join("include/eigen3"))),
            s(&pin_src),
            "-o".into(),
            s(&pin_bin),
            format!("-L{}", s(&prefix.join("lib"))),
            "-lpinocchio_default".into(),
            format!("-Wl,-rpath,{}", s(&prefix.join("lib"))),
        ]);
        eprintln!("compiling Pinocchio's anchor (about two minutes)");
        run("g++", &args.iter().map(String::as_str).collect::<Vec<_>>())?;
    }
    let mj_src = sources.join("mujoco_bench.c");
    let mj_bin = dir.join("mujoco_bench");
    if stale(&mj_bin, &[&mj_src, &libmujoco]) {
        let args = [
            "-O2".into(),
            format!("-I{}", s(&mj.join("include"))),
            s(&mj_src),
            "-o".into(),
            s(&mj_bin),
            s(&libmujoco),
            format!("-Wl,-rpath,{}", s(&mj)),
        ];
        run("gcc", &args.iter().map(String::as_str).collect::<Vec<_>>())?;
    }
    Ok((pin_bin, mj_bin))
}

/// Whether `binary` is missing or older than any of `inputs` (its source, the library it links:
/// a new pinned version of a package rebuilds it).
fn stale(binary: &Path, inputs: &[&Path]) -> bool {
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let Some(b) = modified(binary) else {
        return true;
    };
    inputs.iter().any(|i| modified(i).is_none_or(|m| m > b))
}

/// Runs the model crate's criterion bench `bench` on the benchmarks matching `filter`, with a
/// 1 s warm-up and 3 s of measurement each (criterion writes its estimates to
/// `target/criterion/`).
fn criterion(bench: &str, filter: &str) -> Result<(), String> {
    run(
        "cargo",
        &[
            "bench",
            "-p",
            "power-assist",
            "--bench",
            bench,
            "--",
            "--warm-up-time",
            "1",
            "--measurement-time",
            "3",
            filter,
        ],
    )
}

/// Runs a program and returns its standard output; fails on a non-zero exit.
fn output(program: &str, args: &[&str]) -> Result<String, String> {
    let out = Command::new(program)
        .args(args)
        .current_dir(root())
        .output()
        .map_err(|e| format!("cannot start {program}: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{program} {} failed ({}): {}",
            args.join(" "),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

fn list(xs: &[f64]) -> String {
    xs.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
}

/// The numbers after `key` in a line `key x1 x2 …` of an anchor's output.
fn numbers(text: &str, key: &str) -> Result<Vec<f64>, String> {
    let line = text
        .lines()
        .find(|l| l.split_whitespace().next() == Some(key))
        .ok_or_else(|| format!("no '{key}' line in:\n{text}"))?;
    line.split_whitespace()
        .skip(1)
        .map(|x| x.parse().map_err(|e| format!("'{key}': {x}: {e}")))
        .collect()
}

/// The numbers of a JSON array field `"key":[…]` (the CLI's flat output).
fn json_array(text: &str, key: &str) -> Result<Vec<f64>, String> {
    let start = text
        .find(&format!("\"{key}\":["))
        .ok_or_else(|| format!("no {key} in {text}"))?
        + key.len()
        + 4;
    let end = start + text[start..].find(']').ok_or("unterminated array")?;
    text[start..end]
        .split(',')
        .map(|x| x.trim().parse().map_err(|e| format!("{key}: {x}: {e}")))
        .collect()
}

/// Criterion's mean time per call (ns) of one benchmark of this run.
fn criterion_mean_ns(group: &str, id: &str) -> Result<f64, String> {
    criterion_ns(group, id, "mean")
}

/// Criterion's `statistic` ("mean", "median") of one benchmark's time per call (ns), this run.
fn criterion_ns(group: &str, id: &str, statistic: &str) -> Result<f64, String> {
    let path = root().join(format!("target/criterion/{group}/{id}/new/estimates.json"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let key = format!("\"{statistic}\"");
    let stat = &text[text.find(&key).ok_or_else(|| format!("no {statistic}"))?..];
    let at = stat
        .find("\"point_estimate\":")
        .ok_or("no point_estimate")?
        + 17;
    let end = at + stat[at..].find([',', '}']).ok_or("bad estimates.json")?;
    stat[at..end]
        .trim()
        .parse()
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// The project's inverse dynamics at the benchmark's state, from `power-assist
/// inverse-dynamics` on the benchmark's arm of `n` links (written to `dir`).
fn project_torques(dir: &Path, n: usize) -> Result<Vec<f64>, String> {
    let [l, m, c, i] = LINK;
    let link = format!(
        "{{\"length_m\":{l},\"mass_kg\":{m},\"com_m\":{c},\"inertia_kg_m2\":{i},\"viscous_nm_s_per_rad\":0,\"coulomb_nm\":0}}"
    );
    let arm = format!(
        "{{\"gravity_m_s2\":{GRAVITY},\"links\":[{}]}}",
        vec![link; n].join(",")
    );
    let arm_path = dir.join(format!("arm-{n}.json"));
    std::fs::write(&arm_path, arm).map_err(|e| format!("{}: {e}", arm_path.display()))?;
    let cli = root().join("target/release/power-assist");
    let ours = output(
        &cli.to_string_lossy(),
        &[
            "inverse-dynamics",
            "--arm",
            &arm_path.to_string_lossy(),
            "--q",
            &list(&Q[..n]),
            "--qd",
            &list(&QD[..n]),
            "--qdd",
            &list(&QDD[..n]),
        ],
    )?;
    json_array(&ours, "tau")
}

/// The largest difference, relative to `scale`, between an anchor's numbers and the project's;
/// an error past [`AGREEMENT`] or when the anchor gave a different count.
fn difference(what: &str, got: &[f64], want: &[f64], scale: f64) -> Result<f64, String> {
    if got.len() != want.len() {
        return Err(format!(
            "{what} gave {} numbers for {} joints",
            got.len(),
            want.len()
        ));
    }
    let mut worst = 0.0f64;
    for (g, w) in got.iter().zip(want) {
        let d = (g - w).abs() / scale;
        if d.is_nan() || d > AGREEMENT {
            return Err(format!(
                "{what} gives {g}, the project {w} (relative {d:e} > {AGREEMENT:e})"
            ));
        }
        worst = worst.max(d);
    }
    Ok(worst)
}

/// One size: the agreement checks and the timings.
fn measure(dir: &Path, n: usize, pinocchio: &Path, mujoco: &Path) -> Result<Row, String> {
    let tau = project_torques(dir, n)?;
    let mut args: Vec<String> = vec![n.to_string()];
    args.extend(LINK.iter().map(f64::to_string));
    args.push(GRAVITY.to_string());
    for v in [&Q[..n], &QD[..n], &QDD[..n], &tau[..]] {
        args.extend(v.iter().map(f64::to_string));
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let pin = output(&pinocchio.to_string_lossy(), &args)?;
    let mj = output(&mujoco.to_string_lossy(), &args)?;
    let scale = tau.iter().fold(1.0f64, |a, t| a.max(t.abs()));
    let accel_scale = QDD[..n].iter().fold(1.0f64, |a, t| a.max(t.abs()));
    let at = |e: String| format!("n = {n}: {e}");
    let worst = [
        difference("Pinocchio rnea", &numbers(&pin, "rnea")?, &tau, scale),
        difference("MuJoCo mj_inverse", &numbers(&mj, "inverse")?, &tau, scale),
        difference(
            "Pinocchio aba",
            &numbers(&pin, "aba")?,
            &QDD[..n],
            accel_scale,
        ),
        difference(
            "MuJoCo mj_forward",
            &numbers(&mj, "forward")?,
            &QDD[..n],
            accel_scale,
        ),
    ]
    .into_iter()
    .try_fold(0.0f64, |w, d| d.map(|d| w.max(d)))
    .map_err(at)?;
    let first = |t: &str, k: &str| numbers(t, k).map(|v| v[0]);
    Ok(Row {
        n,
        ours: [
            criterion_mean_ns("arm_forward_dynamics", &n.to_string())?,
            criterion_mean_ns("arm_inverse_dynamics", &n.to_string())?,
        ],
        pinocchio: [first(&pin, "ns_aba")?, first(&pin, "ns_rnea")?],
        mujoco: [first(&mj, "ns_forward")?, first(&mj, "ns_inverse")?],
        worst_difference: worst,
    })
}

/// The table, as Markdown.
fn report(rows: &[Row]) -> String {
    let date = output("date", &["-u", "+%F"]).unwrap_or_default();
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let mut t = format!(
        "bench-anchors, {}, {cpu}, {cores} cores (ns per call; the project: criterion's mean; Pinocchio {}, MuJoCo {}: best of 7 rounds of 200,000 calls, from C++/C)\n\n",
        date.trim(),
        PACKAGES[0].trim_start_matches("pin=="),
        PACKAGES[1].trim_start_matches("mujoco=="),
    );
    t += "| n | forward: project | Pinocchio `aba` | MuJoCo `mj_forward` | inverse: project | Pinocchio `rnea` | MuJoCo `mj_inverse` | worst difference |\n";
    t += "|---|---|---|---|---|---|---|---|\n";
    for r in rows {
        let cell = |x: f64, ours: f64| format!("{x:.0} ({:.1}×)", x / ours);
        t += &format!(
            "| {} | {:.0} | {} | {} | {:.0} | {} | {} | {:.1e} |\n",
            r.n,
            r.ours[0],
            cell(r.pinocchio[0], r.ours[0]),
            cell(r.mujoco[0], r.ours[0]),
            r.ours[1],
            cell(r.pinocchio[1], r.ours[1]),
            cell(r.mujoco[1], r.ours[1]),
            r.worst_difference
        );
    }
    t += "\n(×: the anchor's time over the project's; above 1 the project is faster.)\n";
    t
}

/// The goal of issue 12: the page's wasm within this factor of native.
const WASM_GOAL: f64 = 1.2;

/// `cargo xtask bench-wasm`: builds the page's wasm, then five times in turn runs the native
/// criterion benchmark `closed_loop/fig7d_one_simulated_second` (its median over its samples)
/// and the same work in the wasm under node (`bench/wasm_loop.mjs`: the median of 5 rounds of
/// 20 simulated seconds). The result is the best of the 5 native medians against the best of
/// the 5 wasm medians, as issue 12 asks ("best of 5"): this machine's speed drifts by tens of
/// per cent within a minute, and a run is only ever slowed by the others.
pub fn bench_wasm(args: &[String]) -> Result<(), String> {
    if !args.is_empty() {
        return Err(format!("bench-wasm takes no arguments, got {args:?}"));
    }
    crate::install::web_tools()?;
    // Lab.benchmark is a test hook: the shipped page does not carry it.
    crate::build_web_with(true)?;
    let script = root().join("crates/xtask/bench/wasm_loop.mjs");
    let pkg = root().join("web/pkg");
    let mut pairs = Vec::new();
    for _ in 0..5 {
        criterion("closed_loop", "closed_loop/fig7d_one_simulated_second")?;
        let native = criterion_ns("closed_loop", "fig7d_one_simulated_second", "median")? / 1e6;
        let out = output("node", &[&script.to_string_lossy(), &pkg.to_string_lossy()])?;
        pairs.push((native, numbers(&out, "wasm_ms_per_simulated_s")?[0]));
    }
    let best = |pick: fn(&(f64, f64)) -> f64| pairs.iter().map(pick).fold(f64::INFINITY, f64::min);
    let (native, wasm) = (best(|p| p.0), best(|p| p.1));
    let node = output("node", &["--version"]).unwrap_or_default();
    println!(
        "bench-wasm: the Fig. 7(d) loop, ms per simulated second (medians: criterion's, and of 5 rounds in node {})",
        node.trim()
    );
    for (k, (native, wasm)) in pairs.iter().enumerate() {
        println!(
            "  turn {}: native {native:.3} ({:.0}× real time), wasm {wasm:.3} ({:.0}×), wasm / native {:.2}",
            k + 1,
            1e3 / native,
            1e3 / wasm,
            wasm / native
        );
    }
    println!(
        "  best of 5: native {native:.3}, wasm {wasm:.3}, wasm / native {:.2} (goal ≤ {WASM_GOAL})",
        wasm / native
    );
    Ok(())
}
