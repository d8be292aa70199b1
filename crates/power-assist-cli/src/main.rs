//! `power-assist`: the native front end of Power Assist Lab.
//!
//! - `power-assist reproduce [--json | --markdown] [--svg DIR]`: the paper-versus-model table of Sec. 4,
//!   and SVG figures in the manner of Figs. 7, 8 and 9.
//! - `power-assist simulate [flags]`: one configuration, CSV on standard output.
//! - `power-assist stability [flags] [--json]`: the linearised loop's modes, α limit and
//!   ringing α; `power-assist stability-map [--nonlinear] [--json|--svg FILE]`: the α-β map;
//!   `power-assist bode [flags] [--json|--svg FILE]`: its frequency responses and margins.
//! - `power-assist estimators --scenario NAME [--json]`: the estimator arena's table;
//!   `power-assist identify [--excitation multisine|chirp] [--json]`: identification.
//! - `power-assist inverse-dynamics --arm ARM.json --q … --qd … --qdd …`: the n-link arm's
//!   rigid-body terms of eq. (6) as JSON, to check against another library.
//!
//! Bad flags print one line naming the flag and its valid range, exit with code 2, and write
//! nothing else.

mod bode;
mod estimators;
mod figures;
mod inverse_dynamics;
mod simulate;
mod stability;

use std::process::ExitCode;

use power_assist::error::echo;
use power_assist::report::{self, Row};

const USAGE: &str = "usage: power-assist reproduce [--json | --markdown] [--svg DIR] | simulate [--help] | stability [--help] | stability-map [--help] | bode [--help] | estimators [--help] | identify [--help] | inverse-dynamics";

fn main() -> ExitCode {
    let args = match arguments() {
        Ok(a) => a,
        Err(msg) => return fail(&msg, 2),
    };
    let result = match args.first().map(String::as_str) {
        Some("reproduce") => reproduce(&args[1..]),
        Some("simulate") => simulate::main(&args[1..]),
        Some("inverse-dynamics") => inverse_dynamics::main(&args[1..]),
        Some("stability") => stability::stability(&args[1..]),
        Some("stability-map") => stability::stability_map(&args[1..]),
        Some("bode") => bode::main(&args[1..]),
        Some("estimators") => estimators::estimators(&args[1..]),
        Some("identify") => estimators::identify(&args[1..]),
        Some("--help" | "-h" | "help") => Ok(format!("{USAGE}\n")),
        Some(other) => Err(format!("unknown command '{}'; {USAGE}", echo(other))),
        None => Err(USAGE.to_string()),
    };
    match result {
        Ok(text) => write_stdout(&text),
        Err(msg) => fail(&flag_names(msg), 2),
    }
}

/// A refusal from the model names a parameter as the model does (`differentiator_rolloff_hz
/// must be …`); the CLI names it by its flag (`--differentiator-rolloff-hz must be …`).
fn flag_names(msg: String) -> String {
    for (flag, spec) in simulate::NUMBER_FLAGS
        .iter()
        .chain(stability::NUMBER_FLAGS.iter())
    {
        if let Some(rest) = msg.strip_prefix(spec.name) {
            if rest.starts_with([' ', ':']) {
                return format!("{flag}{rest}");
            }
        }
    }
    msg
}

/// The arguments as UTF-8 text; a non-UTF-8 argument is refused by its position.
fn arguments() -> Result<Vec<String>, String> {
    std::env::args_os()
        .skip(1)
        .enumerate()
        .map(|(i, a)| {
            a.into_string().map_err(|a| {
                format!(
                    "argument {} is not valid UTF-8: '{}'",
                    i + 1,
                    echo(&a.to_string_lossy())
                )
            })
        })
        .collect()
}

/// Writes the whole output. A closed pipe (`| head`) ends quietly; any other write error
/// (a full disk) is an error: exit 1 with a message.
fn write_stdout(text: &str) -> ExitCode {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => fail(&format!("cannot write the output: {e}"), 1),
    }
}

