// @ts-check
// The α-β map's cells on every core (issue 26): one Web Worker per core the browser reports
// (at least 2), each with its own instance of the on-demand module; the cells are handed out
// a few at a time, two handfuls in flight per worker, and drawn as they come back. The main
// thread only draws; on a 2-core machine the workers and the page share the cores, and the
// frames slow while the map runs (docs/performance.md). The workers start when the stability
// lab first comes into view (`warmMapWorkers`), so that a map does not wait for them to load
// the module, and stay for the next map. Stop ends every worker at once; the next map starts
// new ones.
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
 * One warm worker: whether its module is loaded, and the map it works for (its handlers).
 * @typedef {{ w: Worker, ready: boolean, job: { start: () => void, message: (d: any) => void, fail: (why: string) => void } | null }} Warm
 */

/** @type {{ workers: Warm[], blob: string | null } | null} */
let pool = null;

/** Ends every worker of the pool; the next map starts new ones. */
function endPool() {
  if (!pool) return;
  for (const p of pool.workers) p.w.terminate();
  if (pool.blob) URL.revokeObjectURL(pool.blob);
  pool = null;
}

/**
 * Starts the workers, each loading the on-demand module, if they are not running yet and the
 * module is loaded (`loadExtra`). Nothing where the browser has no workers.
 */
export function warmMapWorkers() {
  if (pool || typeof Worker === 'undefined' || !app.extraModule) return;
  const url = workerUrl();
  const started = { workers: /** @type {Warm[]} */ ([]), blob: url.startsWith('blob:') ? url : null };
  pool = started;
  for (let i = 0; i < workerCount(); i += 1) {
    /** @type {Warm} */
    const p = { w: new Worker(url), ready: false, job: null };
    // A worker that cannot start fails its map, or, before any, ends the pool.
    const broken = (/** @type {string} */ why) => {
      if (p.job) p.job.fail(why);
      else if (pool === started) endPool();
    };
    p.w.onerror = (e) => broken(e.message || 'a map worker failed to start');
    p.w.onmessage = (e) => {
      const d = e.data;
      if (d.ready) {
        p.ready = true;
        p.job?.start();
      } else if (!p.ready) broken(d.error ?? 'a map worker failed to start');
      else p.job?.message(d);
    };
    p.w.postMessage({ ...app.extraGlue, module: app.extraModule, catalog: catalogJson() });
    started.workers.push(p);
  }
}

/**
 * Runs every cell of the map `drawing` has started (`map_start`) on the workers, calling
 * `progress(done, total)` after each handful arrives. `done` resolves true when every cell is
 * in, false when stopped; it rejects when a worker cannot start or fails (the caller then
 * runs the cells between frames, as without workers).
 * @param {import('../boundary.js').StabilityDrawing} drawing
 * @param {string} settings the page's settings JSON
 * @param {(done: number, total: number) => void} progress
 */
export function mapOnWorkers(drawing, settings, progress) {
  const total = drawing.map_cell_count();
  let next = 0;
  let done = 0;
  let over = false;
  /** @type {(v: boolean) => void} */
  let settle = () => {};
  warmMapWorkers();
  const workers = pool?.workers ?? [];
  // The catalog goes with each map's first cells: the language may have changed since.
  const catalog = catalogJson();
  const finished = new Promise((resolve, reject) => {
    const leave = () => { over = true; for (const p of workers) p.job = null; };
    settle = (v) => {
      if (over) return;
      leave();
      // A stopped map's workers are still running their cells: only ending them stops them.
      if (!v) endPool();
      resolve(v);
    };
    const fail = (/** @type {string} */ why) => { if (!over) { leave(); endPool(); reject(new Error(why)); } };
    if (total === 0) { settle(true); return; }
    if (!workers.length) { fail('no map workers'); return; }
    for (const p of workers) {
      let first = true;
      const give = () => {
        const cells = [];
        for (; cells.length < CHUNK && next < total; next += 1) {
          const [a, b] = drawing.map_point(next);
          cells.push([next, a, b]);
        }
        if (!cells.length) return;
        p.w.postMessage(first ? { cells, settings, catalog } : { cells, settings });
        first = false;
      };
      p.job = {
        start: () => { give(); give(); },
        message: (d) => {
          if (over) return;
          if (d.error) { fail(d.error); return; }
          for (const [k, name] of d.out) drawing.map_put(k, name);
          done += d.out.length;
          progress(done, total);
          if (done === total) settle(true);
          else give();
        },
        fail,
      };
      if (p.ready) p.job.start();
    }
  });
  return { stop: () => settle(false), finished };
}
