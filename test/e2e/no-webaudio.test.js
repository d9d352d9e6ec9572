// A browser without Web Audio (or without Web MIDI) still gets the page: the room, the listener
// and a sentence saying what is missing — never a blank page or an exception.
import { describe, it, expect, inject } from 'vitest';
import { useBrowser } from './support.js';

const browser = useBrowser();

describe('without Web Audio', () => {
  it('shows the scene, says why it is silent, and Start does nothing harmful', async () => {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.addInitScript(() => {
      // @ts-ignore -- simulate a browser with no Web Audio API at all
      delete window.AudioContext; delete window.webkitAudioContext; delete window.OfflineAudioContext;
    });
    await page.goto(inject('baseUrl'));
    await page.waitForFunction(() => /** @type {any} */ (window).__walkthrough?.app?.plan, null, { timeout: 30_000 });
    await expect.poll(() => page.textContent('#status'), { timeout: 5000 }).toMatch(/audio unavailable: this browser has no Web Audio API/);
    // The room is still drawn: the canvas is not blank (some pixel differs from the background).
    const painted = await page.evaluate(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('room'));
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let lit = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && (d[i] > 100 || d[i + 1] > 100)) lit++;
      return lit;
    });
    expect(painted).toBeGreaterThan(1000);
    await page.click('#play-button');
    await page.waitForTimeout(300);
    expect(await page.textContent('#play-button')).toBe('Start');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('without Web MIDI', () => {
  it('choosing the MIDI head tracker explains that MIDI is unavailable', async () => {
    const page = await browser.newPage();
    await page.addInitScript(() => {
      // @ts-ignore -- a browser without the Web MIDI API (Safari, Firefox without the permission)
      delete Navigator.prototype.requestMIDIAccess;
    });
    await page.goto(inject('baseUrl'));
    await page.waitForFunction(() => /** @type {any} */ (window).__walkthrough?.app?.plan, null, { timeout: 30_000 });
    await page.selectOption('#tracker-select', 'midi');
    await expect.poll(() => page.textContent('#tracker-info'), { timeout: 5000 }).toMatch(/Web MIDI is not available/);
    expect(await page.inputValue('#tracker-select')).toBe('none');
    // The data format can still be forced by hand (auto-detection needs CC 19/51 to arrive).
    const scheme = () => page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.headSource.midi.scheme);
    expect(await scheme()).toBe('ypr');
    await page.selectOption('#midi-scheme', 'quaternion');
    expect(await scheme()).toBe('quaternion');
    await page.close();
  });
});
