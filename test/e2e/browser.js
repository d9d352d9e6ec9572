// Launches Debian's Chromium through playwright-core with the flags this machine needs.
import { chromium } from 'playwright-core';

export const CHROMIUM_ARGS = [
  '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--autoplay-policy=no-user-gesture-required',
];

export function launchChromium() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
  });
}

/**
 * Opens the page and waits until the default HRTF and scene are loaded. Page errors and console
 * errors are collected (the favicon is the browser's business, not the page's).
 * @param {import('playwright-core').Browser} browser
 * @param {string} baseUrl
 * @param {{viewport?: {width:number, height:number}, query?: string, hasTouch?: boolean,
 *   init?: [(arg: any) => void, any], errors?: string[]}} [options] init: a script and its argument
 *   run in the page before its own scripts; errors: the list to collect into (a new one by default)
 * @returns {Promise<{page: import('playwright-core').Page, errors: string[]}>}
 */
export async function openWalkthrough(browser, baseUrl, { viewport = { width: 1280, height: 720 }, query = '', hasTouch = false, init, errors = [] } = {}) {
  const page = await browser.newPage({ viewport, hasTouch });
  // Before the first navigation, or the page's scripts would already have run without it.
  if (init) await page.addInitScript(init[0], init[1]);
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error' && !/favicon/i.test(`${m.text()} ${m.location().url}`)) errors.push(`console error: ${m.text()}`);
  });
  await page.goto(new URL(query, baseUrl).href);
  await page.waitForFunction(() => {
    const w = /** @type {any} */ (window).__walkthrough;
    return Boolean(w && w.app.plan && w.app.session.hrtfMeta);
  }, null, { timeout: 60_000 });
  return { page, errors };
}

/**
 * Polls the output levels until both ears exceed `floor` (RMS) or the time runs out.
 * @param {import('playwright-core').Page} page
 * @param {number} [floor]
 * @param {number} [timeout] ms
 * @returns {Promise<{left:number, right:number}>} the levels that passed
 */
export async function waitForSound(page, floor = 1e-4, timeout = 5000) {
  const handle = await page.waitForFunction((f) => {
    const l = /** @type {any} */ (window).__walkthrough.levels();
    return l.left > f && l.right > f ? l : false;
  }, floor, { timeout, polling: 50 });
  return /** @type {{left:number, right:number}} */ (await handle.jsonValue());
}

/**
 * Mean-square levels per ear averaged over several analyser windows (one window is only 46 ms of
 * noise, whose RMS wanders by a few per cent).
 * @param {import('playwright-core').Page} page
 * @param {number} [reads]
 * @param {number} [gapMs]
 * @returns {Promise<{left:number, right:number}>} RMS per ear
 */
export async function averageLevels(page, reads = 12, gapMs = 60) {
  let l2 = 0;
  let r2 = 0;
  for (let i = 0; i < reads; i++) {
    const l = await page.evaluate(() => /** @type {any} */ (window).__walkthrough.levels());
    l2 += l.left * l.left;
    r2 += l.right * l.right;
    await page.waitForTimeout(gapMs);
  }
  return { left: Math.sqrt(l2 / reads), right: Math.sqrt(r2 / reads) };
}

/**
 * Page coordinates of a room point, from the rule the room view promises (written here, not taken
 * from the page): the room fitted to scale into the canvas less a 24 px margin on the tighter
 * side, centred, x to the right and y upwards.
 * @param {import('playwright-core').Page} page
 * @param {{width:number, length:number}} room
 * @param {number} x m
 * @param {number} y m
 * @returns {Promise<{px:number, py:number, scale:number, box:{left:number, top:number, w:number, h:number}}>}
 */
export async function roomPointOnPage(page, room, x, y) {
  const box = await page.evaluate(() => {
    const b = /** @type {HTMLElement} */ (document.getElementById('room')).getBoundingClientRect();
    return { left: b.left, top: b.top, w: b.width, h: b.height };
  });
  const margin = 24;
  const s = Math.min((box.w - 2 * margin) / room.width, (box.h - 2 * margin) / room.length);
  const left = (box.w - room.width * s) / 2;
  const bottom = (box.h + room.length * s) / 2;
  return { px: box.left + left + x * s, py: box.top + bottom - y * s, scale: s, box };
}
