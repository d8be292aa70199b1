//! The stability lab's two charts, drawn once for the page's canvas and the CLI's SVG: the
//! s-plane with the poles and their root locus over α, and the α-β stability map.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use power_assist_i18n::{tr, trf};

use power_assist::experiments::PRESETS;
use power_assist::stability::{
    alpha_limit, root_locus, Behaviour, LinearLoop, StabilityError, StabilityMap, MAP_ALPHA_MAX,
};

use crate::{sans, sig3, titled, PALETTE};

/// Sec. 4.4's reported hunting frequencies, drawn as the target band.
pub const PAPER_HUNTING_HZ: (f64, f64) = (0.7, 1.3);
/// Sec. 4.4's reported hunting onset, drawn as the map's target band.
pub const PAPER_HUNTING_ALPHA: (f64, f64) = (0.9, 0.95);
/// Steps of the root locus over α from 0 to [`MAP_ALPHA_MAX`] (0.01 apart).
pub const LOCUS_STEPS: usize = 110;

/// The s-plane: real part (1/s) across, frequency (Hz, Im λ / 2π) up.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PolePlot {
    /// Caption.
    pub title: String,
    /// The present poles, (Re λ, Im λ / 2π).
    pub poles: Vec<(f64, f64)>,
    /// The root locus: every pole at every α of the sweep, same units, with its α.
    pub locus: Vec<(f64, f64, f64)>,
    /// The least stable oscillatory pole and its label (its frequency and damping ratio).
    pub dominant: Option<(f64, f64, String)>,
    /// What the loop does (`settles`, `rings`, `hunts`, `runs away`): anything but settling
    /// marks the dominant pole.
    pub state: &'static str,
    /// Where the locus crosses into the right half-plane: (frequency in Hz, label).
    pub crossing: Option<(f64, String)>,
    /// A target frequency band drawn across the plane (the paper's hunting, 0.7-1.3 Hz).
    pub band_hz: Option<(f64, f64)>,
    /// Real-part range.
    pub x_range: (f64, f64),
    /// Frequency range.
    pub y_range: (f64, f64),
}

/// Light shading of the unstable half-plane and of the target band.
const UNSTABLE_FILL: RGBColor = RGBColor(250, 224, 214);
const BAND_FILL: RGBColor = RGBColor(214, 234, 248);
const LOCUS: RGBColor = RGBColor(150, 150, 150);

/// A chart's plotting context on f64 axes.
type Plane<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The Cartesian axes both charts share: the ranges, the axis descriptions, six and seven
/// ticks in three significant digits; light grid lines when `grid`, none otherwise.
fn axes<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    ((x0, x1), (y0, y1)): ((f64, f64), (f64, f64)),
    (x_desc, y_desc): (&str, &str),
    font_px: u32,
    grid: bool,
) -> Result<Plane<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let font = sans(font_px);
    let mut ctx = ChartBuilder::on(area)
        .margin(font_px / 2)
        .x_label_area_size(font_px * 3)
        .y_label_area_size(font_px * 4)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let mut mesh = ctx.configure_mesh();
    mesh.x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| sig3(*v))
        .y_label_formatter(&|v| sig3(*v))
        .x_labels(6)
        .y_labels(7)
        .label_style(font.clone())
        .axis_desc_style(font);
    if grid {
        mesh.light_line_style(RGBColor(240, 240, 240))
            .max_light_lines(2);
    } else {
        mesh.disable_mesh();
    }
    mesh.draw()?;
    Ok(ctx)
}

