// Opens a viewer page written by `gcd view` in Debian's Chromium, headless:
//   node browser_test.mjs PAGE DECOMPOSITION.json SCREENSHOT.png
// Fails on any console error or page error, and unless the screenshot of the parts drawn
// in their flat colours (panels, axes and profiles hidden) shows every part's colour of
// the JSON, and no other colour but the background's.
import fs from 'node:fs';
import path from 'node:path';
import { launchChromium } from './chromium.mjs';
import { PNG } from 'pngjs';

const [page, decompositionPath, screenshotPath] = process.argv.slice(2);
const decomposition = JSON.parse(fs.readFileSync(decompositionPath, 'utf8'));
const chromium = await launchChromium();
const errors = [];
let failed = false;
const fail = (message) => { console.error('FAILED:', message); failed = true; };
try {
  const tab = await chromium.browser.newPage();
  tab.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
  tab.on('pageerror', (error) => errors.push(String(error)));
  await tab.setViewport({ width: 800, height: 600 });
  const url = `file://${path.resolve(page)}?unlit=1&axes=0&profiles=0&panel=0`;
  await tab.goto(url, { waitUntil: 'load' });
  await tab.waitForFunction(() => window.gcdViewer && window.gcdViewer.ready, { timeout: 30000 });
  const shownParts = await tab.evaluate(() => window.gcdViewer.parts);
  await tab.screenshot({ path: screenshotPath });

  // the pixels of each colour, to within 2 of each channel (the sRGB round trip)
  const png = PNG.sync.read(fs.readFileSync(screenshotPath));
  const counts = new Map();
  for (let i = 0; i < png.data.length; i += 4) {
    const key = `${png.data[i]},${png.data[i + 1]},${png.data[i + 2]}`;
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  const near = (key, rgb) => key.split(',').every((c, k) => Math.abs(Number(c) - rgb[k]) <= 2);
  const background = [244, 244, 244];
  const partColors = decomposition.parts.filter((part) => part.faces > 0).map((part) => part.color);
  const minimum = 30;  // pixels: a colour with fewer is an edge, not a part
  for (const part of decomposition.parts.filter((p) => p.faces > 0)) {
    let pixels = 0;
    for (const [key, count] of counts) if (near(key, part.color)) pixels += count;
    console.log(`part ${part.id} rgb(${part.color}): ${pixels} pixels`);
    if (pixels < minimum) fail(`part ${part.id}'s colour rgb(${part.color}) is not on the screenshot`);
  }
  for (const [key, count] of counts) {
    if (count < minimum || near(key, background) || partColors.some((rgb) => near(key, rgb))) continue;
    fail(`rgb(${key}), ${count} pixels, is no part's colour`);
  }
  if (shownParts !== partColors.length) fail(`the viewer shows ${shownParts} parts, the JSON has ${partColors.length}`);
  console.log(`${shownParts} parts shown, ${partColors.length} part colours expected; console errors: ${errors.length}`);
} finally {
  await chromium.close();
}
for (const error of errors) fail(`console: ${error}`);
process.exit(failed ? 1 : 0);
