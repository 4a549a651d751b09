// The HTML report as a person sees it (docs/report.md): each page opened from file:// in headless
// Chromium, driven by Playwright. Checks that the 3D canvas drew the mechanism (pixels other than
// the background), that moving the travel slider moves it (two screenshots differ), that the
// legend's check box shows and hides a design, that the curves are SVG paths, that the tables are
// there, and that nothing was logged as an error or fetched from the network.
// Usage: node report_page_test.mjs NODE_MODULES_DIR CHROMIUM PAGE.html...
// With REPORT_SCREENSHOTS=DIR, each page's full screenshot and its 3D view at design (-first) and
// at the last position (-last) go to DIR.
import { strict as assert } from 'node:assert';
import { writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, chromium, ...pages] = process.argv.slice(2);
if (!modules || !chromium || pages.length === 0) {
  console.error('usage: node report_page_test.mjs NODE_MODULES_DIR CHROMIUM PAGE.html...');
  process.exit(2);
}
const load = (name, file) => import(pathToFileURL(join(modules, name, file)).href);
const { chromium: browserType } = await load('playwright-core', 'index.mjs');
const { PNG } = (await load('pngjs', 'lib/png.js')).default;

const BACKGROUND = [0xee, 0xf1, 0xf4];  // #scene's clear colour (web/src/scene_view.js)

// Pixels of `png` farther than 24 (sum over RGB) from the background.
function drawnPixels(png) {
  let drawn = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const d = Math.abs(png.data[i] - BACKGROUND[0]) + Math.abs(png.data[i + 1] - BACKGROUND[1]) +
      Math.abs(png.data[i + 2] - BACKGROUND[2]);
    if (d > 24) drawn += 1;
  }
  return drawn;
}
function differingPixels(a, b) {
  let differ = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] ||
        a.data[i + 2] !== b.data[i + 2]) {
      differ += 1;
    }
  }
  return differ;
}

const browser = await browserType.launch({
  executablePath: chromium,
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
});
let failures = 0;
try {
  for (const page of pages) {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const tab = await context.newPage();
    const errors = [];
    const requests = [];
    tab.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    tab.on('pageerror', (e) => errors.push(String(e)));
    tab.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) requests.push(r.url()); });
    try {
      await tab.goto(pathToFileURL(page).href);
      await tab.waitForFunction(() => window.suspoptReport && window.suspoptReport.ready,
        null, { timeout: 20000 });
      const positions = await tab.evaluate(() => window.suspoptReport.positions);
      assert.ok(positions > 10, `${page}: ${positions} travel positions`);
      const canvas = tab.locator('#scene canvas');
      const first = PNG.sync.read(await canvas.screenshot());
      const share = drawnPixels(first) / (first.width * first.height);
      assert.ok(share > 0.02, `${page}: the 3D view drew ${(100 * share).toFixed(2)} % of its pixels`);
      // The slider to its last position, as a user drags it: an input event.
      await tab.locator('#travel').fill(String(positions - 1));
      await tab.evaluate(() => new Promise((done) => requestAnimationFrame(() => done())));
      const last = PNG.sync.read(await canvas.screenshot());
      const moved = differingPixels(first, last) / (first.width * first.height);
      assert.ok(moved > 0.002, `${page}: moving the slider changed ${(100 * moved).toFixed(3)} % of the view`);
      const readout = await tab.locator('#travel-value').textContent();
      // With several designs, unticking the last one's box takes it out of the view.
      const boxes = tab.locator('#legend input[type=checkbox]');
      let hidden = null;
      if (await boxes.count() > 1) {
        await boxes.nth(1).setChecked(!(await boxes.nth(1).isChecked()));
        await tab.evaluate(() => new Promise((done) => requestAnimationFrame(() => done())));
        const toggled = PNG.sync.read(await canvas.screenshot());
        hidden = differingPixels(last, toggled) / (first.width * first.height);
        assert.ok(hidden > 0.002, `${page}: the legend's box changed ${(100 * hidden).toFixed(3)} % of the view`);
      }
      if (process.env.REPORT_SCREENSHOTS) {
        const stem = join(process.env.REPORT_SCREENSHOTS, basename(page, '.html'));
        await tab.screenshot({ path: `${stem}.png`, fullPage: true });
        writeFileSync(`${stem}-first.png`, PNG.sync.write(first));
        writeFileSync(`${stem}-last.png`, PNG.sync.write(last));
      }
      const curves = await tab.locator('#curves svg path.curve').count();
      assert.ok(curves >= 4, `${page}: ${curves} criterion curves`);
      const joints = await tab.locator('#tables table').count();
      assert.ok(joints >= 2, `${page}: ${joints} tables`);
      assert.deepEqual(errors, [], `${page}: console errors`);
      assert.deepEqual(requests, [], `${page}: network requests`);
      console.log(`${page}: ${positions} positions, ${(100 * share).toFixed(1)} % drawn, ` +
        `slider to ${readout} mm changed ${(100 * moved).toFixed(2)} %, ` +
        (hidden === null ? '' : `the second design's box ${(100 * hidden).toFixed(2)} %, `) +
        `${curves} criterion curves`);
    } catch (e) {
      failures += 1;
      console.error(`FAIL ${e.message}`);
      if (errors.length) console.error(errors.join('\n'));
    } finally {
      await context.close();
    }
  }
} finally {
  await browser.close();
}
process.exit(failures === 0 ? 0 : 1);