/// Draws the s-plane.
pub fn draw_poles<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &PolePlot,
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let font = sans(font_px);
    let titled = titled(area, &p.title, font_px)?;
    let ((x0, x1), (y0, y1)) = (p.x_range, p.y_range);
    let inside = |x: f64, y: f64| x >= x0 && x <= x1 && y >= y0 && y <= y1;
    // The fast modes off the chart are named under the axis: inside the plane a note met the
    // crosses in its corners.
    let x_desc = match p.poles.iter().filter(|(x, y)| !inside(*x, *y)).count() {
        0 => tr("plot.real-axis"),
        // Short enough for a phone's 356 px (the longer words were cut at "off the cha").
        1 => tr("plot.real-axis-one"),
        off => trf!("plot.real-axis-more", [("off", &off)]),
    };
    let mut ctx = axes(
        &titled,
        (p.x_range, p.y_range),
        (&x_desc, &tr("plot.frequency-axis")),
        font_px,
        true,
    )?;
    draw_regions(&mut ctx, p, &font)?;
    ctx.draw_series(
        p.locus
            .iter()
            .filter(|(x, y, _)| inside(*x, *y))
            .map(|&(x, y, _)| Circle::new((x, y), 1, LOCUS.filled())),
    )?;
    let pole_style = ShapeStyle::from(&PALETTE[0]).stroke_width(3);
    ctx.draw_series(
        p.poles
            .iter()
            .filter(|(x, y)| inside(*x, *y))
            .map(|&(x, y)| Cross::new((x, y), font_px as i32 / 2, pole_style)),
    )?;
    draw_pole_labels(&mut ctx, p, &font, font_px)?;
    area.present()?;
    Ok(())
}

/// The s-plane's regions: the unstable half shaded, the target band, the boundary.
fn draw_regions<DB: DrawingBackend>(
    ctx: &mut Plane<'_, DB>,
    p: &PolePlot,
    font: &FontDesc,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let ((x0, x1), (y0, y1)) = (p.x_range, p.y_range);
    ctx.draw_series(std::iter::once(Rectangle::new(
        [(0.0, y0), (x1.max(0.0), y1)],
        UNSTABLE_FILL.filled(),
    )))?;
    if let Some((lo, hi)) = p.band_hz {
        for (a, b) in [(lo, hi), (-hi, -lo)] {
            ctx.draw_series(std::iter::once(Rectangle::new(
                [(x0, a), (x1, b)],
                BAND_FILL.filled(),
            )))?;
        }
        // Above the band, so that a label by a mode near the real axis does not meet it;
        // below it when the circled mode's label would sit on it there (a mode ringing just
        // above the band, 1.52 Hz, wrote its label over this one).
        let line = font.get_size() * 1.2 / f64::from(ctx.plotting_area().dim_in_pixel().1.max(1))
            * (y1 - y0);
        let label_y = p
            .dominant
            .as_ref()
            .map(|(_, y, _)| dominant_label_y(*y, (y0, y1)));
        let (y, v) = if band_label_above(label_y, (lo, hi), line) {
            (hi, VPos::Bottom)
        } else {
            (lo, VPos::Top)
        };
        ctx.draw_series(std::iter::once(Text::new(
            trf!(
                "plot.paper-hunting-hz",
                [("lo", &sig3(lo)), ("hi", &sig3(hi))]
            ),
            (x0 + 0.02 * (x1 - x0), y),
            TextStyle::from(font.clone()).pos(Pos::new(HPos::Left, v)),
        )))?;
    }
    // The stability boundary: the imaginary axis.
    ctx.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, y0), (0.0, y1)],
        ShapeStyle::from(&RGBColor(213, 94, 0)).stroke_width(2),
    )))?;
    // Bottom-anchored above the axis's tick labels, a little right of the boundary line; on a
    // narrow plane (a phone's) where the unstable half is narrower than the words, ending at
    // its right edge instead (it ran off the canvas there).
    let room = x1 - 0.01 * (x1 - x0);
    let unstable = tr("plot.unstable");
    let (x, h) = if 0.01 * (x1 - x0) + text_width(ctx, &unstable, font, x1 - x0) <= room {
        (0.01 * (x1 - x0), HPos::Left)
    } else {
        (room, HPos::Right)
    };
    ctx.draw_series(std::iter::once(Text::new(
        unstable,
        (x, y0 + 0.03 * (y1 - y0)),
        font.clone()
            .color(&RGBColor(150, 50, 0))
            .pos(Pos::new(h, VPos::Bottom)),
    )))?;
    Ok(())
}