fn fail(msg: &str, code: u8) -> ExitCode {
    use std::io::Write;
    // Standard error may be closed too: there is nowhere left to say so.
    let _ = writeln!(std::io::stderr(), "power-assist: {msg}");
    ExitCode::from(code)
}

fn reproduce(args: &[String]) -> Result<String, String> {
    let mut json = false;
    let mut markdown = false;
    let mut svg_dir = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--json" => json = true,
            "--markdown" => markdown = true,
            "--svg" => {
                svg_dir = Some(
                    it.next()
                        .ok_or("--svg needs a directory (a path to write fig7.svg, fig8.svg, fig9.svg into)")?
                        .clone(),
                )
            }
            other => return Err(format!("reproduce: unknown flag '{}'; valid: --json, --markdown, --svg DIR", echo(other))),
        }
    }
    if json && markdown {
        return Err("reproduce: --json and --markdown: choose one".into());
    }
    let rep = report::reproduce().map_err(|e| e.to_string())?;
    if let Some(dir) = &svg_dir {
        figures::write_svgs(&rep, std::path::Path::new(dir))?;
    }
    Ok(if json {
        to_json(&rep)
    } else if markdown {
        to_markdown(&rep.rows)
    } else {
        to_table(&rep)
    })
}

fn num(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.6}"),
        _ => "null".to_string(),
    }
}

fn json_str(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// `{"rows":[{"id":…,"quantity":…,"unit":…,"role":"input"|"output","paper":…,"paper_min":…,
/// "paper_max":…,"model":…,"model_min":…,"model_max":…,"theory":…,"note":…}],
/// "alpha_bands":[{"id":…,"what":…,"bands":[{"regime":…,"from_alpha":…,"to_alpha":…,
/// "frequency_hz":…}]}],"ringing_sensitivity":[{"swing_rad_s":…,"reversals":…,"alpha":…}]}`.
fn to_json(rep: &report::Reproduction) -> String {
    let items: Vec<String> = rep.rows.iter().map(row_json).collect();
    let sweeps: Vec<String> = rep.alpha_bands.iter().map(sweep_json).collect();
    let sensitivity: Vec<String> = rep
        .ringing_sensitivity
        .iter()
        .map(|e| {
            format!(
                "{{\"swing_rad_s\":{},\"reversals\":{},\"alpha\":{}}}",
                num(Some(e.swing_rad_s)),
                e.reversals,
                num(e.alpha)
            )
        })
        .collect();
    format!(
        "{{\"rows\":[{}],\"alpha_bands\":[{}],\"ringing_sensitivity\":[{}]}}\n",
        items.join(","),
        sweeps.join(","),
        sensitivity.join(",")
    )
}

/// One report row as a JSON object.
fn row_json(r: &report::Row) -> String {
    let range = |i: usize| r.paper_range.map(|p| if i == 0 { p.0 } else { p.1 });
    format!(
        "{{\"id\":{},\"quantity\":{},\"unit\":{},\"role\":{},\"paper\":{},\"paper_min\":{},\"paper_max\":{},\"model\":{},\"model_min\":{},\"model_max\":{},\"theory\":{},\"note\":{}}}",
        json_str(&r.id),
        json_str(&r.quantity),
        json_str(r.unit),
        json_str(r.role.name()),
        num(r.paper),
        num(range(0)),
        num(range(1)),
        num(r.model),
        num(r.model_min),
        num(r.model_max),
        num(r.theory),
        json_str(r.note)
    )
}

/// One α sweep's bands as a JSON object.
fn sweep_json(s: &report::AlphaBands) -> String {
    let bands: Vec<String> = s
        .bands
        .iter()
        .map(|b| {
            format!(
                "{{\"regime\":{},\"from_alpha\":{},\"to_alpha\":{},\"frequency_hz\":{}}}",
                json_str(b.regime.name()),
                num(Some(b.from_alpha)),
                num(Some(b.to_alpha)),
                num(b.frequency_hz)
            )
        })
        .collect();
    format!(
        "{{\"id\":{},\"what\":{},\"bands\":[{}]}}",
        json_str(s.id),
        json_str(s.what),
        bands.join(",")
    )
}

fn cell(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.3}"))
}

