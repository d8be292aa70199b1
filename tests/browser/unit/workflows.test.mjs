// The GitHub Actions workflows (.github/workflows/, the release that builds the pre-built
// copies) linted by actionlint, pinned in package.json (its WebAssembly build, which runs in
// node with no download). In node, no browser.
import assert from 'node:assert/strict';
import test from 'node:test';
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createLinter } from 'actionlint';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');
const DIR = path.join(ROOT, '.github/workflows');

test('every workflow passes actionlint', async () => {
  const lint = await createLinter();
  const files = readdirSync(DIR).filter((f) => /\.ya?ml$/.test(f));
  assert.ok(files.includes('release.yml'), `${files}`);
  for (const f of files) {
    const findings = lint(readFileSync(path.join(DIR, f), 'utf8'), `.github/workflows/${f}`);
    assert.deepEqual(findings.map((x) => `${x.file}:${x.line}:${x.column} ${x.kind}: ${x.message}`), [], f);
  }
});

test('actionlint finds what is wrong in a broken workflow (the check can fail)', async () => {
  const lint = await createLinter();
  const broken = 'on: push\njobs:\n  a:\n    runs-on: ubuntu-latest\n    steps:\n      - run: echo ${{ github.nosuchthing }}\n      - uses: actions/checkout@v4\n        with:\n          fetch-depth: zero\n';
  const kinds = lint(broken, 'broken.yml').map((x) => x.kind);
  assert.ok(kinds.length >= 1, `${kinds}`);
});