/// Where the circled mode's label goes: a little above the mode (its text hangs below it).
fn dominant_label_y(y: f64, (y0, y1): (f64, f64)) -> f64 {
    y + 0.06 * (y1 - y0)
}

/// Whether the band's label goes above the band (else below): above unless the circled
/// mode's label, from `label_y` down by a `line` (data units), would meet the band label's
/// line above `hi`.
fn band_label_above(label_y: Option<f64>, (_lo, hi): (f64, f64), line: f64) -> bool {
    label_y.is_none_or(|t| t - line >= hi + line || t <= hi)
}

/// The dominant mode circled with its state, and the crossing labelled.
fn draw_pole_labels<DB: DrawingBackend>(
    ctx: &mut Plane<'_, DB>,
    p: &PolePlot,
    font: &FontDesc,
    font_px: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let ((x0, x1), (y0, y1)) = (p.x_range, p.y_range);
    let inside = |x: f64, y: f64| x >= x0 && x <= x1 && y >= y0 && y <= y1;
    if let Some((x, y, label)) = &p.dominant {
        if inside(*x, *y) {
            let marked = p.state != "settles";
            let color = if marked {
                RGBColor(200, 40, 0)
            } else {
                PALETTE[0]
            };
            ctx.draw_series(std::iter::once(Circle::new(
                (*x, *y),
                font_px as i32 * 3 / 4,
                ShapeStyle::from(&color).stroke_width(2),
            )))?;
            let text = match p.state {
                "rings" => trf!("plot.rings", [("label", label)]),
                "hunts" => trf!("plot.hunts", [("label", label)]),
                "runs away" => trf!("plot.runs-away", [("label", label)]),
                _ => label.clone(),
            };
            // Label left of the pole near the axis, where the plane is empty, and ending inside
            // the plane (a long "hunts, the swing grows: …" ran off its right edge).
            let width = text_width(ctx, &text, font, x1 - x0);
            let tx = (*x - 0.45 * (x1 - x0)).min(x1 - width).max(x0);
            ctx.draw_series(std::iter::once(Text::new(
                text,
                (tx, dominant_label_y(*y, (y0, y1))),
                font.clone().color(&color),
            )))?;
        }
    }
    if let Some((f, label)) = &p.crossing {
        if *f >= y0 && *f <= y1 {
            ctx.draw_series(std::iter::once(Circle::new((0.0, *f), 4, RED.filled())))?;
            // Top left, where the plane is empty: the red dot on the axis is the crossing.
            ctx.draw_series(std::iter::once(Text::new(
                trf!("plot.red-dot", [("label", label)]),
                (x0 + 0.02 * (x1 - x0), y1 - 0.03 * (y1 - y0)),
                font.clone().color(&RGBColor(150, 50, 0)),
            )))?;
        }
    }
    Ok(())
}

/// The width of `text` in `font` on the plane, in its x units (`span` of them across it); 0 where
/// the backend cannot measure text.
fn text_width<DB: DrawingBackend>(
    ctx: &Plane<'_, DB>,
    text: &str,
    font: &FontDesc,
    span: f64,
) -> f64 {
    let area = ctx.plotting_area();
    let px = f64::from(area.dim_in_pixel().0.max(1));
    area.estimate_text_size(text, &TextStyle::from(font.clone()))
        .map_or(0.0, |(w, _)| f64::from(w) / px * span)
}

/// One category of the map's cells: a name and a colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Category {
    /// Its name (`stable`, `rings`, `hunts`, `runs away`: the model's states); the legend
    /// shows [`Category::text`].
    pub name: &'static str,
    /// Fill.
    pub color: RGBColor,
}

impl Category {
    /// Its legend text in the page's language.
    pub fn text(&self) -> String {
        match self.name {
            "stable" => tr("plot.stable"),
            "rings" => tr("plot.category-rings"),
            "hunts" => tr("plot.category-hunts"),
            _ => tr("plot.category-runs-away"),
        }
    }
}

