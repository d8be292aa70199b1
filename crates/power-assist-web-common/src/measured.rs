//! The canvas backend the page's charts draw on: plotters' `CanvasBackend`, with each text's
//! size remembered and the context's drawing state set only when it changes.
//!
//! plotters measures a text in the browser by adding a `<span>` to the page and reading its
//! `offsetWidth` and `offsetHeight`. Each reading forces the browser to lay the whole page out
//! again, and a chart measures every title, tick label, axis label and legend entry, every
//! time it is drawn. Measured in headless Chromium at 1280×720 with Fig. 9(c) running, that
//! was most of a frame's work. The same texts come back frame after frame, so each size is
//! measured once, in the same way as before, and kept. The charts therefore draw exactly as
//! before. Their font is the generic sans-serif, which is never downloaded, so a size measured
//! at the first frame stays true.
//!
//! Lines, paths and texts, most of a chart, are drawn here rather than by `CanvasBackend`,
//! with the same calls in the same order, less the state it sets again before every one: the
//! stroke colour and width before each grid line, and the colour, font, alignment and baseline
//! before each tick label. Each of those sets built a string in Rust, passed it to JavaScript,
//! and had the browser parse it as CSS; a profile of Fig. 9(c) running at 1280×720 put the grid
//! and its labels at two thirds of a draw of the four plots. The pixels are the same.

use std::cell::RefCell;

use plotters::prelude::DrawingBackend;
use plotters_backend::{
    text_anchor::{HPos, VPos},
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontTransform,
};
use plotters_canvas::CanvasBackend;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// Most text sizes kept: a page shows a few hundred distinct labels. Past this the store starts
/// again empty (a long session of rescaling axes must not grow it without end).
const MAX_SIZES: usize = 1024;

/// One remembered size: the key's FNV-1a hash, the key "family|style|size|text", the size.
type Entry = (u64, String, (u32, u32));

thread_local! {
    /// A list searched by hash: at a few hundred entries as fast as a map, and far less code in
    /// the wasm (a map cost 2.4 KB gzip of the first load's budget).
    static SIZES: RefCell<Vec<Entry>> = const { RefCell::new(Vec::new()) };
}

fn fnv1a(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// plotters' canvas backend, with text sizes remembered and the drawing state kept (see the
/// module's documentation).
pub struct MeasuredCanvas {
    inner: CanvasBackend,
    context: CanvasRenderingContext2d,
    pen: Pen,
}

/// A colour as the context's state compares it: the channels and the alpha's bits.
type Rgba = ((u8, u8, u8), u64);

fn rgba(c: BackendColor) -> Rgba {
    (c.rgb, c.alpha.to_bits())
}

/// The CSS colour `CanvasBackend` writes, character for character.
fn css(c: BackendColor) -> String {
    let (r, g, b) = c.rgb;
    format!("rgba({},{},{},{})", r, g, b, c.alpha)
}

/// What this backend last set on the context; `None`: unknown (nothing set yet, or a call
/// `CanvasBackend` made since, which sets its own).
#[derive(Default)]
struct Pen {
    /// Stroke colour and line width.
    stroke: Option<(Rgba, u32)>,
    /// Baseline, alignment, fill colour and font of the last text.
    text: Option<TextState>,
}

#[derive(PartialEq)]
struct TextState {
    baseline: &'static str,
    align: &'static str,
    fill: Rgba,
    font: String,
}

/// A call on the 2D context failed (the browser's message), or one of `CanvasBackend`'s did.
#[derive(Debug)]
pub struct CanvasFailure(String);

impl std::fmt::Display for CanvasFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "canvas error: {}", self.0)
    }
}

impl std::error::Error for CanvasFailure {}

type Failure = DrawingErrorKind<CanvasFailure>;

fn failed(e: wasm_bindgen::JsValue) -> Failure {
    DrawingErrorKind::DrawingError(CanvasFailure(format!("{e:?}")))
}

impl MeasuredCanvas {
    /// The backend of `canvas`, or `None` if it has no 2D context.
    pub fn new(canvas: HtmlCanvasElement) -> Option<Self> {
        let context = crate::context(&canvas).ok()?;
        Some(Self {
            inner: CanvasBackend::with_canvas_object(canvas)?,
            context,
            pen: Pen::default(),
        })
    }

    /// A call of `CanvasBackend`'s, after which the context's state is unknown again.
    fn delegate(
        &mut self,
        call: impl FnOnce(
            &mut CanvasBackend,
        )
            -> Result<(), DrawingErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>>,
    ) -> Result<(), Failure> {
        self.pen = Pen::default();
        call(&mut self.inner).map_err(inner_failure)
    }

    /// `CanvasBackend::set_line_style`, when the colour or the width differs from the last.
    fn stroke_style(&mut self, style: &impl BackendStyle) {
        let want = (rgba(style.color()), style.stroke_width());
        if self.pen.stroke != Some(want) {
            self.context.set_stroke_style_str(&css(style.color()));
            self.context.set_line_width(f64::from(want.1));
            self.pen.stroke = Some(want);
        }
    }
}

