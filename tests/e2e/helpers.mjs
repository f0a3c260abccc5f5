// Shared set-up for the page tests: Debian's Chromium through playwright-core, a page that
// records console errors and uncaught exceptions, and screenshots under target/e2e-screenshots/.
import { chromium } from 'playwright-core';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

export const BASE = process.env.E2E_BASE_URL || 'http://127.0.0.1:8000/';
export const SHOTS = process.env.E2E_SCREENSHOTS || path.resolve('target/e2e-screenshots');
mkdirSync(SHOTS, { recursive: true });

const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--no-first-run', '--disable-sync'];

/**
 * A browser in a fresh temporary profile; close() removes the profile. Service workers are
 * blocked (each test sees the files as served) unless `serviceWorkers` is 'allow'.
 */
export async function launch({ serviceWorkers = 'block', viewport = { width: 1400, height: 1000 } } = {}) {
  const dir = mkdtempSync(path.join(tmpdir(), 'vitreous-e2e-'));
  const context = await chromium.launchPersistentContext(dir, {
    serviceWorkers,
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ARGS,
    viewport,
    deviceScaleFactor: 1,
    acceptDownloads: true,
  });
  return {
    context,
    async close() { await context.close(); rmSync(dir, { recursive: true, force: true }); },
  };
}

/** Records console errors, uncaught exceptions and failed requests of a page. */
export function watch(page) {
  const problems = [];
  page.on('console', msg => { if (msg.type() === 'error') problems.push('console.error: ' + msg.text()); });
  page.on('pageerror', err => problems.push('pageerror: ' + err.message));
  page.on('requestfailed', req => problems.push('requestfailed: ' + req.url() + ' ' + (req.failure() || {}).errorText));
  return problems;
}

/** Resolves once the page's test hook (www/README.md) says the first result is drawn. */
export const whenReady = (page, timeout = 60000) => page.waitForFunction(() => window.vitreousTest && window.vitreousTest.ready === true, null, { timeout });

/** Open the page with a query string; resolves once the first result is drawn. */
export async function openPage(browser, query = '', { waitReady = true, base = BASE } = {}) {
  const page = await browser.context.newPage();
  const problems = watch(page);
  const t0 = Date.now();
  await page.goto(base + (query ? '?' + query.replace(/^\?/, '') : ''));
  if (waitReady) await whenReady(page);
  return { page, problems, wallMs: Date.now() - t0 };
}

export const shot = (page, name, opts = {}) => page.screenshot({ path: path.join(SHOTS, name + '.png'), ...opts });

/**
 * Pixel statistics of the chart inside `selector` as shown: its uPlot canvas with the layers over
 * it (js/charts.js Layer) composited, or of one canvas when `selector` is a canvas.
 */
export async function canvasStats(page, selector) {
  return page.$eval(selector, el => {
    const layers = el instanceof HTMLCanvasElement ? [el] : [...el.querySelector('.u-wrap').querySelectorAll(':scope > canvas')];
    const c = document.createElement('canvas');
    c.width = layers[0].width; c.height = layers[0].height;
    const ctx = c.getContext('2d');
    for (const l of layers) ctx.drawImage(l, 0, 0);
    const { data } = ctx.getImageData(0, 0, c.width, c.height);
    const colours = new Set();
    let dark = 0, coloured = 0, opaque = 0;
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i], g = data[i + 1], b = data[i + 2], a = data[i + 3];
      if (a < 200) continue;
      opaque++;
      if (r < 60 && g < 60 && b < 60) dark++;
      if (Math.max(r, g, b) - Math.min(r, g, b) > 40) { coloured++; colours.add((r >> 3) << 10 | (g >> 3) << 5 | (b >> 3)); }
    }
    let h = 0;
    for (let i = 0; i < data.length; i += 97) h = (h * 31 + data[i]) >>> 0;
    return { width: c.width, height: c.height, opaque, dark, coloured, distinctColours: colours.size, hash: h };
  });
}

/** Set an <input>'s value as a person typing would, firing input/change. */
export async function setValue(page, selector, value) {
  await page.fill(selector, String(value));
  await page.$eval(selector, el => el.dispatchEvent(new Event('change', { bubbles: true })));
}

/** The number of results drawn so far (the hook's count). */
export const perfCount = page => page.evaluate(() => window.vitreousTest.count);

export async function waitUpdate(page, previousCount) {
  await page.waitForFunction(n => window.vitreousTest.count > n, previousCount, { timeout: 30000 });
  // let the frame with the new drawing land
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Waits until the headline is an answer and no model's answer is pending (the converged models build in workers). */
export const settled = page => page.waitForFunction(() => !/^Computing/.test(window.vitreousTest.headline())
  && window.vitreousTest.answers().every(a => a.status !== 'pending'), null, { timeout: 60000 });
