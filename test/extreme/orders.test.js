import { describe, it, expect } from 'vitest';
import { render, mono, sceneOf, planOf, energy, outputBound, outputPeak } from './helpers/kit.js';

const L = { x: 5, y: 5, z: 1.6 };
// Facing +y (yaw 90°): the head's left is world −x.
const left = [mono({ position: { x: 3, y: 5, z: 1.6 } })];

describe('order 0 and each type\'s maximum order', () => {
  it('3D order 0 is omnidirectional: a source left and right give the same ears', async () => {
    const at = (x) => render({ objects: [mono({ position: { x, y: 5, z: 1.6 } })], settings: { type: '3D', order: 0 }, poses: [{ t: 0, ...L, yaw: 90 }], duration: 0.03 });
    const l = await at(3);
    const r = await at(7);
    expect(l.plan.channels).toBe(1);
    expect(outputPeak(l)).toBeLessThanOrEqual(outputBound(l.plan, l.decoder));
    expect(energy(l.left)).toBeGreaterThan(0);
    for (let i = 0; i < l.left.length; i++) expect(l.left[i]).toBeCloseTo(r.left[i], 7);
  });

  it('NFC asked at order 0 is not built, and the plan says so', () => {
    const plan = planOf(sceneOf([mono({ position: { x: 4, y: 5, z: 1.6 }, NFC: 1 })]), { type: '3D', order: 0, nfc: true });
    expect(plan.counts.nfc).toBe(0);
    expect(plan.notes).toContain('NFC is off at order 0: W has no near-field term to compensate');
  });

  it('mixed order 0 does not exist: a RangeError names the allowed orders', () => {
    expect(() => planOf(sceneOf(left), { type: 'mixed', order: 0 })).toThrow('settings.order: mixed Ambisonics needs an integer order 1..10, got 0');
    expect(() => planOf(sceneOf(left), { type: '3D', order: 5 })).toThrow('settings.order: 3D Ambisonics needs an integer order 0..4, got 5');
    expect(() => planOf(sceneOf(left), { type: '2D', order: 16 })).toThrow('settings.order: 2D Ambisonics needs an integer order 0..15, got 16');
  });

  for (const [type, order, channels] of [['3D', 4, 25], ['2D', 15, 31], ['mixed', 10, 22], ['2D', 0, 1]]) {
    it(`${type} order ${order}: ${channels} channels, finite, bounded${order ? ', +90° louder left' : ''}`, async () => {
      const out = await render({ objects: left, settings: { type, order }, poses: [{ t: 0, ...L, yaw: 90 }, { t: 0.04, ...L, yaw: 120 }], duration: 0.05 });
      expect(out.plan.channels).toBe(channels);
      expect(out.nodeCounts.convolvers).toBe(channels);
      const p = outputPeak(out);
      expect(p).toBeGreaterThan(0);
      expect(p).toBeLessThanOrEqual(outputBound(out.plan, out.decoder));
      if (order) expect(energy(out.left)).toBeGreaterThan(4 * energy(out.right));
    });
  }
});
