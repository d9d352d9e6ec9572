import { describe, it, expect } from 'vitest';
import { render, sceneOf, planOf } from './helpers/kit.js';

describe('an empty scene (a room, no objects)', () => {
  it('plans no paths and renders exact silence without error', async () => {
    const plan = planOf(sceneOf([]), { type: '3D', order: 4, imageOrder: 2 });
    expect(plan.paths.length).toBe(0);
    expect(plan.buffers.length).toBe(0);
    expect(plan.maxDelay).toBeCloseTo((Math.hypot(10, 10, 4) / 343) * 1.1 + 0.01, 12);
    const out = await render({
      plan, poses: [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 90 }, { t: 0.1, x: 2, y: 8, z: 1.6, yaw: 200, pitch: 30 }], duration: 0.1,
    });
    expect(out.left.length).toBe(4800);
    expect(out.left.every((v) => v === 0)).toBe(true);
    expect(out.right.every((v) => v === 0)).toBe(true);
    expect(out.notes).toEqual([]);
  });
});
