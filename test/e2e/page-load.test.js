// The page loads cleanly with the default scene and HRTF, and Start/Pause really start and stop sound.
import { describe, it, expect } from 'vitest';
import { waitForSound } from './browser.js';
import { useWalkthrough, readJson, repoPath, speakerCount } from './support.js';

/** The default scene as shipped: its object list fixes how many speakers and paths the page builds. */
const defaultScene = readJson(repoPath('scenes/paper-fig2.json'));
const speakers = speakerCount(defaultScene);
// A shoebox has 6 first-order images per source (one per wall); the page starts at image order 1.
const paths = speakers * (1 + 6);

const { page, errors } = useWalkthrough();

describe('the page as it opens', () => {
  it('loads without page or console errors', async () => {
    await page.waitForTimeout(300); // errors thrown by the first animation frames
    expect(errors).toEqual([]);
  });

  it('shows the default scene in the status line', async () => {
    await expect.poll(() => page.textContent('#status'), { timeout: 3000 })
      .toContain(`${speakers} speakers, ${paths} paths`);
    expect(await page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.scene.objects.length))
      .toBe(defaultScene.length - 1);
  });

  it('names the KU100 set and its licence', async () => {
    const info = await page.textContent('#hrtf-info');
    expect(info).toMatch(/KU ?100/);
    expect(info).toMatch(/licen[cs]e: CC BY-SA 3\.0/);
  });

  it('keeps the problems panel hidden', async () => {
    expect(await page.isHidden('#problems')).toBe(true);
  });
});

describe('Start and Pause', () => {
  it('is silent and says so before Start', async () => {
    const status = await page.evaluate(() => /** @type {any} */ (window).__walkthrough.status());
    expect(status.state).not.toBe('running');
    expect(await page.textContent('#play-button')).toBe('Start');
  });

  it('makes sound flow on both ears after Start', async () => {
    await page.click('#play-button');
    const l = await waitForSound(page, 1e-3, 5000);
    expect(l.left).toBeGreaterThan(1e-3);
    expect(l.right).toBeGreaterThan(1e-3);
    expect(await page.textContent('#play-button')).toBe('Pause');
    expect(await page.getAttribute('#play-button', 'aria-pressed')).toBe('true');
    await expect.poll(() => page.textContent('#status'), { timeout: 2000 }).toContain('audio running');
  });

  it('stops rendering after Pause', async () => {
    await page.click('#play-button');
    await expect.poll(() => page.textContent('#play-button'), { timeout: 2000 }).toBe('Start');
    await expect.poll(() => page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.session.ctx.state), { timeout: 3000 })
      .toBe('suspended');
    // A suspended context renders nothing: the meter's window either reads silence or stays frozen
    // on its last block (see the report: the hook then shows a stale, non-zero level).
    const a = await page.evaluate(() => /** @type {any} */ (window).__walkthrough.levels());
    await page.waitForTimeout(300);
    const b = await page.evaluate(() => /** @type {any} */ (window).__walkthrough.levels());
    const silent = b.left < 1e-4 && b.right < 1e-4;
    const frozen = a.left === b.left && a.right === b.right;
    expect(silent || frozen, `levels still move after Pause: ${JSON.stringify([a, b])}`).toBe(true);
  });

  it('plays again after a second Start', async () => {
    await page.click('#play-button');
    const before = await page.evaluate(() => /** @type {any} */ (window).__walkthrough.levels());
    await page.waitForTimeout(200);
    const l = await waitForSound(page, 1e-3, 5000);
    expect(l).not.toEqual(before);
    expect(errors).toEqual([]);
  });
});
