// Changing the Ambisonics type, order, image sources and decoder while playing never breaks the sound.
import { describe, it, expect } from 'vitest';
import { useWalkthrough, expectFlowing as flowing, readJson, repoPath, speakerCount } from './support.js';

const speakers = speakerCount(readJson(repoPath('scenes/paper-fig2.json')));

/** Channels of each type (docs/conventions.md): full sphere, circle, circle plus first-order height. */
const channels = { '3D': (n) => (n + 1) ** 2, '2D': (n) => 2 * n + 1, mixed: (n) => 2 * n + 2 };
/** Image sources of a shoebox up to order k per source: lattice points with |i|+|j|+|l| ≤ k, minus the source. */
const images = (k) => {
  let n = 0;
  for (let i = -k; i <= k; i++) for (let j = -k; j <= k; j++) for (let l = -k; l <= k; l++) if (Math.abs(i) + Math.abs(j) + Math.abs(l) <= k) n++;
  return n - 1;
};

const { page, errors } = useWalkthrough({ play: true });

/** @returns {Promise<{channels:number, paths:number, type:string, order:number, imageOrder:number}>} */
const planNow = () => page.evaluate(() => {
  const p = /** @type {any} */ (window).__walkthrough.app.plan;
  return { channels: p.channels, paths: p.paths.length, type: p.settings.type, order: p.settings.order, imageOrder: p.settings.imageOrder };
});

/** After a switch, past the crossfade to the new graph: the sound must be flowing, and still changing. */
const expectFlowing = () => flowing(page, 250);

describe('type and order while playing', () => {
  const cases = [
    ['3D', 1], ['3D', 2], ['3D', 3], ['3D', 4],
    ['2D', 1], ['2D', 7], ['2D', 15],
    ['mixed', 1], ['mixed', 5], ['mixed', 10],
  ];
  for (const [type, order] of cases) {
    it(`${type} N=${order}: the new layout is built, shown and heard`, async () => {
      await page.selectOption('#type-select', String(type));
      await page.selectOption('#order-select', String(order));
      await expect.poll(() => page.textContent('#status'), { timeout: 10_000 }).toContain(`${type} N=${order},`);
      const plan = await planNow();
      expect(plan.type).toBe(type);
      expect(plan.order).toBe(order);
      expect(plan.channels).toBe(channels[type](order));
      await expectFlowing();
      expect(errors).toEqual([]);
    });
  }

  it('offers exactly the orders each type allows', async () => {
    const orders = async (type) => {
      await page.selectOption('#type-select', type);
      return page.$$eval('#order-select option', (os) => os.map((o) => Number(/** @type {HTMLOptionElement} */ (o).value)));
    };
    const range = (lo, hi) => Array.from({ length: hi - lo + 1 }, (_, i) => lo + i);
    expect(await orders('3D')).toEqual(range(1, 4));
    expect(await orders('2D')).toEqual(range(1, 15));
    expect(await orders('mixed')).toEqual(range(1, 10));
  });
});

describe('image sources while playing', () => {
  for (const k of [0, 1, 2]) {
    it(`image order ${k}: ${images(k)} images per speaker, still heard`, async () => {
      await page.selectOption('#type-select', '3D');
      await page.selectOption('#order-select', '3');
      await page.selectOption('#images-select', String(k));
      const paths = speakers * (1 + images(k));
      await expect.poll(() => page.textContent('#status'), { timeout: 10_000 }).toContain(`images ${k}`);
      await expect.poll(() => page.textContent('#status'), { timeout: 3000 }).toContain(`${speakers} speakers, ${paths} paths`);
      expect((await planNow()).paths).toBe(paths);
      await expectFlowing();
      expect(errors).toEqual([]);
    });
  }
});

describe('decoder and near-field switches while playing', () => {
  it('virtual loudspeakers, max-rE and NFC off all keep the sound', async () => {
    await page.selectOption('#decoder-select', 'vls');
    await expect.poll(() => page.textContent('#status')).toContain(', vls');
    await expectFlowing();
    await page.check('#maxre-check');
    await expect.poll(() => page.textContent('#status')).toContain('vls max-rE');
    await expectFlowing();
    await page.uncheck('#nfc-check');
    await expect.poll(() => page.textContent('#status')).not.toContain('NFC');
    await expectFlowing();
    expect(errors).toEqual([]);
  });
});
