// @ts-check
// The α-β map's cells on every core (issue 26): one Web Worker per core the browser reports
// (at least 2), each with its own instance of the on-demand module; the cells are handed out
// a few at a time, two handfuls in flight per worker, and drawn as they come back. The main
// thread only draws; on a 2-core machine the workers and the page share the cores, and the
// frames slow while the map runs (docs/performance.md). Stop ends every worker at once.
import { catalogJson } from '../lib/messages.js';
import { app } from '../state.js';

/** Cells per message: about 20 ms of work in a worker (5 ms a cell), so the map fills in
 * smoothly. */
const CHUNK = 4;

/** The worker's script: the single file's text block (run from a blob), else its file. */
function workerUrl() {
  const inline = document.getElementById('map-worker-inline');
  if (inline) return URL.createObjectURL(new Blob([inline.textContent ?? ''], { type: 'text/javascript' }));
  const meta = /** @type {HTMLMetaElement} */ (document.querySelector('meta[name="power-assist-build"]'));
  return new URL(meta.dataset.mapWorker ?? 'map-worker.js', document.baseURI).href;
}

/** How many workers: the cores the browser reports, at least 2. */
const workerCount = () => Math.max(2, navigator.hardwareConcurrency || 2);

/**
 * Runs every cell of the map `drawing` has started (`map_start`) on workers, calling
 * `progress(done, total)` after each handful arrives. `done` resolves true when every cell is
 * in, false when stopped; it rejects when a worker cannot start or fails (the caller then
 * runs the cells between frames, as without workers).
 * @param {import('../boundary.js').StabilityDrawing} drawing
 * @param {string} settings the page's settings JSON
 * @param {(done: number, total: number) => void} progress
 */
export function mapOnWorkers(drawing, settings, progress) {
  const total = drawing.map_cell_count();
  /** @type {Worker[]} */
  const workers = [];
  let next = 0;
  let done = 0;
  let over = false;
  /** @type {(v: boolean) => void} */
  let settle = () => {};
  /** @type {string[]} */
  const blobs = [];
  const end = () => {
    over = true;
    for (const w of workers) w.terminate();
    for (const b of blobs) URL.revokeObjectURL(b);
  };
  const finished = new Promise((resolve, reject) => {
    settle = (v) => { if (!over) { end(); resolve(v); } };
    const fail = (/** @type {string} */ why) => { if (!over) { end(); reject(new Error(why)); } };
    /** @param {Worker} w */
    const give = (w) => {
      const cells = [];
      for (; cells.length < CHUNK && next < total; next += 1) {
        const [a, b] = drawing.map_point(next);
        cells.push([next, a, b]);
      }
      if (cells.length) w.postMessage({ cells, settings });
    };
    if (total === 0) { settle(true); return; }
    const url = workerUrl();
    if (url.startsWith('blob:')) blobs.push(url);
    for (let i = 0; i < Math.min(workerCount(), Math.ceil(total / CHUNK)); i += 1) {
      const w = new Worker(url);
      workers.push(w);
      w.onerror = (e) => fail(e.message || 'a map worker failed to start');
      w.onmessage = (e) => {
        if (over) return;
        const d = e.data;
        if (d.error) { fail(d.error); return; }
        if (d.ready) { give(w); give(w); return; }
        for (const [k, name] of d.out) drawing.map_put(k, name);
        done += d.out.length;
        progress(done, total);
        if (done === total) settle(true);
        else give(w);
      };
      w.postMessage({ ...app.extraGlue, module: app.extraModule, catalog: catalogJson() });
    }
  });
  return { stop: () => settle(false), finished };
}
