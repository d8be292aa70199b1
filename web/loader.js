// @ts-check
// Loads the page's two wasm modules: the first (web/pkg: the winch, its plots, the stability
// lab) before the page starts; the second (web/pkg-on-demand: the Arm screen and the estimators)
// when one of them first shows. A module of another build than the page is refused.
import init, { Lab, set_catalog } from './pkg/power_assist_web_main.js';
import { $ } from './lib/dom.js';
import { catalogJson, errorText, t } from './lib/messages.js';
import { app, wake } from './state.js';

// Which build this page is: `cargo xtask dist` writes the label (version from Cargo.toml and the
// git commit) into the page and into a custom section of the wasm; a mismatch is refused.
const buildMeta = /** @type {HTMLMetaElement} */ (document.querySelector('meta[name="power-assist-build"]'));
export const BUILD = { label: buildMeta.content, date: buildMeta.dataset.date ?? '' };

/** The build that produced an exported file, in its first line (CSV) or a "build" field (JSON). */
export const buildLine = () => `Power Assist Lab ${BUILD.label}`;

/** The single-file page carries its wasm as base64 in a data block. @param {string} id */
function inlineBytes(id) {
  const holder = document.getElementById(id);
  if (!holder) return null;
  const bin = atob((holder.textContent ?? '').trim());
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

/**
 * A wasm module of this build, compiled: from the single file's base64, else fetched.
 * @param {string} inlineId
 * @param {string} path
 */
async function compileWasm(inlineId, path) {
  const bytes = inlineBytes(inlineId);
  let module;
  if (bytes) module = await WebAssembly.compile(bytes);
  else {
    const url = new URL(path, document.baseURI);
    try { module = await WebAssembly.compileStreaming(fetch(url)); } catch (_) {
      // A host that serves .wasm without application/wasm: compile from the bytes instead.
      const r = await fetch(url);
      if (!r.ok) throw new Error(t('loader.model-missing', { path: url.pathname, status: r.status }));
      module = await WebAssembly.compile(await r.arrayBuffer());
    }
  }
  const section = WebAssembly.Module.customSections(module, 'power-assist-build')[0];
  const built = section ? new TextDecoder().decode(section) : 'dev';
  if (built !== BUILD.label) {
    throw new Error(t('loader.other-build', { page: BUILD.label, model: built }));
  }
  return module;
}

/** The message of a browser without WebAssembly. */
const noWasm = () => t('loader.no-wasm');

/** A page that cannot run keeps no live-looking controls (Reset all stays: the way out). */
function disableControls() {
  for (const c of /** @type {NodeListOf<HTMLButtonElement | HTMLInputElement | HTMLSelectElement>} */ (document.querySelectorAll('button, input, select'))) {
    if (c.id !== 'reset-all') c.disabled = true;
  }
  document.body.dataset.failed = 'true';
}

/** The first module, before anything else runs; a failure says why on the page. */
export async function loadModel() {
  let module;
  try {
    // A browser with WebAssembly turned off (a hardened school policy disables the JIT, and
    // WebAssembly with it) is told what to do, in plain words.
    if (typeof WebAssembly === 'undefined') throw new Error(noWasm());
    module = await compileWasm('wasm-inline', buildMeta.dataset.wasm ?? '');
  } catch (e) {
    $('panic').textContent = e instanceof Error && e.message === noWasm() ? noWasm() : t('loader.cannot-run', { reason: errorText(e) });
    $('panic').hidden = false;
    disableControls();
    throw e;
  }
  await init({ module_or_path: module });
  set_catalog(catalogJson());
  $('build-label').textContent = BUILD.label === 'dev' ? t('page.build-label')
    : BUILD.date ? t('loader.build-dated', { label: BUILD.label, date: BUILD.date }) : t('loader.build', { label: BUILD.label });
}

/** @type {Promise<void> | null} */
let extraLoading = null;

/**
 * Loads the on-demand module once (a failed load is tried again next time); `status` names the
 * element that shows the progress.
 * @param {string} status
 * @param {{ loading: string, failed: (reason: string) => string }} says what the status shows
 * @returns {Promise<import('./boundary.js').Extra>}
 */
export function loadExtra(status, says) {
  $(status).textContent = says.loading;
  extraLoading ??= (async () => {
    const glue = document.getElementById('extra-glue-inline');
    const url = glue ? URL.createObjectURL(new Blob([glue.textContent ?? ''], { type: 'text/javascript' }))
      : new URL(buildMeta.dataset.extraGlue ?? '', document.baseURI).href;
    const [m, module] = await Promise.all([import(url), compileWasm('extra-wasm-inline', buildMeta.dataset.extraWasm ?? '')]);
    await m.default({ module_or_path: module });
    m.set_catalog(catalogJson());
    m.set_chart_text_scale(chartTextScale());
    app.extraModule = module;
    // The map's workers load the glue too: by its address, or from the single file its text
    // (a worker there imports only a blob: of its own).
    app.extraGlue = glue ? { glueText: glue.textContent ?? '' } : { glue: url };
    app.extra = m;
  })().catch((e) => { extraLoading = null; throw e; });
  return extraLoading.then(() => {
    $(status).textContent = '';
    return /** @type {import('./boundary.js').Extra} */ (app.extra);
  }, (e) => {
    $(status).textContent = says.failed(e.message);
    throw e;
  });
}

// Present mode's larger type reaches the charts too, whose canvases draw their own text: the
// root font's growth (22 px over 17 px) is the charts' text scale, in both modules.
const baseFontPx = parseFloat(getComputedStyle(document.documentElement).fontSize);
function chartTextScale() {
  const px = parseFloat(getComputedStyle(document.documentElement).fontSize);
  return Math.min(2, Math.max(1, px / baseFontPx || 1));
}

/** The charts' text follows the page's type (present mode). */
export function applyTextScale() {
  const scale = chartTextScale();
  Lab.set_chart_text_scale(scale);
  app.extra?.set_chart_text_scale(scale);
  wake();
}
