//! Charts in the manner of the paper's Figs. 7-9: recorded curves as thick lines, the theory
//! as a fine line. Written once over any plotters [`DrawingBackend`], so the browser's canvas
//! and the native report's SVG draw the same figure from the same code.

use plotters::coord::Shift;
use plotters::prelude::*;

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
    /// The curves.
    pub series: Vec<Series>,
}

/// Colour-blind-safe palette (Okabe-Ito), readable on a projector.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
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
            let span = (hi - lo).max(1e-9);
            (lo - 0.05 * span, hi + 0.05 * span)
        });
        let widen = |(lo, hi): (f64, f64)| {
            if hi > lo {
                (lo, hi)
            } else {
                (lo - 0.5, lo + 0.5)
            }
        };
        (widen(x), widen(y))
    }
}

/// Draws `chart` on `area` with text of `font_px` pixels.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let ((x0, x1), (y0, y1)) = chart.ranges();
    let font = ("sans-serif", font_px).into_font();
    let mut ctx = ChartBuilder::on(area)
        .caption(&chart.title, font.clone())
        .margin(font_px / 2)
        .x_label_area_size(font_px * 3)
        .y_label_area_size(font_px * 5)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .label_style(font.clone())
        .axis_desc_style(font.clone())
        .light_line_style(RGBColor(235, 235, 235))
        .max_light_lines(4)
        .draw()?;
    for s in &chart.series {
        let (color, width) = match s.style {
            Style::Recorded(n) => (PALETTE[n % PALETTE.len()].to_rgba(), 3),
            Style::Truth(n) => (PALETTE[n % PALETTE.len()].mix(0.6), 1),
            Style::Theory => (BLACK.to_rgba(), 1),
        };
        let style = ShapeStyle::from(&color).stroke_width(width);
        // A curve breaks where it leaves the plot (a theory ramp past the top), not clamped.
        let inside = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite() && p.1 >= y0 && p.1 <= y1;
        let pts = decimate(&s.points);
        let runs = pts.split(|p| !inside(p)).filter(|r| !r.is_empty());
        let drawn = ctx.draw_series(runs.map(|r| PathElement::new(r.to_vec(), style)))?;
        if !s.label.is_empty() {
            drawn
                .label(s.label.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        }
    }
    if chart.series.iter().any(|s| !s.label.is_empty()) {
        ctx.configure_series_labels()
            .label_font(font)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(200, 200, 200))
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
    }
    area.present()?;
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

    #[test]
    fn empty_chart_has_a_drawable_range() {
        let c = Chart {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            x_range: None,
            y_range: None,
            series: vec![],
        };
        let ((x0, x1), (y0, y1)) = c.ranges();
        assert!(x1 > x0 && y1 > y0);
    }
}
