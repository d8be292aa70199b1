// @ts-check
// The block diagram (issue 27): the loop of Fig. 5 as the model runs it. Each wire is a probe
// (a click, a tap, or Enter/Space on it puts its signal on the scope below, up to four), each
// block shows its parameters and its output's live value, and a block with a ✎ edits the Lab's
// own controls in place. Every number is the model's (`Lab.probe_values`, `Lab.draw_probes`):
// this file formats and places them only.
import { decode } from '../boundary.js';
import { $, canvas, sizeCanvas } from '../lib/dom.js';
import { fmt } from '../lib/format.js';
import { errorText, t } from '../lib/messages.js';
import { app, KEYS, store, stored } from '../state.js';

/** @typedef {import('../boundary.js').Diagram} Diagram */

let visible = false;
/** @type {Diagram | null} */
let diagram = null;
let revision = -1;

const svg = () => $('block-diagram');
/** @param {string} name */
const wireOf = (name) => /** @type {SVGGElement | null} */ (svg().querySelector(`[data-probe="${name}"]`));

/**
 * `text` into an SVG text node with its subscripts lowered (`F_b` reads F with a subscript b):
 * never a raw underscore before a student.
 * @param {Element} node
 * @param {string} text
 */
function svgText(node, text) {
  const parts = text.split(/_([A-Za-z0-9/,]+)/);
  node.replaceChildren(...parts.map((p, i) => {
    if (i % 2 === 0) return document.createTextNode(p);
    const sub = document.createElementNS('http://www.w3.org/2000/svg', 'tspan');
    sub.setAttribute('class', 'sub');
    sub.setAttribute('baseline-shift', 'sub');
    sub.textContent = p;
    return sub;
  }));
}

/** The scope's probes, as the model holds them. @returns {string[]} */
const shownProbes = () => (diagram ? diagram.shown : []);

/** The diagram for the law in force: which wires it has, the blocks' parameters. */
function refresh() {
  /** @type {Diagram} */
  const d = decode(app.lab.diagram_json());
  diagram = d;
  svg().dataset.law = d.law;
  for (const p of d.probes) wireOf(p.name)?.setAttribute('display', p.applies ? 'inline' : 'none');
  for (const [block, text] of Object.entries(d.params)) {
    const node = svg().querySelector(`[data-param="${block}"]`);
    if (node) svgText(node, text);
  }
  const shown = d.shown;
  const plot = $('probe-plot');
  plot.dataset.probes = shown.join(' ');
  // A chart for each quantity on the scope, each tall enough to read (a phone's legend takes
  // lines of its own).
  // The scope's height is the stylesheet's, a chart's for each kind of probe on it.
  plot.style.setProperty('--charts', String(Math.max(1, new Set(shown.map((n) => d.probes.find((p) => p.name === n)?.chart)).size)));
  for (const g of svg().querySelectorAll('[data-probe]')) {
    const k = shown.indexOf(/** @type {string} */ (/** @type {SVGElement} */ (g).dataset.probe));
    g.setAttribute('aria-pressed', String(k >= 0));
    if (k >= 0) g.setAttribute('data-trace', String(k)); else g.removeAttribute('data-trace');
  }
  nameButtons();
  $('probe-status').textContent = shown.length === 0 ? t('diagram.none-shown')
    : t('diagram.shown', { probes: shown.map((n) => t(`probe.${n}`)).join(t('diagram.joiner')), left: d.max - shown.length });
}

/** Puts `names` on the scope: the model refuses a wrong list by name, then nothing changes. @param {string[]} names */
function setProbes(names) {
  try {
    app.lab.set_probes(names.join(' '));
  } catch (e) {
    $('probe-status').textContent = errorText(e);
    return;
  }
  store(KEYS.probes, names.join(' '));
  refresh();
}

/** A probe clicked, tapped or pressed: on the scope, or off it. @param {string} name */
function toggle(name) {
  const shown = shownProbes();
  if (shown.includes(name)) { setProbes(shown.filter((n) => n !== name)); return; }
  const max = diagram?.max ?? 0;
  if (shown.length >= max) {
    $('probe-status').textContent = t('diagram.full', { max });
    return;
  }
  setProbes([...shown, name]);
}

/**
 * Each button's name: what it is (its `data-i18n-name`, a catalog key), then what it shows
 * (its symbol and value), so that the name holds the visible text (a screen reader's user and
 * a voice user say the same thing).
 */
function nameButtons() {
  for (const g of svg().querySelectorAll('[data-i18n-name]')) {
    const seen = (g.textContent ?? '').replace(/✎/g, '').replace(/\s+/g, ' ').trim();
    const name = `${t(/** @type {string} */ (g.getAttribute('data-i18n-name')))}: ${seen}`;
    if (g.getAttribute('aria-label') !== name) g.setAttribute('aria-label', name);
  }
}

