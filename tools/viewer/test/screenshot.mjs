// A screenshot of a viewer page for the documentation, with the pointer on the model so
// that the values of the part under it show:
//   node screenshot.mjs PAGE OUTPUT.png [QUERY] [X Y]
// QUERY is the page's URL parameters (default "see-through=1"); X Y where the pointer is,
// in pixels of the 1100x700 page (default: its middle).
import path from 'node:path';
import { launchChromium } from './chromium.mjs';

const [page, output, query = 'see-through=1', x = '675', y = '350'] = process.argv.slice(2);
const chromium = await launchChromium();
try {
  const tab = await chromium.browser.newPage();
  await tab.setViewport({ width: 1100, height: 700 });
  await tab.goto(`file://${path.resolve(page)}?${query}`, { waitUntil: 'load' });
  await tab.waitForFunction(() => window.gcdViewer && window.gcdViewer.ready, { timeout: 30000 });
  await tab.mouse.move(Number(x), Number(y));
  await tab.screenshot({ path: output });
} finally {
  await chromium.close();
}