/// The map's categories in legend order: stable, rings, hunts, runs away (colour-blind safe,
/// light to dark).
pub const MAP_CATEGORIES: [Category; 4] = [
    Category {
        name: "stable",
        color: RGBColor(222, 235, 247),
    },
    Category {
        name: "rings",
        color: RGBColor(240, 200, 110),
    },
    Category {
        name: "hunts",
        color: RGBColor(213, 94, 0),
    },
    Category {
        name: "runs away",
        color: RGBColor(90, 60, 110),
    },
];

/// The α-β stability map.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MapPlot {
    /// Caption.
    pub title: String,
    /// α of each column's centre.
    pub alphas: Vec<f64>,
    /// β of each row's centre.
    pub betas: Vec<f64>,
    /// Each cell's category (index into [`MAP_CATEGORIES`]), row by row (β), `None` while not
    /// yet computed.
    pub cells: Vec<Option<usize>>,
    /// The linear stability boundary: runs of (α, β) points (a β whose limit is outside the
    /// map, or 0, breaks the line: no boundary is drawn along the map's edges).
    pub limit: Vec<Vec<(f64, f64)>>,
    /// The linear visible-ringing boundary, the same way.
    pub ringing: Vec<Vec<(f64, f64)>>,
    /// The cells were simulated for other settings: drawn faded, and the title says so.
    pub stale: bool,
    /// Marked points with labels (the paper's presets).
    pub points: Vec<(f64, f64, String)>,
    /// The present settings.
    pub present: Option<(f64, f64)>,
    /// A target band of α drawn across the map (the paper's hunting, 0.9-0.95).
    pub alpha_band: Option<(f64, f64)>,
    /// α range.
    pub x_range: (f64, f64),
    /// β range.
    pub y_range: (f64, f64),
}

/// Draws the map; returns where the present point is, in the backend's pixels.
pub fn draw_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: &MapPlot,
    font_px: u32,
) -> Result<Option<(i32, i32)>, DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let font = sans(font_px);
    let titled = titled(area, &m.title, font_px)?;
    let plot = draw_map_legend(&titled, font_px)?;
    let ((x0, x1), (y0, y1)) = (m.x_range, m.y_range);
    let mut ctx = axes(
        &plot,
        (m.x_range, m.y_range),
        (&tr("plot.alpha-axis"), &tr("plot.beta-axis")),
        font_px,
        false,
    )?;
    let half = |v: &[f64], i: usize| -> (f64, f64) {
        let step = if v.len() > 1 {
            (v[1] - v[0]).abs()
        } else {
            1.0
        };
        (v[i] - 0.5 * step, v[i] + 0.5 * step)
    };
    let (na, nb) = (m.alphas.len(), m.betas.len());
    let cells = (0..nb).flat_map(|j| (0..na).map(move |i| (i, j)));
    ctx.draw_series(cells.filter_map(|(i, j)| {
        let c = (*m.cells.get(j * na + i)?)?;
        let (a0, a1) = half(&m.alphas, i);
        let (b0, b1) = half(&m.betas, j);
        Some(Rectangle::new(
            [(a0.max(x0), b0.max(y0)), (a1.min(x1), b1.min(y1))],
            MAP_CATEGORIES[c.min(3)]
                .color
                .mix(if m.stale { 0.3 } else { 1.0 })
                .filled(),
        ))
    }))?;
    let at = draw_map_marks(&mut ctx, m, &font, font_px)?;
    area.present()?;
    Ok(at)
}

/// The map's two linear lines: the limit, thick black; the ringing boundary, blue.
fn map_line_styles() -> [(String, ShapeStyle); 2] {
    [
        (
            tr("plot.linear-limit"),
            ShapeStyle::from(&BLACK).stroke_width(3),
        ),
        (
            tr("plot.linear-ringing"),
            ShapeStyle::from(&RGBColor(0, 114, 178)).stroke_width(2),
        ),
    ]
}