/** The live values: each probe's on its wire, each block's output in the block. */
function showValues() {
  if (!diagram) return;
  const values = app.lab.probe_values();
  diagram.probes.forEach((p, i) => {
    const text = `${fmt(values[i], 3)} ${p.unit}`;
    for (const node of svg().querySelectorAll(`[data-value-of="${p.name}"]`)) node.textContent = node.classList.contains('probe-value') ? fmt(values[i], 3) : text;
  });
  nameButtons();
}

/** The block's editor, in place over it: the Lab's own controls for its parameters. @param {SVGGElement} block */
function openEditor(block) {
  if (!diagram) return;
  const name = /** @type {string} */ (block.dataset.edit);
  // The Lab's controls the block edits: its `data-controls`, the law's for the law in force.
  const keys = (block.getAttribute(name === 'law' ? `data-controls-${diagram.law}` : 'data-controls') ?? '').split(' ').filter(Boolean);
  const editor = $('block-editor');
  $('block-editor-title').textContent = t(`page.diagram.block-${name}`);
  const fields = keys.map((key) => {
    const main = /** @type {HTMLInputElement} */ (document.querySelector(`#controls [data-key="${key}"]`));
    const mine = /** @type {HTMLInputElement} */ (main.cloneNode(false));
    mine.id = `block-edit-${key}`;
    mine.removeAttribute('data-key');
    if (main.type === 'checkbox') mine.checked = main.checked; else mine.value = main.value;
    const label = document.createElement('label');
    label.htmlFor = mine.id;
    label.textContent = (main.type === 'checkbox' ? main.closest('label')?.textContent : document.querySelector(`label[for="${main.id}"]`)?.textContent)?.trim() ?? key;
    const out = document.createElement('output');
    out.htmlFor.add(mine.id);
    out.textContent = main.type === 'checkbox' ? '' : mine.value;
    mine.addEventListener('input', () => {
      if (main.type === 'checkbox') main.checked = mine.checked; else main.value = mine.value;
      out.textContent = main.type === 'checkbox' ? '' : mine.value;
      main.dispatchEvent(new Event('input'));
    });
    const row = document.createElement('div');
    row.className = 'block-edit-row';
    row.append(label, mine, out);
    return row;
  });
  $('block-editor-fields').replaceChildren(...(fields.length ? fields : [document.createTextNode(t('diagram.nothing-to-edit'))]));
  const at = block.getBoundingClientRect();
  const host = $('diagram-panel').getBoundingClientRect();
  editor.hidden = false;
  // Over the block, inside the panel (its width is known once it shows).
  editor.style.left = `${Math.max(0, Math.min(at.left - host.left, host.width - editor.offsetWidth))}px`;
  editor.style.top = `${at.bottom - host.top + 4}px`;
  editor.dataset.block = name;
  /** @type {HTMLElement | null} */ (editor.querySelector('input'))?.focus();
}

function closeEditor() {
  const editor = $('block-editor');
  if (editor.hidden) return;
  editor.hidden = true;
  /** @type {SVGGElement | null} */ (svg().querySelector(`[data-edit="${editor.dataset.block}"]`))?.focus();
}

/** Enter or Space on a focused diagram element, as a click. @param {Element} node @param {() => void} act */
function pressable(node, act) {
  node.addEventListener('click', act);
  node.addEventListener('keydown', (ev) => {
    const k = /** @type {KeyboardEvent} */ (ev).key;
    if (k === 'Enter' || k === ' ') { ev.preventDefault(); act(); }
  });
}

export function wireDiagram() {
  for (const g of svg().querySelectorAll('[data-probe]')) pressable(g, () => toggle(/** @type {string} */ (/** @type {SVGElement} */ (g).dataset.probe)));
  for (const g of svg().querySelectorAll('[data-edit]')) pressable(g, () => openEditor(/** @type {SVGGElement} */ (g)));
  $('block-editor-close').addEventListener('click', closeEditor);
  $('block-editor').addEventListener('keydown', (ev) => { if (ev.key === 'Escape') { ev.preventDefault(); closeEditor(); } });
  $('probe-clear').addEventListener('click', () => setProbes([]));
  const saved = stored(KEYS.probes);
  if (saved) { try { app.lab.set_probes(saved); } catch (_) { /* a list from an older page: the scope starts empty */ } }
  new IntersectionObserver((entries) => { visible = entries.some((e) => e.isIntersecting); }).observe($('diagram-panel'));
  refresh();
}

/** The diagram's frame: its numbers every sixth frame, the scope when `draw`, only on screen. @param {boolean} draw */
export function renderDiagram(draw) {
  if (!visible) return;
  if (app.lab.settings_revision() !== revision) { revision = app.lab.settings_revision(); refresh(); }
  if (app.frame % 6 === 0) showValues();
  if (draw) {
    const c = canvas('probe-plot');
    try {
      app.lab.draw_probes(c, sizeCanvas(c));
    } catch (e) {
      $('probe-status').textContent = errorText(e);
    }
  }
}