fn paper_cell(r: &Row) -> String {
    match r.paper_range {
        Some((lo, hi)) => format!("{lo}-{hi}"),
        None => cell(r.paper),
    }
}

fn band_cell(r: &Row) -> String {
    match (r.model_min, r.model_max) {
        (Some(lo), Some(hi)) if hi > lo => format!("{lo:.3}..{hi:.3}"),
        _ => "-".to_string(),
    }
}

/// The deviation column: "input" for a calibration input, else the relative deviation.
fn deviation_cell(r: &Row) -> String {
    match r.role {
        power_assist::experiments::Role::Input => "input".to_string(),
        _ => r
            .relative_deviation()
            .map_or_else(|| "-".to_string(), |d| format!("{:+.1}%", 100.0 * d)),
    }
}

/// docs/reproduction.md's table: `| experiment | quantity | role | paper | model | band | theory | unit |
/// deviation |`, one row per report row.
fn to_markdown(rows: &[Row]) -> String {
    let mut out = String::from(
        "| experiment | quantity | role | paper | model | band | theory | unit | deviation |\n|---|---|---|---:|---:|---:|---:|---|---:|\n",
    );
    for r in rows {
        out.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.id,
            r.quantity,
            r.role.name(),
            paper_cell(r),
            cell(r.model),
            band_cell(r),
            cell(r.theory),
            r.unit,
            deviation_cell(r)
        ));
    }
    out
}

/// One α sweep's bands as a line of the table's tail.
fn sweep_line(s: &report::AlphaBands) -> String {
    let bands: Vec<String> = s
        .bands
        .iter()
        .map(|b| {
            let f = b
                .frequency_hz
                .map_or(String::new(), |f| format!(" {f:.2} Hz"));
            format!(
                "{} {:.3}..{:.3}{f}",
                b.regime.name(),
                b.from_alpha,
                b.to_alpha
            )
        })
        .collect();
    format!("  {} ({}): {}\n", s.id, s.what, bands.join("; "))
}

fn to_table(rep: &report::Reproduction) -> String {
    let rows = &rep.rows;
    let line =
        |id: &str, q: &str, role: &str, p: &str, m: &str, band: &str, t: &str, u: &str, d: &str| {
            format!("{id:<62} {role:<6} {p:>10} {m:>9} {band:>16} {t:>9} {u:<8} {d:>9}  {q}\n")
        };
    let mut out = line(
        "experiment",
        "quantity",
        "role",
        "paper",
        "model",
        "band",
        "theory",
        "unit",
        "deviation",
    );
    for r in rows {
        let dev = deviation_cell(r);
        out.push_str(&line(
            &r.id,
            &r.quantity,
            r.role.name(),
            &paper_cell(r),
            &cell(r.model),
            &band_cell(r),
            &cell(r.theory),
            r.unit,
            &dev,
        ));
    }
    out.push_str("\nalpha bands (regime: first..last alpha, frequency at the first):\n");
    for s in &rep.alpha_bands {
        out.push_str(&sweep_line(s));
    }
    out.push_str("\nringing onset by criterion (step, beta = 0): ");
    let crit: Vec<String> = rep
        .ringing_sensitivity
        .iter()
        .map(|e| {
            format!(
                "{} x > {} rad/s: {}",
                e.reversals,
                e.swing_rad_s,
                cell(e.alpha)
            )
        })
        .collect();
    out.push_str(&crit.join(", "));
    out.push('\n');
    let notes: Vec<&Row> = rows.iter().filter(|r| !r.note.is_empty()).collect();
    if !notes.is_empty() {
        out.push_str("\nnotes:\n");
        for r in notes {
            out.push_str(&format!("  {}: {}\n", r.id, r.note));
        }
    }
    out
}