/// The map's legend in a strip over the plot, its entries flowing and wrapping to the chart's
/// width (a phone's is narrow); returns the plot's area below it.
fn draw_map_legend<DB: DrawingBackend>(
    titled: &DrawingArea<DB, Shift>,
    font_px: u32,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let font = sans(font_px);
    let lines = map_line_styles();
    // The legend's entries flow and wrap to the chart's width (a phone's is narrow).
    let f = font_px as i32;
    let width = i32::try_from(titled.dim_in_pixel().0).unwrap_or(i32::MAX / 4);
    let entries: Vec<(String, Option<RGBColor>, Option<ShapeStyle>)> = MAP_CATEGORIES
        .iter()
        .map(|c| (c.text(), Some(c.color), None))
        .chain(lines.iter().map(|(n, s)| (n.clone(), None, Some(*s))))
        .chain(std::iter::once((tr("plot.paper-runs"), None, None)))
        .collect();
    let text_w = |name: &str| {
        titled
            .estimate_text_size(name, &TextStyle::from(font.clone()))
            .map_or(f * 6, |(w, _)| i32::try_from(w).unwrap_or(f * 6))
    };
    let mut placed = Vec::new();
    let (mut x, mut row) = (f * 3, 0);
    for (name, fill, stroke) in entries {
        let sample = if fill.is_some() { f } else { 2 * f };
        let w = sample + 4 + text_w(&name) + f;
        if x > f * 3 && x + w > width {
            (x, row) = (f * 3, row + 1);
        }
        placed.push((x, row, name, fill, stroke, sample));
        x += w;
    }
    let rows = placed.last().map_or(1, |p| p.1 + 1);
    let strip = u32::try_from(rows * f * 3 / 2 + f / 2).unwrap_or(font_px * 2);
    let (legend, plot) = titled.split_vertically(strip);
    for (x, row, name, fill, stroke, sample) in placed {
        let y = 2 + row * f * 3 / 2;
        if let Some(c) = fill {
            legend.draw(&Rectangle::new([(x, y), (x + f, y + f)], c.filled()))?;
        }
        let sample = if fill.is_none() && stroke.is_none() {
            -4
        } else {
            sample
        };
        if let Some(s) = stroke {
            legend.draw(&PathElement::new(
                vec![(x, y + f / 2), (x + sample, y + f / 2)],
                s,
            ))?;
        }
        legend.draw(&Text::new(name, (x + sample + 4, y), font.clone()))?;
    }
    Ok(plot)
}

/// The paper's α band of hunting, shaded, with its label left of it.
fn draw_alpha_band<DB: DrawingBackend>(
    ctx: &mut Plane<'_, DB>,
    m: &MapPlot,
    font: &FontDesc,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let ((x0, x1), (y0, y1)) = (m.x_range, m.y_range);
    if let Some((lo, hi)) = m.alpha_band {
        ctx.draw_series(std::iter::once(Rectangle::new(
            [(lo, y0), (hi, y1)],
            RGBColor(0, 114, 178).mix(0.18).filled(),
        )))?;
        // Ending just left of the band, whatever the text's size.
        ctx.draw_series(std::iter::once(Text::new(
            trf!(
                "plot.paper-hunting-alpha",
                [("lo", &sig3(lo)), ("hi", &sig3(hi))]
            ),
            (lo - 0.01 * (x1 - x0), y0 + 0.72 * (y1 - y0)),
            font.clone()
                .color(&RGBColor(0, 80, 140))
                .pos(Pos::new(HPos::Right, VPos::Center)),
        )))?;
    }
    Ok(())
}

