// A scene or a setting far beyond one CPU core is not built (that would freeze the page and then
// stutter): the image-source order is lowered on load, a heavier setting is refused, and the user
// is told why. The thresholds come from the page's benchmark cost model; the scene here is 500
// sources, which at image order 1 means 3500 paths — many times what one core renders.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { useWalkthrough, fixturePath as fixture } from './support.js';

const N = 500;
const crowd = [
  { type: 'room', width: 60, length: 60, height: 10, listenerStart: { x: 30, y: 5 } },
  ...Array.from({ length: N }, (_, i) => ({
    type: 'mono', name: `voice ${i}`, file: 'noise-mono.wav', gain: 0.05,
    position: { x: 5 + (i % 25) * 2, y: 15 + Math.floor(i / 25) * 2, z: 1.6 },
  })),
];

const { page, errors, app } = useWalkthrough();

describe('a 500-source scene', () => {
  it('loads at image order 0 (lowered from the default 1) and says so', async () => {
    expect(await page.inputValue('#images-select')).toBe('1');
    await page.setInputFiles('#scene-file', [
      { name: 'crowd.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(crowd)) },
      { name: 'noise-mono.wav', mimeType: 'audio/wav', buffer: readFileSync(fixture('noise-mono.wav')) },
    ]);
    await page.waitForFunction((n) => /** @type {any} */ (window).__walkthrough.app.scene?.objects.length === n, N, { timeout: 60_000 });
    expect(await app(() => /** @type {any} */ (window).__walkthrough.app.plan.paths.length)).toBe(N); // direct paths only
    expect(await page.inputValue('#images-select')).toBe('0');
    expect(await page.isVisible('#problems')).toBe(true);
    expect(await page.textContent('#problems')).toMatch(/image-source order lowered to 0/);
  });

  it('refuses image order 2 (12 500 paths), keeps order 0 playing, and explains', async () => {
    await page.selectOption('#images-select', '2');
    await expect.poll(() => page.textContent('#problems'), { timeout: 5000 }).toMatch(/12500 paths .* would need about \d+ % of one CPU core/);
    expect(await page.inputValue('#images-select')).toBe('0');
    expect(await app(() => /** @type {any} */ (window).__walkthrough.app.settings.imageOrder)).toBe(0);
    expect(await app(() => /** @type {any} */ (window).__walkthrough.app.plan.paths.length)).toBe(N);
    expect(errors).toEqual([]);
  });
});
