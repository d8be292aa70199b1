//! `power-assist bode`: the linearised loop's frequency responses (the felt admittance, the
//! rig's own, eq. (16)'s ideal one, and the loop gain) and its gain and phase margins.

use std::fmt::Write as _;

use power_assist::error::number;
use power_assist::frequency::{bode as responses, Bode, Margin, Response};
use power_assist::stability::alpha_limit;

use crate::stability::{linear_request, opt, write_svg, LinearRequest};

/// `power-assist bode [flags as for stability] [--json | --svg FILE]`.
pub fn main(args: &[String]) -> Result<String, String> {
    let (l, json, svg) = match linear_request(args, "bode")? {
        LinearRequest::Loop(l, json, svg) => (*l, json, svg),
        LinearRequest::Help(help) => return Ok(help),
    };
    let e = |e: power_assist::stability::StabilityError| e.to_string();
    let b = responses(&l).map_err(e)?;
    let limit = alpha_limit(&l).map_err(e)?.map(|c| c.alpha);
    if let Some(file) = svg {
        let plot = power_assist_plot::bode::bode_plot(&l, &b, limit);
        write_svg(&file, |area| {
            power_assist_plot::bode::draw_bode(area, &plot, 15)
                .map_err(|e| format!("drawing the Bode plots: {e}"))
        })?;
        return Ok(format!("wrote {file}\n"));
    }
    Ok(if json {
        bode_json(l.alpha, l.beta, &b, limit)
    } else {
        bode_text(l.alpha, l.beta, &b, limit)
    })
}

fn response_json(r: &Response) -> String {
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    format!(
        "{{\"frequency_hz\":[{}],\"magnitude_db\":[{}],\"phase_deg\":[{}]}}",
        list(&r.frequency_hz),
        list(&r.magnitude_db),
        list(&r.phase_deg)
    )
}

fn bode_json(alpha: f64, beta: f64, b: &Bode, limit: Option<f64>) -> String {
    format!(
        "{{\"alpha\":{alpha},\"beta\":{beta},\"admittance_unit\":\"dB re 1 rad/(s N m)\",\"admittance\":{},\"rig\":{},\"ideal\":{},\"loop\":{},\"gain_margin_db\":{},\"phase_crossover_hz\":{},\"hunting_margin_db\":{},\"hunting_frequency_hz\":{},\"phase_margin_deg\":{},\"gain_crossover_hz\":{},\"modulus_margin\":{},\"modulus_margin_hz\":{},\"peak_sensitivity_db\":{},\"alpha_limit\":{}}}\n",
        response_json(&b.admittance),
        response_json(&b.rig),
        b.ideal.as_ref().map_or("null".to_string(), response_json),
        b.loop_gain.as_ref().map_or("null".to_string(), response_json),
        opt(b.gain_margin.map(|m| m.value)),
        opt(b.gain_margin.map(|m| m.frequency_hz)),
        opt(b.hunting_margin.map(|m| m.value)),
        opt(b.hunting_margin.map(|m| m.frequency_hz)),
        opt(b.phase_margin.map(|m| m.value)),
        opt(b.phase_margin.map(|m| m.frequency_hz)),
        opt(b.modulus_margin.map(|m| m.value)),
        opt(b.modulus_margin.map(|m| m.frequency_hz)),
        opt(b
            .modulus_margin
            .filter(|m| m.value > 0.0)
            .map(|m| -20.0 * m.value.log10())),
        opt(limit),
    )
}

fn margin_text(name: &str, m: Option<Margin>, unit: &str, none: &str) -> String {
    match m {
        Some(m) => format!(
            "{name}: {:.2} {unit} at {:.3} Hz\n",
            m.value, m.frequency_hz
        ),
        None => format!("{name}: none ({none})\n"),
    }
}

fn bode_text(alpha: f64, beta: f64, b: &Bode, limit: Option<f64>) -> String {
    let mut out = format!(
        "Frequency response at α = {}, β = {} (the admittance θ̇/T_o in dB re 1 rad/(s·N·m))\n  frequency     felt            rig             ideal           loop gain L\n",
        number(alpha),
        number(beta)
    );
    let a = &b.admittance;
    for k in (0..a.frequency_hz.len()).step_by(10) {
        let pair = |r: &Response| format!("{:>6.1} dB {:>5.0}°", r.magnitude_db[k], r.phase_deg[k]);
        let _ = writeln!(
            out,
            "  {:>8.3} Hz  {}  {}  {}  {}",
            a.frequency_hz[k],
            pair(a),
            pair(&b.rig),
            b.ideal
                .as_ref()
                .map_or("      (none)    ".to_string(), pair),
            b.loop_gain
                .as_ref()
                .map_or("      (none)    ".to_string(), pair)
        );
    }
    out.push_str(&margin_text(
        "gain margin",
        b.gain_margin,
        "dB",
        "L is nowhere real and positive",
    ));
    out.push_str(&margin_text(
        "gain margin above 0 Hz (to hunting)",
        b.hunting_margin,
        "dB",
        "L is real and positive at no frequency above 0 Hz",
    ));
    out.push_str(&margin_text(
        "phase margin",
        b.phase_margin,
        "°",
        "|L| ≥ 1 nowhere above 0 Hz, apart from a stretch from 0 Hz, which is the gain margin's",
    ));
    match b.modulus_margin {
        Some(m) => {
            let _ = writeln!(
                out,
                "modulus margin: min |1 − L| = {:.3} at {:.3} Hz (the loop amplifies the rig's admittance by up to {:.1} dB)",
                m.value,
                m.frequency_hz,
                -20.0 * m.value.max(1e-300).log10()
            );
        }
        None => out.push_str("modulus margin: none (the law is off)\n"),
    }
    match limit {
        Some(a) => {
            let _ = writeln!(out, "α limit (stability): {a:.4}");
        }
        None => out.push_str("α limit (stability): none up to α = 2\n"),
    }
    out
}
