// @ts-check
// Small DOM helpers shared by every module.
import { subscriptParts } from './format.js';
import { t } from './messages.js';

/**
 * The element of an id the page has (index.html), typed as the caller expects it. A missing
 * one throws, naming the id, instead of failing later on null.
 * @template {HTMLElement} [T=HTMLElement]
 * @param {string} id
 * @returns {T}
 */
export function $(id) {
  const e = document.getElementById(id);
  if (!e) throw new Error(`the page has no element #${id}`);
  return /** @type {T} */ (e);
}

/** @param {string} id @returns {HTMLInputElement} */
export const input = (id) => $(id);

/** @param {string} id @returns {HTMLSelectElement} */
export const select = (id) => $(id);

/** @param {string} id @returns {HTMLCanvasElement} */
export const canvas = (id) => $(id);

/** @param {string} id @returns {HTMLButtonElement} */
export const button = (id) => $(id);

/**
 * Nodes for a text with its subscripts typeset (`T_o` becomes T<sub>o</sub>): never raw
 * underscores before a student. Built as nodes, never as HTML.
 * @param {string} text
 * @returns {(string | HTMLElement)[]}
 */
export function typeset(text) {
  return subscriptParts(text).map((p) => (p.sub ? el('sub', p.text) : p.text));
}

/**
 * A new element with its text and class.
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} [text]
 * @param {string} [cls]
 * @returns {HTMLElementTagNameMap[K]}
 */
export function el(tag, text, cls) {
  const e = document.createElement(tag);
  if (text) e.append(...typeset(text));
  if (cls) e.className = cls;
  return e;
}

/**
 * A table cell with its text, a header's scope when given.
 * @param {'th' | 'td'} tag
 * @param {string} text
 * @param {string} [scope]
 */
export function cell(tag, text, scope) {
  const c = el(tag, text);
  if (scope && c instanceof HTMLTableCellElement) c.scope = scope;
  return c;
}

/** A button of the page's kind (never a form's submit). @param {string} text @param {string} [id] */
export function plainButton(text, id) {
  const b = el('button', text);
  b.type = 'button';
  if (id) b.id = id;
  return b;
}

/**
 * Saves `text` as a file the browser downloads.
 * @param {string} name
 * @param {string} type
 * @param {string} text
 */
export function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = el('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
  // Inside another page (a course platform's frame), a sandbox without allow-downloads drops
  // the file without a word, and nothing here can tell: the student is told what to ask for.
  if (window.self !== window.top) {
    const m = document.getElementById('message');
    if (m) m.textContent = t('dom.download-in-frame', { name });
  }
}

/**
 * The device pixel ratio the canvases are drawn at: the screen's, at most 16 (what the model
 * draws at; a browser zoomed to 500 % on a dense screen reports more, and a refused ratio
 * once stopped the simulator until a reload).
 */
export const pixelRatio = () => Math.min(16, window.devicePixelRatio || 1);

/**
 * Sizes a canvas's pixels to its box on screen, at least one CSS pixel each way (a box of a
 * third of a pixel, in a layout squeezed to nothing, made a canvas the model refuses); returns
 * the device pixel ratio it drew at.
 * @param {HTMLCanvasElement} c
 */
export function sizeCanvas(c) {
  const dpr = pixelRatio();
  const r = c.getBoundingClientRect();
  const least = Math.ceil(dpr);
  const w = Math.max(least, Math.round(r.width * dpr));
  const h = Math.max(least, Math.round(r.height * dpr));
  if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
  return dpr;
}

/**
 * Marks where the model drew named points on a canvas, as `data-<name>-x` and `-y` in CSS px
 * (the hooks a test's pointer aims at: the weight, the arm's base, link 1 and tip, the map's
 * present point). `xy` holds x, y pairs in the names' order; a point it lacks is left as it was.
 * @param {HTMLCanvasElement} c
 * @param {string[]} names
 * @param {ArrayLike<number>} xy
 */
export function markPoints(c, names, xy) {
  names.forEach((name, i) => {
    if (xy.length < 2 * i + 2) return;
    c.setAttribute(`data-${name}-x`, xy[2 * i].toFixed(1));
    c.setAttribute(`data-${name}-y`, xy[2 * i + 1].toFixed(1));
  });
}

/**
 * Writes each slider's value into the `<output>` that names it, under `root`.
 * @param {ParentNode} root
 * @param {(v: string) => string} show
 */
export function showOutputs(root, show) {
  for (const o of root.querySelectorAll('output')) {
    const target = document.getElementById(o.htmlFor.value);
    if (target instanceof HTMLInputElement) o.textContent = show(target.value);
  }
}

/**
 * Brings `from` to `to` (both elements, `to` below `from`; the same when one) into view, at
 * the viewport's top, unless all of it is in view already: a lesson shows what its task
 * needs without moving what the student already sees.
 * @param {Element} from
 * @param {Element} [to]
 */
export function reveal(from, to = from) {
  const top = from.getBoundingClientRect().top;
  const bottom = to.getBoundingClientRect().bottom;
  // The task's strip, fixed at the bottom of the screen, covers what is under it.
  const dock = document.querySelector('.lesson-dock');
  const limit = dock && !dock.contains(to) ? dock.getBoundingClientRect().top : window.innerHeight;
  if (top >= 0 && bottom <= limit) return;
  from.scrollIntoView({ block: 'start' });
}

/**
 * Writes a cue (or empty), and keeps the room of the tallest cue at this width: a cue of two or
 * three lines that came and went pushed what is below it (on a phone, a lesson's result out of
 * view) up and down under the student's eyes and finger. With `all`, every cue the model can
 * show, the room is the tallest of them from the first frame, so that even a cue's first
 * appearance moves nothing; without, the tallest shown so far. Measured again when the
 * window's width or the present mode changes.
 * @param {HTMLElement} node
 * @param {string} text
 * @param {string[]} [all]
 */
export function setCue(node, text, all = []) {
  // The window's width and the present mode's large type (read without a layout).
  const width = `${window.innerWidth} ${document.documentElement.className}`;
  const measure = node.dataset.roomFor !== width;
  if (node.textContent === text && !measure) return;
  let room = measure ? 0 : (parseFloat(node.style.minHeight) || 0);
  if (measure) {
    node.style.minHeight = '';
    node.dataset.roomFor = width;
    for (const each of all) {
      node.textContent = each;
      room = Math.max(room, node.getBoundingClientRect().height);
    }
  }
  node.textContent = text;
  room = Math.max(room, node.getBoundingClientRect().height);
  node.style.minHeight = `${room}px`;
}
