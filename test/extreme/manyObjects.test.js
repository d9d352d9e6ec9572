import { describe, it, expect } from 'vitest';
import { render, mono, sceneOf, planOf, outputBound, outputPeak, energy } from './helpers/kit.js';
import { computeFrame, createFrameParams } from '../../src/acoustics/frame.js';

// 500 mono objects on a 25 × 20 grid in a 50 × 40 m hall, each with its own file.
const objects = Array.from({ length: 500 }, (_, i) => mono({
  name: `s${i}`, position: { x: 1 + 2 * (i % 25), y: 1 + 2 * Math.floor(i / 25), z: 1.6 }, file: `f${i}.wav`,
}));
const room = { width: 50, length: 40, height: 6, listenerStart: { x: 24.5, y: 19.5, z: 1.6 } };

describe('500 objects', () => {
  it('plans 500 × 25 paths at image order 2 and computes finite frames along a walk', () => {
    const plan = planOf(sceneOf(objects, room), { type: '3D', order: 4, imageOrder: 2 });
    expect(plan.paths.length).toBe(500 * 25);
    expect(plan.buffers.length).toBe(500);
    const frame = createFrameParams(plan.paths.length);
    for (let k = 0; k <= 10; k++) {
      computeFrame(plan, { x: 1 + 4.8 * k, y: 1 + 3.8 * k, z: 1.6, yaw: k, pitch: 0.1 * k, roll: 0 }, frame);
      for (const key of Object.keys(frame)) expect(frame[key].every(Number.isFinite)).toBe(true);
    }
    // A distance by hand: obj13 is grid point (12, 0), at (25, 1).
    computeFrame(plan, { x: 24.5, y: 19.5, z: 1.6, yaw: 0, pitch: 0, roll: 0 }, frame);
    const i = plan.paths.findIndex((p) => p.id === 'obj13');
    expect(frame.distance[i]).toBeCloseTo(Math.hypot(1 + 2 * 12 - 24.5, 1 - 19.5), 12);
  });

  it('renders 0.1 s at image order 0, order 1: finite, bounded, not silent', async () => {
    const out = await render({
      objects, room, settings: { type: '3D', order: 1, imageOrder: 0 }, bufferSeconds: 0.2,
      signal: (n) => Float32Array.from({ length: n }, (_, i) => Math.sin(i / 11)),
      poses: [{ t: 0, x: 24.5, y: 19.5, z: 1.6, yaw: 90 }, { t: 0.1, x: 25.5, y: 19.5, z: 1.6, yaw: 100 }], duration: 0.1,
    });
    expect(out.nodeCounts.delays).toBe(500);
    const p = outputPeak(out);
    expect(energy(out.left)).toBeGreaterThan(0);
    expect(p).toBeLessThanOrEqual(outputBound(out.plan, out.decoder));
  });
});
