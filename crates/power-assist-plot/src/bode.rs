//! The frequency response's Bode plots, drawn once for the page's canvas and the CLI's SVG:
//! the felt admittance beside the rig's own and eq. (16)'s aim, and the loop gain with its
//! margins, each as magnitude over phase on a logarithmic frequency axis.

use plotters::coord::Shift;
use plotters::prelude::*;
use power_assist_i18n::{tr, trf};

use power_assist::frequency::{Bode, Margin, Response};
use power_assist::stability::LinearLoop;

use crate::{log_x_part, sig3, Chart, Series, Style};

/// The four charts: admittance magnitude and phase, loop gain magnitude and phase.
#[derive(Debug, Clone, PartialEq)]
pub struct BodePlot {
    /// The admittance's magnitude (felt, rig, ideal).
    pub admittance_magnitude: Chart,
    /// The admittance's phase.
    pub admittance_phase: Chart,
    /// The loop gain's magnitude, with the 0 dB line.
    pub loop_magnitude: Chart,
    /// The loop gain's phase, with the 0° line.
    pub loop_phase: Chart,
    /// One line for a reader (the margins, the α limit).
    pub summary: String,
}

/// (log₁₀ f, value) points of one response.
fn points(r: &Response, value: impl Fn(usize) -> f64) -> Vec<(f64, f64)> {
    r.frequency_hz
        .iter()
        .enumerate()
        .map(|(k, f)| (f.log10(), value(k)))
        .collect()
}

/// A horizontal line across a response's frequencies.
fn level(r: &Response, y: f64) -> Vec<(f64, f64)> {
    let ends = [r.frequency_hz.first(), r.frequency_hz.last()];
    ends.into_iter().flatten().map(|f| (f.log10(), y)).collect()
}

fn chart(title: String, y_label: String, series: Vec<Series>) -> Chart {
    Chart {
        title,
        x_label: tr("plot.bode-frequency-axis"),
        y_label,
        x_range: None,
        y_range: None,
        min_span: 10.0,
        series,
    }
}

/// A margin's text by `text(value, frequency)` ("6.2 dB at 1.31 Hz"), or `none` (an
/// unbounded margin reads ∞: "none" read as "no margin left").
fn margin_text(
    m: Option<Margin>,
    digits: usize,
    none: String,
    text: impl Fn(&str, &str) -> String,
) -> String {
    m.map_or(none, |m| {
        text(&format!("{:.digits$}", m.value), &sig3(m.frequency_hz))
    })
}

/// A response's magnitude and phase as two series of one label and style.
fn both(r: &Response, label: String, style: Style) -> (Series, Series) {
    (
        Series {
            label: label.clone(),
            points: points(r, |k| r.magnitude_db[k]),
            style,
        },
        Series {
            label,
            points: points(r, |k| r.phase_deg[k]),
            style,
        },
    )
}

/// A reference line across the frequencies of `r`, and the curves before it.
fn with_line(mut series: Vec<Series>, r: &Response, label: String) -> Vec<Series> {
    series.push(Series {
        label,
        points: level(r, 0.0),
        style: Style::Theory,
    });
    series
}

/// The margins as text: gain, hunting, phase and modulus margin.
fn margin_texts(b: &Bode) -> [String; 4] {
    let db = |value: &str, hz: &str| trf!("plot.bode-gm", [("value", &value), ("hz", &hz)]);
    [
        margin_text(b.gain_margin, 1, tr("plot.bode-none"), db),
        margin_text(b.hunting_margin, 1, tr("plot.bode-none"), db),
        margin_text(b.phase_margin, 1, tr("plot.bode-pm-none"), |value, hz| {
            trf!("plot.bode-pm", [("value", &value), ("hz", &hz)])
        }),
        margin_text(b.modulus_margin, 3, tr("plot.bode-none"), |value, hz| {
            trf!("plot.bode-mm", [("value", &value), ("hz", &hz)])
        }),
    ]
}

