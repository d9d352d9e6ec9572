// A scene chosen with the file picker (JSON plus its audio) plays, and a source on the left is
// louder on the left ear — until the head turns round, when it is louder on the right.
import { describe, it, expect } from 'vitest';
import { averageLevels } from './browser.js';
import { useWalkthrough, startSound, fixturePath as fixture, readJson } from './support.js';

const scene = readJson(fixture('left-noise.json'));
const room = scene[0];
const source = scene[1];

// A dummy head shadows broadband noise from 90° by about 10 dB or more; an order-3 Ambisonics
// image and the first-order wall reflections blur that, but a clear difference must remain: 6 dB.
const CLEAR = 2;

const { page, errors } = useWalkthrough();

describe('the fixture itself', () => {
  it('puts the source 2 m to the left of a listener facing +y', () => {
    // Facing +y (yaw 90°), the left hand points to −x.
    expect(room.listenerStart.x - source.position.x).toBe(2);
    expect(room.listenerStart.y - source.position.y).toBe(0);
    expect(room.listenerStart.yaw).toBeUndefined();
  });
});

describe('a scene loaded through the file picker', () => {
  it('replaces the default scene without problems', async () => {
    await page.setInputFiles('#scene-file', [fixture('left-noise.json'), fixture('noise-mono.wav')]);
    await expect.poll(() => page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.scene?.objects[0]?.name), { timeout: 10_000 })
      .toBe(source.name);
    expect(await page.isHidden('#problems')).toBe(true);
    const p = await page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.pose);
    expect(p.x).toBeCloseTo(room.listenerStart.x, 9);
    expect(p.y).toBeCloseTo(room.listenerStart.y, 9);
    expect(p.yaw).toBeCloseTo(Math.PI / 2, 9);
    await expect.poll(() => page.textContent('#status')).toContain('1 speakers');
  });

  it('is louder on the left ear with the source on the left', async () => {
    await startSound(page);
    await page.waitForTimeout(300); // past the fade-in
    const l = await averageLevels(page);
    expect(l.left / l.right).toBeGreaterThan(CLEAR);
  });

  it('is louder on the right ear after turning the head by 180°', async () => {
    await page.focus('#azimuth');
    await page.keyboard.press('End'); // the slider's maximum, +180°
    await expect.poll(() => page.textContent('#azimuth-out')).toBe('180°');
    await page.waitForTimeout(400); // the rotation ramps
    const l = await averageLevels(page);
    expect(l.right / l.left).toBeGreaterThan(CLEAR);
  });

  it('is about balanced facing the source', async () => {
    // Head at +90° from a +y heading faces −x, straight at the source: the ears see mirror images.
    await page.fill('#azimuth', '90');
    await expect.poll(() => page.textContent('#azimuth-out')).toBe('90°');
    await page.waitForTimeout(400);
    const l = await averageLevels(page);
    expect(l.left / l.right).toBeGreaterThan(1 / 1.5);
    expect(l.left / l.right).toBeLessThan(1.5);
    expect(errors).toEqual([]);
  });
});
