//! The canvas backend the page's charts draw on: plotters' `CanvasBackend`, with each text's
//! size remembered.
//!
//! plotters measures a text in the browser by adding a `<span>` to the page and reading its
//! `offsetWidth` and `offsetHeight`. Each reading forces the browser to lay the whole page out
//! again, and a chart measures every title, tick label, axis label and legend entry, every
//! time it is drawn. Measured in headless Chromium at 1280×720 with Fig. 9(c) running, that
//! was most of a frame's work. The same texts come back frame after frame, so each size is
//! measured once, in the same way as before, and kept. The charts therefore draw exactly as
//! before. Their font is the generic sans-serif, which is never downloaded, so a size measured
//! at the first frame stays true.

use std::cell::RefCell;

use plotters::prelude::DrawingBackend;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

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

/// plotters' canvas backend, with text sizes remembered (see the module's documentation).
pub struct MeasuredCanvas(CanvasBackend);

impl MeasuredCanvas {
    /// The backend of `canvas`, or `None` if it has no 2D context.
    pub fn new(canvas: HtmlCanvasElement) -> Option<Self> {
        CanvasBackend::with_canvas_object(canvas).map(Self)
    }
}

type Failure = DrawingErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>;

impl DrawingBackend for MeasuredCanvas {
    type ErrorType = <CanvasBackend as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.0.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), Failure> {
        self.0.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), Failure> {
        self.0.present()
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), Failure> {
        self.0.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), Failure> {
        self.0.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), Failure> {
        self.0.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), Failure> {
        self.0.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), Failure> {
        self.0.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), Failure> {
        self.0.fill_polygon(vert, style)
    }

    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), Failure> {
        self.0.draw_text(text, style, pos)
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
        let size = self.0.estimate_text_size(text, style)?;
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
        self.0.blit_bitmap(pos, size, src)
    }
}
