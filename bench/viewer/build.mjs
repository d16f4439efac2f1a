// Bundles src/viewer.js with three.js into one minified IIFE for inlining
// into the page that `skillseq viewer` writes.
// Usage: node build.mjs OUTFILE   (CMake passes BUILD_DIR/viewer/viewer.bundle.js)
import { build } from 'esbuild';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
if (process.argv.length !== 3) {
  console.error('usage: node build.mjs OUTFILE');
  process.exit(2);
}
const outfile = resolve(process.argv[2]);

await build({
  entryPoints: [resolve(here, 'src/viewer.js')],
  absWorkingDir: here,
  bundle: true,
  format: 'iife',
  platform: 'browser',
  target: ['es2020'],
  minify: true,
  legalComments: 'inline',
  charset: 'utf8',
  outfile,
  logLevel: 'warning',
});
console.log(`viewer bundle: ${outfile}`);
