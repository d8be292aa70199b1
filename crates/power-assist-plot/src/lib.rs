//! Charts in the manner of the paper's Figs. 7-9: recorded curves as thick lines, the theory
//! as a fine line. Written once over any plotters [`DrawingBackend`], so the browser's canvas
//! and the native report's SVG draw the same figure from the same code.

use plotters::coord::Shift;
use plotters::prelude::*;

pub mod bode;
pub mod stability;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A recorded (simulated A/D) curve, in palette colour `n`.
    Recorded(usize),
    /// A true (not measured) signal, dashed-looking thin line in palette colour `n`.
    Truth(usize),
    /// The theory's fine black line, as in the paper's figures.
    Theory,
}

/// One curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// (x, y) points in axis units.
    pub points: Vec<(f64, f64)>,
    /// How to draw it.
    pub style: Style,
}

/// A chart: axes with units and any number of series.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Caption over the plot.
    pub title: String,
    /// X axis label with unit.
    pub x_label: String,
    /// Y axis label with unit.
    pub y_label: String,
    /// X range; `None` fits the data.
    pub x_range: Option<(f64, f64)>,
    /// Y range; `None` fits the data with a margin.
    pub y_range: Option<(f64, f64)>,
    /// The smallest y span a fitted axis shows, in axis units: a near-constant signal gets a
    /// range around it (with distinct tick labels) instead of a magnified rounding error.
    pub min_span: f64,
    /// The curves.
    pub series: Vec<Series>,
}

/// The charts' sans-serif type at `px` pixels. Made from the family itself: plotters' own
/// `("sans-serif", px)` lowercases the name first, and that brought Unicode's case tables
/// (about 15 KB) into each page module.
pub(crate) fn sans(px: u32) -> FontDesc<'static> {
    FontDesc::new(FontFamily::SansSerif, f64::from(px), FontStyle::Normal)
}

/// Colour-blind-safe palette (Okabe-Ito), readable on a projector.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 122, 90), // Okabe-Ito green, darkened to 5.5:1 on white
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// At most this many points per series are drawn: more adds nothing a screen can show.
pub const MAX_POINTS: usize = 1500;

/// Every `k`-th point so that at most [`MAX_POINTS`] remain (the last point kept).
pub fn decimate(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let k = points.len().div_ceil(MAX_POINTS).max(1);
    let mut out: Vec<(f64, f64)> = points.iter().step_by(k).copied().collect();
    if let (Some(last), Some(kept)) = (points.last(), out.last()) {
        if last != kept {
            out.push(*last);
        }
    }
    out
}

fn finite_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((f64::min(lo, v), f64::max(hi, v))),
        })
}

impl Chart {
    /// The x and y ranges to draw: the given ones, or the data's with a 5 % margin on y.
    pub fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let all = || self.series.iter().flat_map(|s| s.points.iter());
        let x = self
            .x_range
            .or_else(|| finite_range(all().map(|p| p.0)))
            .unwrap_or((0.0, 1.0));
        let y = self.y_range.unwrap_or_else(|| {
            let (lo, hi) = finite_range(all().map(|p| p.1)).unwrap_or((0.0, 1.0));
            let mid = 0.5 * (lo + hi);
            // At least `min_span`, and at least 20 % of the value itself: 3 significant digits
            // then tell every tick apart.
            let floor = self.min_span.max(0.2 * mid.abs()).max(1e-12);
            let span = (hi - lo).max(floor);
            let (lo, hi) = (lo.min(mid - 0.5 * span), hi.max(mid + 0.5 * span));
            (lo - 0.05 * span, hi + 0.05 * span)
        });
        (drawable(x), drawable(y))
    }
}

/// No axis goes beyond ±1e12 in its units: far past anything the model produces (the arm's
/// torques are under 1e3 N m, the runs under 600 s), and small enough that its span is finite
/// and its ticks are numbers.
pub const AXIS_LIMIT: f64 = 1e12;

/// A range plotters can draw: both ends finite and within ±[`AXIS_LIMIT`], and a span of at
/// least 1e-9 of the larger end (a span below the numbers' resolution, or one that overflows
/// to infinity, made the tick generation loop forever). An empty or reversed range becomes a
/// unit one around its start.
fn drawable((lo, hi): (f64, f64)) -> (f64, f64) {
    let clamp = |v: f64| {
        if v.is_nan() {
            0.0
        } else {
            v.clamp(-AXIS_LIMIT, AXIS_LIMIT)
        }
    };
    let (lo, hi) = (clamp(lo), clamp(hi));
    let min_span = 1e-9 * lo.abs().max(hi.abs()).max(1.0);
    if hi - lo >= min_span {
        (lo, hi)
    } else {
        let mid = 0.5 * (lo + hi);
        let half = (0.5f64).max(1e-6 * mid.abs());
        (mid - half, mid + half)
    }
}

