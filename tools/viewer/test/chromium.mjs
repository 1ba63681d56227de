// Debian's Chromium, headless, for the viewer's tests and screenshots, with the flags this
// machine's closed network needs (no background connections, no sync) and a profile of its
// own in the working folder, removed by close().
import fs from 'node:fs';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

export async function launchChromium() {
  const userData = fs.mkdtempSync(path.join(fs.realpathSync('.'), 'chromium-'));
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    userDataDir: userData,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  return {
    browser,
    close: async () => {
      await browser.close();
      fs.rmSync(userData, { recursive: true, force: true });
    },
  };
}
