// The README's screenshots, taken from the built page while it plays; each view is checked first,
// so a broken page cannot end up in the README. Refresh them with
// `UPDATE_SCREENSHOTS=1 npx vitest run --project e2e test/e2e/screenshots.test.js`.
import { describe, it, expect, beforeAll, inject } from 'vitest';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { openWalkthrough, waitForSound, roomPointOnPage } from './browser.js';
import { useBrowser, startSound, readJson, repoPath, speakerCount } from './support.js';

const outDir = repoPath('docs/screenshots/');
const fig2Room = readJson(repoPath('scenes/paper-fig2.json'))[0];
const hallSpeakers = speakerCount(readJson(repoPath('scenes/ensemble-hall.json')));
const SECOND_ORDER_PATHS_PER_SPEAKER = 1 + 6 + 18; // direct, 6 walls, 18 two-wall images of a shoebox

/**
 * Width and height from a PNG's IHDR chunk (bytes 16–23, big-endian), after checking the signature.
 * @param {Buffer} png
 */
function pngSize(png) {
  const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
  if (!signature.every((b, i) => png[i] === b)) throw new Error('not a PNG');
  if (png.toString('latin1', 12, 16) !== 'IHDR') throw new Error('PNG without IHDR first');
  return { width: png.readUInt32BE(16), height: png.readUInt32BE(20) };
}

const browser = useBrowser();
beforeAll(() => { mkdirSync(outDir, { recursive: true }); });

/**
 * @param {import('playwright-core').Page} page
 * @param {string} name
 * @param {{width:number, height:number}} viewport
 */
async function shoot(page, name, viewport) {
  await page.waitForTimeout(400); // a few status updates and canvas frames after the last change
  const png = await page.screenshot({ animations: 'disabled', caret: 'hide' });
  expect(pngSize(png)).toEqual(viewport);
  // The status line (underruns, levels) differs on every run: rewrite the committed images only
  // when asked, or when one is missing.
  const file = `${outDir}${name}`;
  if (process.env.UPDATE_SCREENSHOTS === '1' || !existsSync(file)) writeFileSync(file, png);
  expect(pngSize(readFileSync(file))).toEqual(viewport);
}

describe('README screenshots', () => {
  it('walkthrough.png: the default scene playing at 1280×720', async () => {
    const viewport = { width: 1280, height: 720 };
    const { page, errors } = await openWalkthrough(browser, inject('baseUrl'), { viewport });
    await startSound(page);
    await expect.poll(() => page.textContent('#status')).toContain('audio running');
    expect(await page.isHidden('#problems')).toBe(true);
    await shoot(page, 'walkthrough.png', viewport);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('ensemble-hall.png: the ensemble hall with second-order image sources', async () => {
    const viewport = { width: 1280, height: 720 };
    const { page, errors } = await openWalkthrough(browser, inject('baseUrl'), { viewport });
    await page.selectOption('#images-select', '2');
    await page.selectOption('#scene-select', 'scenes/ensemble-hall.json');
    await expect.poll(() => page.textContent('#status'), { timeout: 20_000 })
      .toContain(`${hallSpeakers} speakers, ${hallSpeakers * SECOND_ORDER_PATHS_PER_SPEAKER} paths`);
    await page.click('#play-button');
    await waitForSound(page, 1e-4, 8000);
    await expect.poll(() => page.textContent('#status')).toContain('images 2');
    expect(await page.isHidden('#problems')).toBe(true);
    await shoot(page, 'ensemble-hall.png', viewport);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('phone.png: a 390×844 touch screen, nothing wider than the screen, the room answers a tap', async () => {
    const viewport = { width: 390, height: 844 };
    const { page, errors } = await openWalkthrough(browser, inject('baseUrl'), { viewport, hasTouch: true });
    await page.tap('#play-button');
    await waitForSound(page, 1e-3, 5000);
    const widths = await page.evaluate(() => ({
      page: document.documentElement.scrollWidth,
      canvas: /** @type {HTMLElement} */ (document.getElementById('room')).getBoundingClientRect().right,
    }));
    expect(widths.page).toBeLessThanOrEqual(viewport.width);
    expect(widths.canvas).toBeLessThanOrEqual(viewport.width);
    // The room view sits below the settings on a narrow screen: scroll to it, as a user would.
    await page.evaluate(() => /** @type {HTMLElement} */ (document.querySelector('.stage')).scrollIntoView({ block: 'start' }));
    const target = { x: 0.75 * fig2Room.width, y: 0.5 * fig2Room.length };
    const at = await roomPointOnPage(page, fig2Room, target.x, target.y);
    expect(at.py).toBeLessThan(viewport.height); // on screen after the scroll
    await page.touchscreen.tap(at.px, at.py);
    const p = await page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.pose);
    expect(Math.abs(p.x - target.x)).toBeLessThan(1.5 / at.scale);
    expect(Math.abs(p.y - target.y)).toBeLessThan(1.5 / at.scale);
    await shoot(page, 'phone.png', viewport);
    expect(errors).toEqual([]);
    await page.close();
  });
});