/// A number to 3 significant digits (an integer part in full), trailing zeros dropped: tick
/// labels.
pub fn sig3(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let decimals = (2 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    let t = format!("{v:.decimals$}");
    let t = if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    };
    if t == "-0" {
        "0".into()
    } else {
        t
    }
}

/// The colour and stroke width of a style: recorded curves thick, the true signal as clearly
/// as the others, the theory fine and black as in the paper's figures.
fn stroke(style: Style) -> ShapeStyle {
    let (color, width) = match style {
        Style::Recorded(n) => (PALETTE[n % PALETTE.len()].to_rgba(), 3),
        Style::Truth(n) => (PALETTE[n % PALETTE.len()].to_rgba(), 2),
        Style::Theory => (BLACK.to_rgba(), 1),
    };
    ShapeStyle::from(&color).stroke_width(width)
}

/// Where each legend entry goes in a strip `width` px wide: entries flow left to right and
/// wrap; returns each labelled series' (x, line) and the number of lines.
fn legend_layout<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    font: &FontDesc,
    font_px: u32,
) -> (Vec<(i32, i32)>, i32) {
    let px = |k: u32| i32::try_from(k).unwrap_or(i32::MAX / 4);
    let width = px(area.dim_in_pixel().0);
    let (start, sample, gap) = (px(font_px * 4), px(font_px * 2), px(font_px));
    let (mut x, mut line, mut out) = (start, 0, Vec::new());
    for s in chart.series.iter().filter(|s| !s.label.is_empty()) {
        let text = area
            .estimate_text_size(&s.label, &TextStyle::from(font.clone()))
            .map_or(px(font_px * 6), |(w, _)| px(w));
        let w = sample + 6 + text;
        if x > start && x + w > width {
            (x, line) = (start, line + 1);
        }
        out.push((x, line));
        x += w + gap;
    }
    let lines = if out.is_empty() { 0 } else { line + 1 };
    (out, lines)
}

/// The legend in its own strip above the plot, so that it never hides data.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    font_px: u32,
    layout: &[(i32, i32)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = sans(font_px);
    let px = |k: u32| i32::try_from(k).unwrap_or(i32::MAX / 4);
    let (line_h, sample) = (px(font_px * 3 / 2), px(font_px * 2));
    let labelled = chart.series.iter().filter(|s| !s.label.is_empty());
    for (s, &(x, line)) in labelled.zip(layout) {
        let y = line * line_h + px(font_px / 4);
        let mid = y + px(font_px / 2);
        area.draw(&PathElement::new(
            vec![(x, mid), (x + sample, mid)],
            stroke(s.style),
        ))?;
        area.draw(&Text::new(
            s.label.clone(),
            (x + sample + 6, y),
            font.clone(),
        ))?;
    }
    Ok(())
}

/// `area` under its title, the title's type shrunk (to 8 px at least) until it fits the width:
/// a phone's chart is narrower than its title at the text size.
pub(crate) fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    font_px: u32,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let width = area.dim_in_pixel().0;
    let mut px = font_px;
    while px > 8 {
        let font = sans(px);
        match area.estimate_text_size(title, &TextStyle::from(font)) {
            Ok((w, _)) if w > width => px -= 1,
            _ => break,
        }
    }
    area.titled(title, sans(px))
}

/// Draws `chart` on `area` with text of `font_px` pixels.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    draw_with(area, chart, font_px, false)?;
    area.present()
}

/// Draws `charts` one under another on `area`, each in an equal strip (a scope's channels of
/// different units); nothing but white for none.
pub fn draw_stack<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    charts: &[Chart],
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    for (cell, chart) in area
        .split_evenly((charts.len().max(1), 1))
        .iter()
        .zip(charts)
    {
        draw_with(cell, chart, font_px, false)?;
    }
    area.present()
}

/// [`draw`] for a chart whose x values are log₁₀ of the quantity (a frequency axis): the ticks
/// read the quantity itself (0.01, 0.1, 1, …).
pub fn draw_log_x<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    log_x_part(area, chart, font_px)?;
    area.present()
}

/// [`draw_log_x`] without presenting: one part of a figure drawn in several.
pub(crate) fn log_x_part<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    draw_with(area, chart, font_px, true)
}

