// The code's shape a maintainer can carry on (issue 22), checked so that it stays: no module of
// the page over 300 lines, the page's handles split into parts of under 300 lines, and the
// models' JSON decoded in few places. In node, no browser.
import assert from 'node:assert/strict';
import test from 'node:test';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');

/** Every file under `dir` whose name ends with `ext`, leaving out the folders in `skip`. */
function files(dir, ext, skip = []) {
  return readdirSync(dir).flatMap((name) => {
    const p = path.join(dir, name);
    if (statSync(p).isDirectory()) return skip.includes(name) ? [] : files(p, ext, skip);
    return name.endsWith(ext) ? [p] : [];
  });
}

const lines = (p) => readFileSync(p, 'utf8').split('\n').length - 1;
const rel = (p) => path.relative(ROOT, p);

// The generated wasm-bindgen glue (web/pkg*, made by the build) is not the page's code.
const pageModules = () => files(path.join(ROOT, 'web'), '.js', ['pkg', 'pkg-on-demand']);

test('no module of the page is over 300 lines', () => {
  const modules = pageModules();
  assert.ok(modules.length >= 15, `${modules.length} modules found`);
  const long = modules.filter((p) => lines(p) > 300).map((p) => `${rel(p)}: ${lines(p)}`);
  assert.deepEqual(long, []);
});

test('the page decodes the models\' JSON in at most 15 places', () => {
  const calls = pageModules().flatMap((p) => readFileSync(p, 'utf8').split('\n')
    .filter((l) => l.includes('JSON.parse(')).map((l) => `${rel(p)}: ${l.trim()}`));
  assert.ok(calls.length <= 15, calls.join('\n'));
});

test('the page\'s two handles are split into parts of under 300 lines', () => {
  const parts = ['crates/power-assist-web-main/src', 'crates/power-assist-web-on-demand/src']
    .flatMap((d) => files(path.join(ROOT, d), '.rs'));
  assert.ok(parts.length >= 20, `${parts.length} files found`);
  const long = parts.filter((p) => lines(p) >= 300).map((p) => `${rel(p)}: ${lines(p)}`);
  assert.deepEqual(long, []);
});