/// The paper's α band, the linear lines, the paper's runs and the present point; returns
/// where the present point is, in the backend's pixels.
fn draw_map_marks<DB: DrawingBackend>(
    ctx: &mut Plane<'_, DB>,
    m: &MapPlot,
    font: &FontDesc,
    font_px: u32,
) -> Result<Option<(i32, i32)>, DrawingAreaErrorKind<DB::ErrorType>> {
    let ((x0, x1), (y0, y1)) = (m.x_range, m.y_range);
    let lines = map_line_styles();
    draw_alpha_band(ctx, m, font)?;
    for (runs, (_, style)) in [(&m.limit, &lines[0]), (&m.ringing, &lines[1])] {
        ctx.draw_series(runs.iter().map(|r| PathElement::new(r.clone(), *style)))?;
    }
    for (a, b, label) in &m.points {
        ctx.draw_series(std::iter::once(TriangleMarker::new(
            (*a, *b),
            font_px as i32 / 3,
            BLACK.filled(),
        )))?;
        // Beside the marker, not on it: right of it, or left where another marker follows
        // close on the same β (Fig. 9's runs at α = 0.85 and 0.92).
        let crowded = m
            .points
            .iter()
            .any(|q| q.1 == *b && q.0 > *a && q.0 - *a < 0.15 * (x1 - x0));
        let (dx, side) = if crowded {
            (-0.012, HPos::Right)
        } else {
            (0.012, HPos::Left)
        };
        ctx.draw_series(std::iter::once(Text::new(
            label.clone(),
            (*a + dx * (x1 - x0), *b),
            TextStyle::from(sans(font_px * 4 / 5)).pos(Pos::new(side, VPos::Center)),
        )))?;
    }
    let mut at = None;
    if let Some((a, b)) = m.present {
        at = Some(ctx.backend_coord(&(a, b)));
        let style = ShapeStyle::from(&RGBColor(0, 114, 178)).stroke_width(3);
        ctx.draw_series(std::iter::once(Circle::new(
            (a, b),
            font_px as i32 * 2 / 3,
            style,
        )))?;
        // Above and right of its circle, clear of it at any text size.
        ctx.draw_series(std::iter::once(Text::new(
            tr("plot.you"),
            (
                (a + 0.015 * (x1 - x0)).min(x1 - 0.06 * (x1 - x0)),
                b + 0.06 * (y1 - y0),
            ),
            font.color(&RGBColor(0, 80, 140))
                .pos(Pos::new(HPos::Left, VPos::Bottom)),
        )))?;
    }
    Ok(at)
}

/// The s-plane of `l`: its poles, the root locus over α for its β and mismatches, the
/// dominant oscillation (marked ringing when the linear step response rings by the report's
/// rule), and the crossing into the right half-plane.
pub fn pole_plot(l: &LinearLoop) -> Result<PolePlot, StabilityError> {
    const TAU: f64 = std::f64::consts::TAU;
    let poles: Vec<(f64, f64)> = l.poles()?.iter().map(|z| (z.re, z.im / TAU)).collect();
    let mut locus = Vec::new();
    for (alpha, ps) in root_locus(l, LOCUS_STEPS)? {
        locus.extend(ps.iter().map(|z| (z.re, z.im / TAU, alpha)));
    }
    let m = l.dominant()?;
    let dominant = Some((
        m.real_per_s,
        m.frequency_hz,
        if m.frequency_hz > 0.0 {
            format!("{} Hz, ζ = {}", sig3(m.frequency_hz), sig3(m.damping_ratio))
        } else {
            tr("plot.no-swing")
        },
    ));
    let crossing = alpha_limit(l)?.map(|c| {
        (
            c.frequency_hz,
            trf!(
                "plot.unstable-from",
                [("alpha", &sig3(c.alpha)), ("hz", &sig3(c.frequency_hz))],
            ),
        )
    });
    Ok(PolePlot {
        title: trf!(
            "plot.poles-title",
            [
                ("alpha", &sig3(l.alpha)),
                ("beta", &sig3(l.beta)),
                ("max", &sig3(MAP_ALPHA_MAX)),
            ],
        ),
        poles,
        locus,
        dominant,
        state: l.state()?,
        crossing,
        band_hz: Some(PAPER_HUNTING_HZ),
        x_range: (-50.0, 10.0),
        y_range: (-9.0, 9.0),
    })
}