fn draw_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    font_px: u32,
    log_x: bool,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let x_label = |v: &f64| {
        if log_x {
            sig3(10f64.powf(*v))
        } else {
            sig3(*v)
        }
    };
    let ((x0, x1), (y0, y1)) = chart.ranges();
    let font = sans(font_px);
    let titled = titled(area, &chart.title, font_px)?;
    let (layout, lines) = legend_layout(&titled, chart, &font, font_px);
    let strip = u32::try_from(lines).unwrap_or(0) * font_px * 3 / 2;
    let (legend, plot) = titled.split_vertically(strip);
    draw_legend(&legend, chart, font_px, &layout)?;
    // A logarithmic axis ends on a labelled decade: room for its label's right half.
    let right = if log_x { font_px * 2 } else { font_px / 2 };
    let mut ctx = ChartBuilder::on(&plot)
        .margin(font_px / 2)
        .margin_right(right)
        .x_label_area_size(font_px * 3)
        .y_label_area_size(font_px * 5)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .x_label_formatter(&x_label)
        .y_label_formatter(&|v| sig3(*v))
        .x_labels(6)
        .y_labels(5)
        .label_style(font.clone())
        .axis_desc_style(font)
        .light_line_style(RGBColor(235, 235, 235))
        .max_light_lines(4)
        .draw()?;
    for s in &chart.series {
        let style = stroke(s.style);
        // A curve breaks where it leaves the plot (a theory ramp past the top), not clamped.
        let inside = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite() && p.1 >= y0 && p.1 <= y1;
        let pts = decimate(&s.points);
        let runs = pts.split(|p| !inside(p)).filter(|r| !r.is_empty());
        ctx.draw_series(runs.map(|r| PathElement::new(r.to_vec(), style)))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_the_ends_and_bounds_the_count() {
        let pts: Vec<(f64, f64)> = (0..10_001).map(|i| (i as f64, 0.0)).collect();
        let d = decimate(&pts);
        assert!(d.len() <= MAX_POINTS + 1);
        assert_eq!(d.first(), pts.first());
        assert_eq!(d.last(), pts.last());
    }

    /// A chart fitted to `series`, untitled.
    fn fitted(min_span: f64, series: Vec<Series>) -> Chart {
        Chart {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            x_range: None,
            y_range: None,
            min_span,
            series,
        }
    }

    #[test]
    fn empty_chart_has_a_drawable_range() {
        let c = fitted(0.0, vec![]);
        let ((x0, x1), (y0, y1)) = c.ranges();
        assert!(x1 > x0 && y1 > y0);
    }

    /// The defect this guards against: a constant −0.08828 drew eleven ticks that all read
    /// "-0.08828" (a 1e-9 span magnified).
    #[test]
    fn a_near_constant_signal_gets_distinct_tick_labels() {
        let c = fitted(
            1e-3,
            vec![Series {
                label: String::new(),
                points: (0..100)
                    .map(|i| (f64::from(i), -0.088_28 + 1e-12 * f64::from(i)))
                    .collect(),
                style: Style::Recorded(0),
            }],
        );
        let (_, (y0, y1)) = c.ranges();
        assert!(y1 - y0 >= 0.2 * 0.088_28, "{y0}..{y1}");
        let ticks: Vec<String> = (0..=5)
            .map(|k| sig3(y0 + (y1 - y0) * f64::from(k) / 5.0))
            .collect();
        let mut unique = ticks.clone();
        unique.dedup();
        assert_eq!(unique.len(), ticks.len(), "{ticks:?}");
    }

    /// A chart drawn into an SVG string on another thread; `None` if it does not return
    /// within 10 s (the defect: an axis whose span overflowed to infinity, or was below the
    /// numbers' resolution, generated ticks forever).
    fn draws_in_time(chart: Chart) -> Option<bool> {
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut svg = String::new();
            let ok = {
                let area = plotters::prelude::SVGBackend::with_string(&mut svg, (400, 300))
                    .into_drawing_area();
                draw(&area, &chart, 12).is_ok()
            };
            let _ = tx.send(ok);
        });
        rx.recv_timeout(std::time::Duration::from_secs(10)).ok()
    }

    #[test]
    fn ranges_that_overflow_or_vanish_are_clamped_to_drawable_ones() {
        let curve = |y: f64| Series {
            label: "s".into(),
            points: (0..3000).map(|i| (f64::from(i), y)).collect(),
            style: Style::Recorded(0),
        };
        let cases = [
            // Arena.draw(canvas, 1, -1e308, 1e308): a time axis whose span is infinite.
            Chart {
                x_range: Some((-1e308, 1e308)),
                ..fitted(0.0, vec![curve(1.0)])
            },
            // ArmLab's observer curve filled with 1e308: a fitted y axis that overflows.
            fitted(0.0, vec![curve(1e308)]),
            // A span below the resolution of the numbers.
            Chart {
                y_range: Some((1e12, 1e12 + 1e-6)),
                ..fitted(0.0, vec![curve(1e12)])
            },
        ];
        for c in cases {
            let ((x0, x1), (y0, y1)) = c.ranges();
            for (lo, hi) in [(x0, x1), (y0, y1)] {
                assert!(
                    lo.is_finite() && hi.is_finite() && (hi - lo).is_finite(),
                    "{lo}..{hi}"
                );
                assert!(hi - lo >= 1e-9 * lo.abs().max(hi.abs()), "{lo}..{hi}");
            }
            assert_eq!(draws_in_time(c), Some(true));
        }
    }

    #[test]
    fn tick_labels_have_three_significant_digits() {
        assert_eq!(sig3(28.0), "28");
        assert_eq!(sig3(0.1234567), "0.123");
        assert_eq!(sig3(-0.0883), "-0.0883");
        assert_eq!(sig3(1234.6), "1235");
        assert_eq!(sig3(-1e-13), "0");
    }
}