/// The loop gain's magnitude range: 10 dB over 0 dB or the curve, whichever is higher. The
/// margin is the gap between the curve's peak and the 0 dB line, which a fitted range put on
/// the chart's top edge.
fn headroom(r: &Response) -> (f64, f64) {
    let lo = r.magnitude_db.iter().copied().fold(0.0_f64, f64::min);
    let hi = r.magnitude_db.iter().copied().fold(0.0_f64, f64::max);
    (lo.max(-80.0) - 5.0, hi + 10.0)
}

/// The one line for a reader: the margins (the hunting margin only where it is not the gain
/// margin) and the α limit.
fn summary(b: &Bode, [gm, hm, pm, mm]: [&str; 4], limit: &str) -> String {
    if b.hunting_margin == b.gain_margin {
        trf!(
            "plot.bode-summary-one",
            [("gm", &gm), ("pm", &pm), ("mm", &mm), ("limit", &limit)]
        )
    } else {
        trf!(
            "plot.bode-summary",
            [
                ("gm", &gm),
                ("hm", &hm),
                ("pm", &pm),
                ("mm", &mm),
                ("limit", &limit)
            ]
        )
    }
}

/// The Bode plots of `b`, the responses of `l`; `alpha_limit` is the stability lab's.
pub fn bode_plot(l: &LinearLoop, b: &Bode, alpha_limit: Option<f64>) -> BodePlot {
    let a = &b.admittance;
    let curves = [
        Some((a, tr("plot.bode-felt"), Style::Recorded(0))),
        Some((&b.rig, tr("plot.bode-rig"), Style::Theory)),
        b.ideal
            .as_ref()
            .map(|r| (r, tr("plot.bode-ideal"), Style::Truth(2))),
    ];
    let (magnitude, phase): (Vec<Series>, Vec<Series>) = curves
        .into_iter()
        .flatten()
        .map(|(r, label, style)| both(r, label, style))
        .unzip();
    let (loop_m, loop_p): (Vec<Series>, Vec<Series>) = b
        .loop_gain
        .iter()
        .map(|r| both(r, tr("plot.bode-loop"), Style::Recorded(1)))
        .unzip();
    let [gm, hm, pm, mm] = margin_texts(b);
    let (alpha, beta) = (format!("{:.2}", l.alpha), format!("{:.2}", l.beta));
    let limit = alpha_limit.map_or_else(
        || tr("plot.bode-no-limit"),
        |x| trf!("plot.bode-limit", [("alpha", &format!("{x:.3}"))]),
    );
    BodePlot {
        admittance_magnitude: chart(
            trf!(
                "plot.bode-admittance-title",
                [("alpha", &alpha), ("beta", &beta)]
            ),
            tr("plot.bode-admittance-axis"),
            magnitude,
        ),
        admittance_phase: chart(
            tr("plot.bode-admittance-phase-title"),
            tr("plot.bode-phase-axis"),
            phase,
        ),
        loop_magnitude: Chart {
            y_range: b.loop_gain.as_ref().map(headroom),
            ..chart(
                trf!("plot.bode-loop-title", [("gm", &gm)]),
                tr("plot.bode-gain-axis"),
                with_line(loop_m, a, tr("plot.bode-unity")),
            )
        },
        loop_phase: chart(
            trf!("plot.bode-loop-phase-title", [("pm", &pm)]),
            tr("plot.bode-phase-axis"),
            with_line(loop_p, a, tr("plot.bode-zero-phase")),
        ),
        summary: summary(b, [&gm, &hm, &pm, &mm], &limit),
    }
}

/// Draws the four charts: the admittance on the left, the loop gain on the right, magnitude
/// over phase.
pub fn draw_bode<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &BodePlot,
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let cells = area.split_evenly((2, 2));
    log_x_part(&cells[0], &p.admittance_magnitude, font_px)?;
    log_x_part(&cells[1], &p.loop_magnitude, font_px)?;
    log_x_part(&cells[2], &p.admittance_phase, font_px)?;
    log_x_part(&cells[3], &p.loop_phase, font_px)?;
    area.present()
}

/// Draws one pair, magnitude over phase (the page's two canvases each take a pair).
pub fn draw_pair<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (magnitude, phase): (&Chart, &Chart),
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 / 2);
    log_x_part(&top, magnitude, font_px)?;
    log_x_part(&bottom, phase, font_px)?;
    area.present()
}
