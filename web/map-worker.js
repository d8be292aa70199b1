// @ts-check
// One of the α-β map's Web Workers (web/panels/map-workers.js starts one per core): its own
// instance of the on-demand module, given the compiled module and the glue (its address, or
// from the single file its text) by the page when the stability lab first comes into view. It
// runs the cells it is handed, a few at a time, and sends back their behaviours; it stays for
// the next map. A classic worker: a page opened from file:// cannot start
// a module worker, nor can a worker there import a blob: the page made, only one of its own.

/** @type {any} */
const scope = self;
/** @type {any} */
let model = null;

scope.onmessage = async (/** @type {MessageEvent} */ e) => {
  const d = e.data;
  try {
    if (d.glue || d.glueText) {
      model = await import(d.glue || URL.createObjectURL(new Blob([d.glueText], { type: 'text/javascript' })));
      await model.default({ module_or_path: d.module });
      model.set_catalog(d.catalog);
      scope.postMessage({ ready: true });
      return;
    }
    // Each map's first cells bring the page's catalog: its language may have changed since.
    if (d.catalog) model.set_catalog(d.catalog);
    const out = d.cells.map((/** @type {number[]} */ [k, a, b]) => [k, model.map_cell_behaviour(d.settings, a, b)]);
    scope.postMessage({ out });
  } catch (err) {
    scope.postMessage({ error: err instanceof Error ? err.message : String(err) });
  }
};