/// The map's picture: its cells, its boundaries, the paper's presets as points and the
/// present (α, β).
pub fn map_plot(m: &StabilityMap, present: Option<(f64, f64)>, stale: bool) -> MapPlot {
    // A staircase at the grid's resolution: each β row's boundary spans the row, so a jump
    // (β > 1 is unstable at any α) reads as a jump, not as a slope between rows.
    let half = if m.betas.len() > 1 {
        0.5 * (m.betas[1] - m.betas[0])
    } else {
        0.5
    };
    let line = |v: &[Option<f64>]| -> Vec<Vec<(f64, f64)>> {
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for (a, b) in v.iter().zip(&m.betas) {
            match a {
                Some(a) if *a > 0.0 && *a <= MAP_ALPHA_MAX => {
                    if let Some(run) = runs.last_mut() {
                        run.extend([(*a, (b - half).max(0.0)), (*a, b + half)]);
                    }
                }
                _ => runs.push(Vec::new()),
            }
        }
        runs.retain(|r| !r.is_empty());
        runs
    };
    let mut points: Vec<(f64, f64, String)> = Vec::new();
    for (p, label) in PRESETS
        .iter()
        .filter_map(|p| p.map_label.map(|label| (p, label)))
    {
        // Presets at the same (α, β) share one marker and one label ("7b/8b"): two labels
        // drawn on one spot could not be read.
        match points
            .iter_mut()
            .find(|q| q.0 == p.gains.0 && q.1 == p.gains.1)
        {
            Some(q) => {
                q.2.push('/');
                q.2.push_str(label);
            }
            None => points.push((p.gains.0, p.gains.1, label.to_string())),
        }
    }
    MapPlot {
        title: if stale {
            tr("plot.map-stale")
        } else {
            tr("plot.map-title")
        },
        stale,
        alphas: m.alphas.clone(),
        betas: m.betas.clone(),
        cells: m
            .cells
            .iter()
            .map(|c| c.and_then(|b| Behaviour::ALL.iter().position(|x| *x == b)))
            .collect(),
        limit: line(&m.limit),
        ringing: line(&m.ringing),
        points,
        present,
        alpha_band: Some(PAPER_HUNTING_ALPHA),
        x_range: (0.0, MAP_ALPHA_MAX + 0.05),
        y_range: (-0.05, 1.25),
    }
}

#[cfg(test)]
mod tests {

    /// The defect: a mode ringing at 1.52 Hz, just above the paper's 0.7-1.3 Hz band, wrote
    /// its label over the band's (a student's phone: a plane of ±8 Hz, 280 px tall, where a
    /// line of 16 px type is 1.1 Hz).
    #[test]
    fn the_bands_label_moves_below_when_the_modes_label_would_meet_it() {
        let line = 1.1;
        let at = |hz: f64| Some(dominant_label_y(hz, (-8.0, 8.0)));
        let band = (0.7, 1.3);
        assert!(
            !band_label_above(at(1.52), band, line),
            "just above the band"
        );
        assert!(!band_label_above(at(1.0), band, line), "in the band");
        assert!(band_label_above(at(5.0), band, line), "far above");
        assert!(band_label_above(at(0.0), band, line), "near the real axis");
        assert!(band_label_above(None, band, line));
    }
    use super::*;

    /// The defect: Fig. 7(b) and 8(b) sit at the same (α, β), and their two labels were drawn
    /// on one spot, unreadable. Each spot now has one marker whose label names every run there.
    #[test]
    fn presets_at_one_point_share_one_label() {
        let m = StabilityMap {
            alphas: vec![0.0, 1.1],
            betas: vec![0.0, 1.2],
            limit: vec![None, None],
            ringing: vec![None, None],
            cells: vec![None; 4],
        };
        let p = map_plot(&m, None, false);
        for (k, a) in p.points.iter().enumerate() {
            for b in &p.points[k + 1..] {
                assert!((a.0, a.1) != (b.0, b.1), "{a:?} and {b:?} share a spot");
            }
        }
        let labels: Vec<&str> = p.points.iter().map(|q| q.2.as_str()).collect();
        assert!(labels.contains(&"7b/8b"), "{labels:?}");
        let named: usize = labels.iter().map(|l| l.split('/').count()).sum();
        assert_eq!(named, 7, "7a, 7b, 8b and 9a-d: {labels:?}");
    }
}
