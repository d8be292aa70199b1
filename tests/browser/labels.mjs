// The chart and scene labels a page draws, read back as boxes (issue 24's projector check):
// every fillText on a canvas, unrotated, with its measured box in the canvas's pixels.
// `recordLabels(context)` before the page loads; `labelsNow(page, redraw)` draws (after
// `redraw`, what makes a chart that draws on a change draw again) and returns
// { canvasId: { width, height, boxes: [{ text, x0, x1, y0, y1 }] } }.
export async function recordLabels(context) {
  await context.addInitScript(() => {
    const fill = CanvasRenderingContext2D.prototype.fillText;
    const rect = CanvasRenderingContext2D.prototype.fillRect;
    window.__labels = null;
    // A fill of the whole canvas starts a new drawing of it: only its last drawing counts.
    CanvasRenderingContext2D.prototype.fillRect = function clear(x, y, w, h) {
      const t = this.getTransform();
      const c = window.__labels?.[this.canvas.id];
      if (c && t.a * x + t.e <= 0 && t.d * y + t.f <= 0 && t.a * w >= this.canvas.width && t.d * h >= this.canvas.height) c.boxes = [];
      return rect.call(this, x, y, w, h);
    };
    CanvasRenderingContext2D.prototype.fillText = function record(text, x, y, maxWidth) {
      const id = this.canvas.id;
      const t = this.getTransform();
      if (window.__labels && id && t.b === 0 && t.c === 0 && String(text).trim()) {
        const m = this.measureText(text);
        const box = {
          text: String(text),
          x0: t.a * (x - m.actualBoundingBoxLeft) + t.e,
          x1: t.a * (x + m.actualBoundingBoxRight) + t.e,
          y0: t.d * (y - m.actualBoundingBoxAscent) + t.f,
          y1: t.d * (y + m.actualBoundingBoxDescent) + t.f,
        };
        const c = window.__labels[id] ?? (window.__labels[id] = { width: this.canvas.width, height: this.canvas.height, boxes: [] });
        c.boxes.push(box);
      }
      return maxWidth === undefined ? fill.call(this, text, x, y) : fill.call(this, text, x, y, maxWidth);
    };
  });
}

export async function labelsNow(page, redraw = async () => {}) {
  await page.evaluate(() => { window.__labels = {}; });
  await redraw();
  await page.mouse.move(3, 3);
  await page.mouse.move(4, 4);
  await page.waitForTimeout(700);
  return page.evaluate(() => { const l = window.__labels; window.__labels = null; return l; });
}

/** The pairs of labels that overlap (by more than `slack` px each way) and the labels outside their canvas. */
export function labelFaults(labels, slack = 1) {
  const faults = [];
  for (const [id, c] of Object.entries(labels)) {
    const seen = new Set();
    const boxes = c.boxes.filter((b) => {
      const k = `${b.text}@${Math.round(b.x0)},${Math.round(b.y0)}`;
      if (seen.has(k)) return false;
      seen.add(k);
      return true;
    });
    for (const b of boxes) {
      if (b.x0 < -slack || b.y0 < -slack || b.x1 > c.width + slack || b.y1 > c.height + slack) {
        faults.push(`${id}: "${b.text}" leaves the canvas (${Math.round(b.x0)}..${Math.round(b.x1)} × ${Math.round(b.y0)}..${Math.round(b.y1)} in ${c.width} × ${c.height})`);
      }
    }
    for (let i = 0; i < boxes.length; i += 1) {
      for (let j = i + 1; j < boxes.length; j += 1) {
        const a = boxes[i];
        const b = boxes[j];
        const w = Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0);
        const h = Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0);
        if (w > slack && h > slack) faults.push(`${id}: "${a.text}" and "${b.text}" overlap by ${Math.round(w)} × ${Math.round(h)} px`);
      }
    }
  }
  return faults;
}
