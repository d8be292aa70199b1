// The page's ES modules (web/main.js and what it imports, the main module's wasm-bindgen glue
// included) as one ES module on stdout, by esbuild: `node bundle.mjs ENTRY WASM_NAME`.
// The glue's default wasm name becomes the build's hashed WASM_NAME (the page passes its
// compiled module anyway; the default is never fetched, but it names a file that exists).
// Deterministic: the same sources give the same bytes, so the hashed names stay content hashes.
import { readFile } from 'node:fs/promises';
import { build } from 'esbuild';

const [entry, wasmName] = process.argv.slice(2);
if (!entry || !wasmName) {
  console.error('usage: node bundle.mjs ENTRY WASM_NAME');
  process.exit(2);
}
const DEFAULT_WASM = "'power_assist_web_main_bg.wasm'";

const hashedWasm = {
  name: 'hashed-wasm-name',
  setup(b) {
    b.onLoad({ filter: /[\\/]pkg[\\/]power_assist_web_main\.js$/ }, async (args) => {
      const text = await readFile(args.path, 'utf8');
      const parts = text.split(DEFAULT_WASM);
      if (parts.length !== 2) throw new Error(`${args.path} names ${DEFAULT_WASM} ${parts.length - 1} times, not once`);
      return { contents: parts.join(`'${wasmName}'`), loader: 'js' };
    });
  },
};

const result = await build({
  entryPoints: [entry],
  bundle: true,
  format: 'esm',
  platform: 'browser',
  target: 'es2022',
  charset: 'utf8',
  legalComments: 'none',
  write: false,
  logLevel: 'warning',
  plugins: [hashedWasm],
});
process.stdout.write(result.outputFiles[0].text);
