import { describe, it, expect } from 'vitest';
import { render, mono, sum, clickAt, allFinite } from './helpers/kit.js';
import { quaternionToMatrix, multiply, rotZ } from '../../src/headtracker/rotation.js';

// Pitch ±90° is where yaw and roll become one axis (gimbal lock). Positive pitch is nose DOWN:
// a head pitched +90° looks at the floor, its crown points the way it faced, so a level source
// straight ahead is heard from above; at −90° from below. Expected head-relative AmbiX (ACN/SN3D)
// of a source at elevation ±90°: W 1, Y 0, Z sin(el) = ±1, X 0; degree 2: V, T, S, U 0 and
// R (ACN 6) = (3 sin² el − 1)/2 = 1.
const L = { x: 5, y: 5, z: 1.6 };
const ahead = [mono({ position: { x: 5, y: 7, z: 1.6 } })];
const CLICK = 2880; // 60 ms: every rotator ramp has ended
const expectedSn3d = (up) => [1, 0, up, 0, 0, 0, 1, 0, 0];
const ratios = (out) => out.hoa.map((x) => sum(x) / sum(out.hoa[0]));

describe('gimbal lock (pitch ±90°)', () => {
  for (const [pitch, up] of [[90, 1], [-90, -1]]) {
    it(`pose pitch ${pitch}°: a source ahead is heard from ${up > 0 ? 'above' : 'below'}, finite, for yaw/roll pairs that differ only through the lock`, async () => {
      for (const yaw of [90, 130, 45]) {
        // At pitch +90° R_head = Rz(yaw − roll)·Ry(90°), at −90° Rz(yaw + roll)·Ry(−90°) (head x
        // maps to ∓ world z): yaw and roll turn about one axis. This roll keeps the crown at +y.
        const roll = pitch > 0 ? yaw - 90 : 90 - yaw;
        const out = await render({
          objects: ahead, settings: { type: '3D', order: 2 }, hoa: true, signal: clickAt(CLICK),
          poses: [{ t: 0, ...L, yaw, pitch, roll }], duration: 0.08,
        });
        expect(allFinite(out.left) && allFinite(out.right)).toBe(true);
        ratios(out).forEach((v, c) => expect(v).toBeCloseTo(expectedSn3d(up)[c], 6));
      }
    });
  }

  it('pose pitch +90° equals a source placed above an unpitched head, sample for sample', async () => {
    const pitched = await render({ objects: ahead, settings: { type: '3D', order: 3 }, signal: clickAt(CLICK), poses: [{ t: 0, ...L, yaw: 90, pitch: 90 }], duration: 0.08 });
    const above = await render({ objects: [mono({ position: { x: 5, y: 5, z: 3.6 } })], settings: { type: '3D', order: 3 }, signal: clickAt(CLICK), poses: [{ t: 0, ...L, yaw: 90 }], duration: 0.08 });
    for (let i = CLICK; i < pitched.left.length; i++) {
      expect(pitched.left[i]).toBeCloseTo(above.left[i], 6);
      expect(pitched.right[i]).toBeCloseTo(above.right[i], 6);
    }
  });

  it('engine.setHeadRotation with a gimbal-lock quaternion (pitch 90° about y) hears the source above', async () => {
    // q = (cos 45°, 0, sin 45°, 0): 90° about the head's y axis; R_head = Rz(90°)·Ry(90°).
    const R = multiply(rotZ(Math.PI / 2), quaternionToMatrix([Math.SQRT1_2, 0, Math.SQRT1_2, 0]));
    let accepted = null;
    const out = await render({
      objects: ahead, settings: { type: '3D', order: 2 }, hoa: true, signal: clickAt(CLICK),
      poses: [{ t: 0, ...L, yaw: 90 }], duration: 0.08,
      onTick: (engine, t) => { if (t < 0.015) accepted = engine.setHeadRotation(R); },
    });
    expect(accepted).toBe(true);
    expect(allFinite(out.left) && allFinite(out.right)).toBe(true);
    ratios(out).forEach((v, c) => expect(v).toBeCloseTo(expectedSn3d(1)[c], 6));
  });
});
