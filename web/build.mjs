// Builds the report's page template: web/src/report.js bundled with three.js and d3 by esbuild,
// and web/report.css, inlined into web/report.html. suspopt report then puts a result's data in
// place of the data placeholder. Usage: node build.mjs SOURCE_DIR OUT_FILE
import { readFileSync, writeFileSync, renameSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { build } from 'esbuild';

const [source, out] = process.argv.slice(2);
if (!source || !out) {
  console.error('usage: node build.mjs SOURCE_DIR OUT_FILE');
  process.exit(2);
}
const here = fileURLToPath(new URL('.', import.meta.url));
const bundle = await build({
  entryPoints: [join(source, 'src', 'report.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'eof',
  nodePaths: [join(here, 'node_modules')],
  write: false,
  logLevel: 'warning',
});
const script = bundle.outputFiles[0].text;
const style = readFileSync(join(source, 'report.css'), 'utf8');
// The inlined texts must not end their elements early, nor carry a placeholder of their own.
for (const [name, text, end] of [['script', script, '</script'], ['style', style, '</style']]) {
  if (text.toLowerCase().includes(end) || text.includes('/*SUSPOPT_REPORT_')) {
    console.error(`build.mjs: the ${name} holds ${end} or a placeholder`);
    process.exit(1);
  }
}
const page = readFileSync(join(source, 'report.html'), 'utf8');
const parts = page.split('/*SUSPOPT_REPORT_SCRIPT*/');
if (parts.length !== 2 || page.split('/*SUSPOPT_REPORT_STYLE*/').length !== 2) {
  console.error('build.mjs: report.html must hold each placeholder once');
  process.exit(1);
}
const built = parts[0].replace('/*SUSPOPT_REPORT_STYLE*/', () => style) + script + parts[1];
writeFileSync(`${out}.tmp`, built);
renameSync(`${out}.tmp`, out);
