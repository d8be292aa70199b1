// @ts-check
// The hand: a pointer (mouse, finger, pen) dragging on a scene's canvas, or the arrow keys on
// the focused canvas. One piece of code for the winch and the arm; the model hit-tests.

/**
 * What a scene's model takes from the hand.
 * @typedef {object} Hand
 * @property {(x: number, y: number) => boolean} grab a press or a move at canvas pixels: true
 *   when it holds something
 * @property {() => void} release
 * @property {(dx: number, dy: number) => void} push the held arrows: right and up positive
 * @property {string[]} arrows the arrow keys it takes (the winch only Up and Down)
 */

/**
 * Wires the hand on `canvas`; `hand()` is the model's, or null while none is loaded.
 * @param {HTMLCanvasElement} canvas
 * @param {() => Hand | null} hand
 * @returns {() => boolean} whether the hand is on the scene now (the clock keeps drawing)
 */
export function wireHand(canvas, hand) {
  let dragging = false;
  /** @type {Set<string>} */
  const keys = new Set();
  /** @param {PointerEvent} ev */
  const at = (ev) => {
    const r = canvas.getBoundingClientRect();
    return hand()?.grab(ev.clientX - r.left, ev.clientY - r.top) ?? false;
  };
  canvas.addEventListener('pointerdown', (ev) => {
    if (!at(ev)) return;
    dragging = true;
    canvas.setPointerCapture(ev.pointerId);
    ev.preventDefault();
  });
  canvas.addEventListener('pointermove', (ev) => { if (dragging) at(ev); });
  const letGo = () => { if (dragging) { dragging = false; hand()?.release(); } };
  canvas.addEventListener('pointerup', letGo);
  canvas.addEventListener('pointercancel', letGo);
  const push = () => {
    const dx = (keys.has('ArrowRight') ? 1 : 0) - (keys.has('ArrowLeft') ? 1 : 0);
    const dy = (keys.has('ArrowUp') ? 1 : 0) - (keys.has('ArrowDown') ? 1 : 0);
    if (dx === 0 && dy === 0) hand()?.release(); else hand()?.push(dx, dy);
  };
  canvas.addEventListener('keydown', (ev) => {
    if (!hand()?.arrows.includes(ev.key)) return;
    ev.preventDefault();
    if (!keys.has(ev.key)) { keys.add(ev.key); push(); }
  });
  canvas.addEventListener('keyup', (ev) => { if (keys.delete(ev.key)) push(); });
  canvas.addEventListener('blur', () => { if (keys.size) { keys.clear(); hand()?.release(); } });
  return () => dragging || keys.size > 0;
}
