// Opens preview player pages ({stem}.preview.html) from disk in Debian's headless Chromium
// (driven by playwright-core from npm) and prints, as JSON, what a test needs to know of each:
//   {"files": [{"path", "state", "clips", "message", "console_errors": [...],
//               "inked_pixels", "screenshots_differ"}]}
// state/clips are document.body.dataset.state and .clips once the page is playing (or failed,
// or after 90 s); inked_pixels counts pixels of the 3D view that differ from its background;
// screenshots_differ compares two screenshots taken 0.8 s apart.
// Usage: node scripts/check-preview-page.mjs [--screenshots DIR] PAGE.html...
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const args = process.argv.slice(2);
let screenshots = null;
if (args[0] === '--screenshots') {
  screenshots = args[1];
  args.splice(0, 2);
}
const profile = mkdtempSync(join(tmpdir(), 'emotionize-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1400, height: 900 },
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const files = [];
try {
  for (const path of args) {
    const page = await context.newPage();
    const consoleErrors = [];
    page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
    page.on('pageerror', (e) => consoleErrors.push(String(e)));
    await page.goto(pathToFileURL(resolve(path)).href);
    await page.waitForFunction(() => ['playing', 'error'].includes(document.body.dataset.state),
      null, { timeout: 90000 }).catch(() => {});
    const state = await page.evaluate(() => ({
      state: document.body.dataset.state,
      clips: Number(document.body.dataset.clips || 0),
      message: document.getElementById('status')?.textContent || '',
    }));
    await page.waitForTimeout(300);
    const first = await page.screenshot();
    await page.waitForTimeout(800);
    const second = await page.screenshot();
    const inked = await page.evaluate(() => {
      const view = document.querySelector('#stage canvas');
      if (!view) return 0;
      const copy = document.createElement('canvas');
      copy.width = view.width;
      copy.height = view.height;
      const g = copy.getContext('2d');
      g.drawImage(view, 0, 0);
      const pixels = g.getImageData(0, 0, copy.width, copy.height).data;
      const [r, gr, b] = [pixels[0], pixels[1], pixels[2]];
      let count = 0;
      for (let i = 0; i < pixels.length; i += 4) {
        if (Math.abs(pixels[i] - r) + Math.abs(pixels[i + 1] - gr) + Math.abs(pixels[i + 2] - b) > 30) ++count;
      }
      return count;
    });
    if (screenshots) {
      writeFileSync(join(screenshots, basename(path) + '.1.png'), first);
      writeFileSync(join(screenshots, basename(path) + '.2.png'), second);
    }
    files.push({ path, ...state, console_errors: consoleErrors, inked_pixels: inked,
      screenshots_differ: !first.equals(second) });
    await page.close();
  }
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(JSON.stringify({ files }));
