import { describe, it, expect } from 'vitest';
import { mono } from './helpers/scenes.js';
import { renderScene, sine, RATE, energy } from './helpers/offlineKit.js';

// Listener at (5, 5) facing +y by its pose; a source 2 m in front of that (world +y).
const L = { x: 5, y: 5, z: 1.6, yaw: 90 };
const front = mono({ position: { x: 5, y: 7, z: 1.6 } });
const late = (x) => energy(x.subarray(Math.round(0.15 * RATE)));

/** R_head = Rz(a), row-major: the head turned by a about the vertical. */
const rz = (a) => [Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a), 0, 0, 0, 1];

describe('engine.setHeadRotation: a tracker matrix drives the rotator instead of the pose angles', () => {
  const render = (R) => renderScene({
    objects: [front], settings: { type: '3D', order: 2 }, poses: [{ t: 0, ...L }], duration: 0.3,
    signal: sine(500), bufferSeconds: 1,
    onTick: (engine, t) => { if (t < 0.011) expect(engine.setHeadRotation(R)).toBe(true); },
  });

  it('a head facing world -x (R = Rz(180°)) hears a source at world +y on its right', async () => {
    const out = await render(rz(Math.PI));
    expect(late(out.right)).toBeGreaterThan(4 * late(out.left));
  });

  it('facing world +x (R = Rz(0)) hears the same source on its left', async () => {
    const out = await render(rz(0));
    expect(late(out.left)).toBeGreaterThan(4 * late(out.right));
  });

  it('refuses matrices that are not rotations, keeping the pose angles', async () => {
    const out = await renderScene({
      objects: [front], settings: { type: '3D', order: 2 }, poses: [{ t: 0, ...L }], duration: 0.05,
      onTick: (engine, t) => {
        if (t >= 0.011) return;
        expect(engine.setHeadRotation([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBe(false); // a reflection
        expect(engine.setHeadRotation([NaN, 0, 0, 0, 1, 0, 0, 0, 1])).toBe(false);
      },
    });
    for (const v of out.left) expect(Number.isFinite(v)).toBe(true);
  });
});
