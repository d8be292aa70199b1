//! `power-assist`: the native front end of Power Assist Lab.
//!
//! - `power-assist reproduce [--json] [--svg DIR]`: the paper-versus-model table of Sec. 4,
//!   and SVG figures in the manner of Figs. 7, 8 and 9.
//! - `power-assist simulate [flags]`: one configuration, CSV on standard output.
//! - `power-assist inverse-dynamics --arm ARM.json --q … --qd … --qdd …`: the n-link arm's
//!   rigid-body terms of eq. (6) as JSON, to check against another library.
//!
//! Bad flags print one line naming the flag and its valid range, exit with code 2, and write
//! nothing else.

mod figures;
mod inverse_dynamics;
mod simulate;

use std::process::ExitCode;

use power_assist::report::{self, Row};

const USAGE: &str =
    "usage: power-assist reproduce [--json] [--svg DIR] | power-assist simulate [--help]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("reproduce") => reproduce(&args[1..]),
        Some("simulate") => simulate::main(&args[1..]),
        Some("inverse-dynamics") => inverse_dynamics::main(&args[1..]),
        Some("--help" | "-h" | "help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command '{other}'; {USAGE}")),
        None => Err(USAGE.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("power-assist: {msg}");
            ExitCode::from(2)
        }
    }
}

fn reproduce(args: &[String]) -> Result<(), String> {
    let mut json = false;
    let mut svg_dir = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--json" => json = true,
            "--svg" => {
                svg_dir = Some(
                    it.next()
                        .ok_or("--svg needs a directory (a path to write fig7.svg, fig8.svg, fig9.svg into)")?
                        .clone(),
                )
            }
            other => return Err(format!("reproduce: unknown flag '{other}'; valid: --json, --svg DIR")),
        }
    }
    let rep = report::reproduce().map_err(|e| e.to_string())?;
    if let Some(dir) = &svg_dir {
        figures::write_svgs(&rep, std::path::Path::new(dir))?;
    }
    let out = if json {
        to_json(&rep.rows)
    } else {
        to_table(&rep.rows)
    };
    print!("{out}");
    Ok(())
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

/// `{"rows":[{"id":…,"quantity":…,"unit":…,"paper":…,"model":…,"theory":…,"note":…}]}`.
fn to_json(rows: &[Row]) -> String {
    let items: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "{{\"id\":{},\"quantity\":{},\"unit\":{},\"paper\":{},\"model\":{},\"theory\":{},\"note\":{}}}",
                json_str(&r.id),
                json_str(&r.quantity),
                json_str(r.unit),
                num(r.paper),
                num(r.model),
                num(r.theory),
                json_str(r.note)
            )
        })
        .collect();
    format!("{{\"rows\":[{}]}}\n", items.join(","))
}

fn cell(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.3}"))
}

fn to_table(rows: &[Row]) -> String {
    let mut out = format!(
        "{:<36} {:<52} {:>9} {:>9} {:>9} {:<8} {:>9}\n",
        "experiment", "quantity", "paper", "model", "theory", "unit", "deviation"
    );
    for r in rows {
        let dev = r
            .relative_deviation()
            .map_or_else(|| "-".to_string(), |d| format!("{:+.1}%", 100.0 * d));
        out.push_str(&format!(
            "{:<36} {:<52} {:>9} {:>9} {:>9} {:<8} {:>9}\n",
            r.id,
            r.quantity,
            cell(r.paper),
            cell(r.model),
            cell(r.theory),
            r.unit,
            dev
        ));
    }
    let notes: Vec<&Row> = rows.iter().filter(|r| !r.note.is_empty()).collect();
    if !notes.is_empty() {
        out.push_str("\nnotes:\n");
        for r in notes {
            out.push_str(&format!("  {}: {}\n", r.id, r.note));
        }
    }
    out
}