fn inner_failure(e: DrawingErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>) -> Failure {
    match e {
        DrawingErrorKind::DrawingError(e) => {
            DrawingErrorKind::DrawingError(CanvasFailure(e.to_string()))
        }
        DrawingErrorKind::FontError(e) => DrawingErrorKind::FontError(e),
    }
}

/// `CanvasBackend`'s half-pixel shift of horizontal and vertical lines (crisp 1 px lines).
fn fine_hor_ver_lines(from: BackendCoord, end: BackendCoord) -> ((f64, f64), (f64, f64)) {
    let mut from = (f64::from(from.0), f64::from(from.1));
    let mut end = (f64::from(end.0), f64::from(end.1));
    if from.0 == end.0 {
        from.0 -= 0.5;
        end.0 -= 0.5;
    }
    if from.1 == end.1 {
        from.1 -= 0.5;
        end.1 -= 0.5;
    }
    (from, end)
}

impl DrawingBackend for MeasuredCanvas {
    type ErrorType = CanvasFailure;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), Failure> {
        self.inner.ensure_prepared().map_err(inner_failure)
    }

    fn present(&mut self) -> Result<(), Failure> {
        self.inner.present().map_err(inner_failure)
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), Failure> {
        self.delegate(|c| c.draw_pixel(point, color))
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), Failure> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let (from, to) = fine_hor_ver_lines(from, to);
        self.stroke_style(style);
        let c = &self.context;
        c.begin_path();
        c.move_to(from.0, from.1);
        c.line_to(to.0, to.1);
        c.stroke();
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), Failure> {
        self.delegate(|c| c.draw_rect(upper_left, bottom_right, style, fill))
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), Failure> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let mut path = path.into_iter();
        self.context.begin_path();
        if let Some(start) = path.next() {
            self.stroke_style(style);
            self.context.move_to(f64::from(start.0), f64::from(start.1));
            for next in path {
                self.context.line_to(f64::from(next.0), f64::from(next.1));
            }
        }
        self.context.stroke();
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), Failure> {
        self.delegate(|c| c.draw_circle(center, radius, style, fill))
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), Failure> {
        self.delegate(|c| c.fill_polygon(vert, style))
    }

    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), Failure> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let degree = match style.transform() {
            FontTransform::None => 0.0,
            FontTransform::Rotate90 => 90.0,
            FontTransform::Rotate180 => 180.0,
            FontTransform::Rotate270 => 270.0,
        } / 180.0
            * std::f64::consts::PI;
        let c = &self.context;
        let (mut x, mut y) = (f64::from(pos.0), f64::from(pos.1));
        if degree != 0.0 {
            c.save();
            c.translate(x, y).map_err(failed)?;
            c.rotate(degree).map_err(failed)?;
            (x, y) = (0.0, 0.0);
        }
        let want = TextState {
            baseline: match style.anchor().v_pos {
                VPos::Top => "top",
                VPos::Center => "middle",
                VPos::Bottom => "bottom",
            },
            align: match style.anchor().h_pos {
                HPos::Left => "start",
                HPos::Right => "end",
                HPos::Center => "center",
            },
            fill: rgba(color),
            font: format!(
                "{} {}px {}",
                style.style().as_str(),
                style.size(),
                style.family().as_str()
            ),
        };
        let had = self.pen.text.take();
        let differs = |f: &dyn Fn(&TextState) -> bool| had.as_ref().is_none_or(|h| !f(h));
        if differs(&|h| h.baseline == want.baseline) {
            c.set_text_baseline(want.baseline);
        }
        if differs(&|h| h.align == want.align) {
            c.set_text_align(want.align);
        }
        if differs(&|h| h.fill == want.fill) {
            c.set_fill_style_str(&css(color));
        }
        if differs(&|h| h.font == want.font) {
            c.set_font(&want.font);
        }
        c.fill_text(text, x, y).map_err(failed)?;
        if degree != 0.0 {
            // `restore` puts back the state from before `save`: the pen's.
            c.restore();
            self.pen.text = had;
        } else {
            self.pen.text = Some(want);
        }
        Ok(())
    }

    fn estimate_text_size<TStyle: BackendTextStyle>(
        &self,
        text: &str,
        style: &TStyle,
    ) -> Result<(u32, u32), Failure> {
        let key = format!(
            "{}|{}|{}|{text}",
            style.family().as_str(),
            style.style().as_str(),
            style.size()
        );
        let hash = fnv1a(&key);
        let known = SIZES.with(|s| {
            s.borrow()
                .iter()
                .find(|(h, k, _)| *h == hash && *k == key)
                .map(|e| e.2)
        });
        if let Some(size) = known {
            return Ok(size);
        }
        let size = self
            .inner
            .estimate_text_size(text, style)
            .map_err(inner_failure)?;
        SIZES.with(|s| {
            let mut s = s.borrow_mut();
            if s.len() >= MAX_SIZES {
                s.clear();
            }
            s.push((hash, key, size));
        });
        Ok(size)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), Failure> {
        self.delegate(|c| c.blit_bitmap(pos, size, src))
    }
}
