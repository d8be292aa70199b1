// @ts-check
// The messages of the catalog in force (pure: node's tests give it English's catalog).
// web/lib/i18n.js loads the catalog of the language shown and sets it here before any other
// module of the page runs; a module asks for its texts when it shows them, not when it loads.

/** @typedef {Record<string, string>} Catalog */

/** @type {Catalog} */
let catalog = {};

/** Sets the catalog in force. @param {Catalog} c */
export function setCatalog(c) { catalog = c; }

/** The catalog in force as JSON: what each wasm module's texts come from (`set_catalog`). */
export function catalogJson() { return JSON.stringify(catalog); }

/**
 * A message, its `{name}` placeholders filled from `args`. A key the catalog lacks shows as
 * itself (the tests look for one on every screen).
 * @param {string} key
 * @param {Record<string, string | number>} [args]
 */
export function t(key, args) {
  const message = catalog[key] ?? key;
  if (!args) return message;
  return message.replace(/\{(\w+)\}/g, (whole, name) => (Object.hasOwn(args, name) ? String(args[name]) : whole));
}

/** What a thrown value says: an error's message, or the value itself. @param {unknown} e */
export function errorText(e) { return e instanceof Error ? e.message : String(e); }

/**
 * A list in words, from the catalog's joiners: "a", "a and b", "a, b and c".
 * @param {string[]} items
 */
export function listText(items) {
  if (items.length <= 1) return items.join('');
  return t('list.last', { rest: items.slice(0, -1).join(t('list.comma')), last: items[items.length - 1] });
}
