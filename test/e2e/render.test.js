// "Render WAV" in the page: the downloaded file is read back in Node and checked against what the
// page promised — the context's rate, the chosen (or recorded) duration, and the source's side.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { useWalkthrough, startSound } from './support.js';
import { decodeWav } from '../../src/io/wav.js';

const QUANTUM = 128; // frames: a render may be rounded to whole render quanta
// As in balance.test.js: 2 m to the side, broadband noise keeps an ILD above 6 dB.
const CLEAR = 2;

const { page, errors } = useWalkthrough({ scene: 'left-noise.json' });

/**
 * Clicks "Render WAV" and decodes the file the page downloads.
 * @returns {Promise<{name: string, sampleRate: number, channels: Float32Array[]}>}
 */
async function renderAndDownload() {
  const download = page.waitForEvent('download', { timeout: 60_000 });
  await page.click('#render-button');
  const d = await download;
  const path = await d.path();
  return { name: d.suggestedFilename(), ...decodeWav(readFileSync(path)) };
}

/** @param {Float32Array} x */
const rms = (x) => Math.sqrt(x.reduce((a, v) => a + v * v, 0) / x.length);
/** @param {Float32Array} x */
const allFinite = (x) => x.every((v) => Number.isFinite(v));

describe('Render WAV of the current pose', () => {
  it('downloads 2 s of stereo at the context rate, louder on the side of the source', async () => {
    await startSound(page);
    await page.fill('#render-duration', '2');
    const wav = await renderAndDownload();
    const rate = await page.evaluate(() => /** @type {any} */ (window).__walkthrough.status().sampleRate);

    expect(wav.name).toMatch(/\.wav$/);
    expect(wav.sampleRate).toBe(rate);
    expect(wav.channels).toHaveLength(2);
    const [left, right] = wav.channels;
    expect(right.length).toBe(left.length);
    expect(Math.abs(left.length - 2 * rate)).toBeLessThanOrEqual(QUANTUM);
    expect(allFinite(left) && allFinite(right)).toBe(true);
    // The fixture's noise is −6 dBFS white noise 2 m away: anything near 1e-3 RMS would be a
    // graph that is not connected, not a quiet scene.
    expect(rms(left)).toBeGreaterThan(1e-3);
    expect(rms(left) / rms(right)).toBeGreaterThan(CLEAR);
    await expect.poll(() => page.isHidden('#render-progress'), { timeout: 5000 }).toBe(true);
    expect(errors).toEqual([]);
  });
});

describe('Record walk, then Render WAV', () => {
  it('renders exactly the recorded stretch of walking', async () => {
    // Click times as the page sees them: the recording runs from one click to the other.
    await page.evaluate(() => {
      const w = /** @type {any} */ (window);
      w.__recordClicks = [];
      document.getElementById('record-button')?.addEventListener('click', () => w.__recordClicks.push(performance.now()), { capture: true });
    });
    const before = await page.evaluate(() => ({ ...(/** @type {any} */ (window).__walkthrough.app.pose) }));
    await page.click('#record-button');
    await expect.poll(() => page.textContent('#record-button')).toMatch(/stop/i);
    await page.keyboard.down('ArrowUp');
    await page.waitForTimeout(1000);
    await page.keyboard.up('ArrowUp');
    await page.waitForTimeout(150);
    await page.click('#record-button');
    await expect.poll(() => page.textContent('#record-button')).toMatch(/kept/);
    const [t0, t1] = await page.evaluate(() => /** @type {any} */ (window).__recordClicks);
    const recorded = (t1 - t0) / 1000;
    const after = await page.evaluate(() => ({ ...(/** @type {any} */ (window).__walkthrough.app.pose) }));
    // Facing +y, the up arrow walks along +y (1.4 m/s for about a second).
    expect(after.y - before.y).toBeGreaterThan(0.5);
    expect(Math.abs(after.x - before.x)).toBeLessThan(1e-6);

    const wav = await renderAndDownload();
    const [left, right] = wav.channels;
    expect(Math.abs(left.length / wav.sampleRate - recorded)).toBeLessThan(0.1);
    expect(allFinite(left) && allFinite(right)).toBe(true);
    expect(rms(left)).toBeGreaterThan(1e-3);
    // The walk leaves the source behind on the left: still the louder ear.
    expect(rms(left)).toBeGreaterThan(rms(right));
    expect(errors).toEqual([]);
  });
});
