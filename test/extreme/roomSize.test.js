import { describe, it, expect } from 'vitest';
import { render, mono, sceneOf, planOf, outputBound, outputPeak, clickAt, peak } from './helpers/kit.js';
import { parseScene } from '../../src/scene/parse.js';

const C = 343;

describe('a 0.1 m room', () => {
  it('renders every image order finite and bounded with all paths inside the near field', async () => {
    const room = { width: 0.1, length: 0.1, height: 0.1, listenerStart: { x: 0.05, y: 0.02, z: 0.05 } };
    const objects = [mono({ position: { x: 0.05, y: 0.08, z: 0.05 } })];
    for (const imageOrder of [0, 1, 2]) {
      const out = await render({
        objects, room, settings: { type: '3D', order: 2, imageOrder }, signal: (n) => Float32Array.from({ length: n }, (_, i) => Math.sin(i / 3)),
        poses: [{ t: 0, x: 0.05, y: 0.02, z: 0.05, yaw: 90 }, { t: 0.05, x: 0.02, y: 0.05, z: 0.07, yaw: 0 }], duration: 0.06,
      });
      const p = outputPeak(out);
      expect(p).toBeGreaterThan(0);
      // Reflection low-passes (2nd-order Butterworth, ‖h‖₁ < 1.1) sit on image paths.
      expect(p).toBeLessThanOrEqual(outputBound(out.plan, out.decoder, { extra: imageOrder ? 1.1 : 1 }));
      // Longest path: 2nd-order images are within 3 room widths of any room corner.
      expect(out.plan.maxDelay).toBeLessThan((3 * Math.hypot(0.1, 0.1, 0.1) / C) * 1.1 + 0.01);
    }
  });
});

describe('a 10 km room', () => {
  const room = { width: 10000, length: 10000, height: 10000, listenerStart: { x: 5000, y: 5000, z: 1.6 } };

  it('the validator warns about the size (likely a unit mistake) but accepts it', () => {
    const text = JSON.stringify([{ type: 'room', ...room }, { ...mono({ position: { x: 5000, y: 5003, z: 1.6 } }), file: 'a.wav' }]);
    const parsed = parseScene(text, { baseUrl: 'file:///s/x.json' });
    expect(parsed.ok).toBe(true);
    expect(parsed.problems.filter((p) => p.severity === 'warning' && /a room 10000 m/.test(p.message)).length).toBe(3);
  });

  it('maxDelay follows the farthest corner at each image order and stays below 180 s', () => {
    const objects = [mono({ position: { x: 5000, y: 5003, z: 1.6 } })];
    const s = { x: 5000, y: 5003, z: 1.6 };
    const W = 10000;
    // Images written out here: reflect across the plane a = 0 or a = W; second order applies two
    // different walls. The longest path is the farthest room corner from any image (distance to a
    // point is convex over the box), never less than the diagonal.
    const walls = ['x', 'y', 'z'].flatMap((a) => [[a, 0], [a, W]]);
    const mirror = (p, [a, plane]) => ({ ...p, [a]: 2 * plane - p[a] });
    const first = walls.map((w) => mirror(s, w));
    const second = walls.flatMap((w1) => walls.filter((w2) => w2 !== w1).map((w2) => mirror(mirror(s, w1), w2)));
    const far = (p) => Math.hypot(Math.max(Math.abs(p.x), Math.abs(W - p.x)), Math.max(Math.abs(p.y), Math.abs(W - p.y)), Math.max(Math.abs(p.z), Math.abs(W - p.z)));
    const diag = Math.hypot(W, W, W);
    const longest = [
      Math.max(diag, far(s)),
      Math.max(diag, far(s), ...first.map(far)),
      Math.max(diag, far(s), ...first.map(far), ...second.map(far)),
    ];
    for (const imageOrder of [0, 1, 2]) {
      const plan = planOf(sceneOf(objects, room), { imageOrder });
      expect(plan.maxDelay).toBeCloseTo((longest[imageOrder] / C) * 1.1 + 0.01, 6);
      expect(plan.maxDelay).toBeLessThan(180);
      expect(plan.notes).toEqual([]);
    }
  });

  it('a DelayNode takes the 55 s line, and a source 3 km away arrives after 3000/343 s', async () => {
    const objects = [mono({ position: { x: 5000, y: 8000, z: 1.6 } })];
    const plan = planOf(sceneOf(objects, room), { type: '3D', order: 1 });
    expect(plan.maxDelay).toBeGreaterThan(50);
    const rate = 8000;
    const out = await render({
      plan, rate, signal: clickAt(0), bufferSeconds: 10,
      poses: [{ t: 0, x: 5000, y: 5000, z: 1.6, yaw: 90 }], duration: 9,
    });
    expect(outputPeak(out)).toBeLessThanOrEqual(outputBound(plan, out.decoder, { rate }));
    // The convolver's FFT leaves ~1e-12 noise in blocks before the arrival: onset at 0.1 % of peak.
    const p = peak(out.left);
    const first = out.left.findIndex((v) => Math.abs(v) > 1e-3 * p);
    const expected = (3000 / C) * rate;
    // On top comes the test head's 8-tap lead at 48 kHz (1.3 samples at 8 kHz), less the
    // resampled filter's pre-ringing.
    expect(first).toBeGreaterThanOrEqual(Math.floor(expected) - 2);
    expect(first).toBeLessThan(expected + 3);
    expect(out.plan.notes).toEqual([]);
  });

  it('a 20 km room at image order 2 hits the 179 s cap, and the plan says so', () => {
    const big = { width: 20000, length: 20000, height: 20000, listenerStart: { x: 1, y: 1, z: 1.6 } };
    const plan = planOf(sceneOf([mono({ position: { x: 5, y: 5, z: 1.6 } })], big), { imageOrder: 2 });
    expect(plan.maxDelay).toBe(179);
    expect(plan.notes.some((n) => /capped at 179 s/.test(n))).toBe(true);
  });
});
