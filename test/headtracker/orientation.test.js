import { describe, it, expect } from 'vitest';
import {
  composeWithUi, correctDevice, recentreReference, relativeTo, yawOf, yawPitchRoll,
} from '../../src/headtracker/orientation.js';
import { DEG, azimuthDeg, elevationDeg, fromColumns, mtv, mv, seeded, yprAxes } from './reference.js';

/** R = Rz(y)·Ry(p)·Rx(r) from the independently rotated head axes. */
function ypr(y, p, r) {
  const a = yprAxes(y * DEG, p * DEG, r * DEG);
  return fromColumns(a.front, a.left, a.up);
}

function expectMatrix(A, B, tol = 1e-12) {
  for (let k = 0; k < 9; k++) expect(Math.abs(A[k] - B[k])).toBeLessThan(tol);
}

describe('yawPitchRoll', () => {
  it('recovers the angles of Rz·Ry·Rx away from gimbal lock', () => {
    const rand = seeded(3);
    for (let n = 0; n < 50; n++) {
      const y = (rand() * 2 - 1) * 179, p = (rand() * 2 - 1) * 89, r = (rand() * 2 - 1) * 179;
      const a = yawPitchRoll(ypr(y, p, r));
      expect(a.yaw / DEG).toBeCloseTo(y, 9);
      expect(a.pitch / DEG).toBeCloseTo(p, 9);
      expect(a.roll / DEG).toBeCloseTo(r, 9);
    }
  });

  it('at pitch ±90° puts the whole heading into yaw, roll 0, and still describes R', () => {
    // Rz(30)·Ry(90)·Rx(10): only yaw − roll is defined, 20°; at −90°, yaw + roll, 40°.
    for (const [p, yawExpected] of [[90, 20], [-90, 40]]) {
      const R = ypr(30, p, 10);
      const a = yawPitchRoll(R);
      expect(a.pitch / DEG).toBeCloseTo(p, 12);
      expect(a.roll).toBe(0);
      expect(a.yaw / DEG).toBeCloseTo(yawExpected, 9);
      expectMatrix(ypr(a.yaw / DEG, a.pitch / DEG, a.roll / DEG), R, 1e-9);
    }
  });

  it('gives no NaN when rounding pushes |R20| past 1', () => {
    const R = [0, 0, -1, 0, 1, 0, 1 + 1e-15, 0, 0];
    const a = yawPitchRoll(R);
    expect(a.pitch / DEG).toBeCloseTo(-90, 6);
    expect(Number.isFinite(a.yaw) && Number.isFinite(a.roll)).toBe(true);
  });

  it('yawOf is the heading of the nose for a level head', () => {
    expect(yawOf(ypr(-135, 0, 0)) / DEG).toBeCloseTo(-135, 12);
  });
});

describe('device corrections', () => {
  it('invert undoes a device that sends the scene rotation Rᵀ', () => {
    const R = ypr(50, 20, -10);
    const sceneRotation = fromColumns([R[0], R[1], R[2]], [R[3], R[4], R[5]], [R[6], R[7], R[8]]); // rows → columns: Rᵀ
    const inverted = correctDevice(sceneRotation, { invert: true });
    expectMatrix(inverted, R);
  });

  it('flips negate one angle and keep the others', () => {
    const R = ypr(50, 20, -10);
    expectMatrix(correctDevice(R, { flipYaw: true }), ypr(-50, 20, -10), 1e-9);
    expectMatrix(correctDevice(R, { flipPitch: true }), ypr(50, -20, -10), 1e-9);
    expectMatrix(correctDevice(R, { flipRoll: true }), ypr(50, 20, 10), 1e-9);
    expectMatrix(correctDevice(R, {}), R);
  });
});

describe('recentre', () => {
  it("'yaw' makes the heading straight ahead and keeps the tilt", () => {
    const R = ypr(40, 20, 0);
    const rel = relativeTo(R, recentreReference(R));
    const front = mv(rel, [1, 0, 0]);
    expect(azimuthDeg(front)).toBeCloseTo(0, 10);
    expect(elevationDeg(front)).toBeCloseTo(-20, 10); // pitch +20° = nose 20° down
  });

  it("'yaw' then a further 30° turn reads as 30°", () => {
    const ref = recentreReference(ypr(40, 0, 0));
    expect(yawOf(relativeTo(ypr(70, 0, 0), ref)) / DEG).toBeCloseTo(30, 10);
  });

  it("'full' makes the current orientation the identity", () => {
    const R = ypr(40, 20, 15);
    expectMatrix(relativeTo(R, recentreReference(R, 'full')), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('rejects an unknown mode', () => {
    expect(() => recentreReference(ypr(0, 0, 0), /** @type {any} */ ('pitch'))).toThrow(/'yaw' or 'full'/);
  });
});

describe('composition with the UI heading', () => {
  it('a tracker turn of +30° on a canvas heading of 90° faces 120°', () => {
    const R = composeWithUi(90 * DEG, 0, ypr(30, 0, 0));
    expect(azimuthDeg(mv(R, [1, 0, 0]))).toBeCloseTo(120, 10);
  });

  it('the UI pitch applies before the tracker: tracker yaw turns about the tilted head', () => {
    // R_ui·R_tracker: the head's own left axis stays horizontal under a UI pitch.
    const R = composeWithUi(0, 30 * DEG, ypr(90, 0, 0));
    const expected = yprAxes(0, 30 * DEG, 0);
    const front = mv(R, [1, 0, 0]);
    // The nose goes to the UI frame's left axis, which for a pure UI pitch is the world left.
    for (let i = 0; i < 3; i++) expect(front[i]).toBeCloseTo(expected.left[i], 12);
    // In the other order (tracker first) the nose would have gone 30° down instead.
    expect(elevationDeg(front)).toBeCloseTo(0, 12);
  });

  it('a world source straight ahead is to the right when the head turns left', () => {
    const R = composeWithUi(0, 0, ypr(90, 0, 0));
    expect(azimuthDeg(mtv(R, [1, 0, 0]))).toBeCloseTo(-90, 10);
  });

  it('rejects non-finite UI angles', () => {
    expect(() => composeWithUi(NaN, 0, ypr(0, 0, 0))).toThrow(/finite radians/);
  });
});
