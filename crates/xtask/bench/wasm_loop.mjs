// `cargo xtask bench-wasm`: the main module's Lab.benchmark in node (V8, the engine of
// Chromium), on the build the page serves (web/pkg/, profile wasm-release).
// usage: node wasm_loop.mjs PKG_DIR
// prints: "wasm_ms_per_simulated_s X", the median of 5 rounds of 20 calls of Lab.benchmark(1)
// (a new Fig. 7(d) loop and one simulated second each, as the native criterion bench resets
// its loop and runs one simulated second).
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const dir = path.resolve(process.argv[2]);
const glue = await import(pathToFileURL(path.join(dir, 'power_assist_web_main.js')).href);
glue.initSync({ module: fs.readFileSync(path.join(dir, 'power_assist_web_main_bg.wasm')) });
for (let i = 0; i < 20; i += 1) glue.Lab.benchmark(1); // warm-up: V8's compilation tiers
const rounds = [];
for (let round = 0; round < 5; round += 1) {
  const t0 = performance.now();
  for (let i = 0; i < 20; i += 1) glue.Lab.benchmark(1);
  rounds.push((performance.now() - t0) / 20);
}
rounds.sort((a, b) => a - b);
console.log(`wasm_ms_per_simulated_s ${rounds[2]}`);
