import { describe, it, expect } from 'vitest';
import { createDecoder, yprAngleFromValue } from '../../src/headtracker/decoder.js';
import {
  DEG, axisAngleQuaternion, azimuthDeg, elevationDeg, mtv, mv, pair, quatValue, rotateByQuaternion,
  seeded, yprAxes, yprValue,
} from './reference.js';

/** Feeds [controller, value] pairs on a channel; returns every non-null result. */
function feedAll(dec, messages, channel = 1) {
  const out = [];
  for (const [cc, v] of messages) {
    const r = dec.feed(channel, cc, v);
    if (r) out.push(r);
  }
  return out;
}

/** Messages of a YPR frame in the firmware's order (yaw, pitch, roll). */
function yprFrame(yaw, pitch, roll) {
  return [...pair(0, yprValue(yaw)), ...pair(1, yprValue(pitch)), ...pair(2, yprValue(roll))];
}

function quatFrame(q) {
  return q.flatMap((c, i) => pair(i, quatValue(c)));
}

function expectVec(actual, expected, tol) {
  for (let i = 0; i < 3; i++) expect(Math.abs(actual[i] - expected[i])).toBeLessThan(tol);
}

describe('MrHeadTracker golden values (design.md §4)', () => {
  it('maps 8192, 12288 and 4096 to 0°, +90° and −90°', () => {
    expect(yprAngleFromValue(128 * 64 + 0)).toBe(0);
    expect(yprAngleFromValue(128 * 96 + 0)).toBe(90);
    expect(yprAngleFromValue(128 * 32 + 0)).toBe(-90);
  });

  it('yaw 0° (LSB 0, MSB 64) is straight ahead', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    expect(dec.feed(1, 48, 0)).toBeNull();
    const R = dec.feed(1, 16, 64);
    expectVec(mv(R, [1, 0, 0]), [1, 0, 0], 1e-12);
  });

  it('yaw +90° (LSB 0, MSB 96) turns the nose to the left, −90° (0, 32) to the right', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    dec.feed(1, 48, 0);
    expectVec(mv(dec.feed(1, 16, 96), [1, 0, 0]), [0, 1, 0], 1e-12);
    dec.feed(1, 48, 0);
    expectVec(mv(dec.feed(1, 16, 32), [1, 0, 0]), [0, -1, 0], 1e-12);
  });

  it('head yaw +90° puts a world source straight ahead at head azimuth −90° (to the right)', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    const [R] = feedAll(dec, pair(0, 12288));
    const head = mtv(R, [1, 0, 0]); // R_headᵀ·v
    expect(azimuthDeg(head)).toBeCloseTo(-90, 10);
    expect(elevationDeg(head)).toBeCloseTo(0, 10);
  });
});

describe('14-bit pairing', () => {
  it('combines LSB then MSB as 128·MSB + LSB', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    dec.feed(1, 48, 5);
    const R = dec.feed(1, 16, 96);
    // 12293 → 12293·360/16384 − 180 degrees
    expect(azimuthDeg(mv(R, [1, 0, 0]))).toBeCloseTo((12293 * 360) / 16384 - 180, 10);
  });

  it('never commits on an LSB alone', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    feedAll(dec, pair(0, 12288));
    expect(dec.feed(1, 48, 100)).toBeNull();
    expect(dec.feed(1, 49, 100)).toBeNull();
    // The held orientation is still exactly +90°: the stray LSBs changed nothing.
    expectVec(mv(dec.current(), [1, 0, 0]), [0, 1, 0], 1e-12);
  });

  it('keeps components that were not re-sent', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    feedAll(dec, yprFrame(40, 0, 0));
    const [R] = feedAll(dec, pair(1, yprValue(25))); // only pitch changes
    const q = 360 / 16384; // one step of the 14-bit angle
    const yaw = yprValue(40) * q - 180, pitch = yprValue(25) * q - 180;
    expectVec(mv(R, [1, 0, 0]), yprAxes(yaw * DEG, pitch * DEG, 0).front, 1e-12);
  });

  it('commits once per MSB: a frame of three components gives three orientations', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    expect(feedAll(dec, yprFrame(10, 20, 30))).toHaveLength(3);
  });

  it('ignores other channels by default and listens to the one configured', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    expect(feedAll(dec, pair(0, 12288), 2)).toHaveLength(0);
    expectVec(mv(dec.current(), [1, 0, 0]), [1, 0, 0], 1e-12);
    const dec2 = createDecoder({ scheme: 'ypr', channel: 2 });
    expect(feedAll(dec2, pair(0, 12288), 1)).toHaveLength(0);
    expect(feedAll(dec2, pair(0, 12288), 2)).toHaveLength(1);
    const any = createDecoder({ scheme: 'ypr', channel: 'all' });
    expect(feedAll(any, pair(0, 12288), 16)).toHaveLength(1);
  });

  it('ignores unrelated controllers', () => {
    const dec = createDecoder();
    expect(dec.feed(1, 7, 100)).toBeNull();
    expect(dec.feed(1, 52, 100)).toBeNull();
    expect(dec.feed(1, 20, 100)).toBeNull();
  });
});

describe('YPR pitch and roll', () => {
  it('matches Rz(yaw)·Ry(pitch)·Rx(roll) built independently', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    const rand = seeded(7);
    const step = 360 / 16384;
    for (let n = 0; n < 20; n++) {
      const a = [0, 1, 2].map(() => (rand() * 2 - 1) * 170);
      const R = feedAll(dec, yprFrame(a[0], a[1], a[2])).at(-1);
      const ax = yprAxes(...a.map((d) => (yprValue(d) * step - 180) * DEG));
      expectVec(mv(R, [1, 0, 0]), ax.front, 1e-12);
      expectVec(mv(R, [0, 1, 0]), ax.left, 1e-12);
      expectVec(mv(R, [0, 0, 1]), ax.up, 1e-12);
    }
  });

  it('positive device pitch is nose down, as in our convention (no sign change)', () => {
    const dec = createDecoder({ scheme: 'ypr' });
    const [R] = feedAll(dec, pair(1, yprValue(30)));
    const front = mv(R, [1, 0, 0]);
    expect(front[2]).toBeLessThan(0);
    expect(elevationDeg(front)).toBeCloseTo(-(yprValue(30) * 360 / 16384 - 180), 9);
  });

  it('a YPR pitch and the quaternion of the same rotation about +y agree', () => {
    // The firmware derives its YPR from its quaternion (z-y′-x″ angles), so both modes must agree.
    const ypr = feedAll(createDecoder({ scheme: 'ypr' }), pair(1, yprValue(30))).at(-1);
    const quat = feedAll(createDecoder(), quatFrame(axisAngleQuaternion([0, 1, 0], 30 * DEG))).at(-1);
    for (let k = 0; k < 9; k++) expect(Math.abs(ypr[k] - quat[k])).toBeLessThan(2e-3);
  });
});

describe('quaternion scheme', () => {
  it('rotates vectors like q v q*', () => {
    const rand = seeded(99);
    for (let n = 0; n < 30; n++) {
      const axis = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
      const q = axisAngleQuaternion(axis, (rand() * 2 - 1) * Math.PI);
      const dec = createDecoder();
      const R = feedAll(dec, quatFrame(q)).at(-1);
      for (const v of [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.3, -0.5, 0.8]]) {
        // 14-bit quantisation: each component is off by < 1/8191 before normalisation.
        expectVec(mv(R, v), rotateByQuaternion(q, v), 1e-3);
      }
    }
  });

  it('q and −q give the same rotation', () => {
    const q = axisAngleQuaternion([1, 2, 3], 1.2);
    const a = feedAll(createDecoder(), quatFrame(q)).at(-1);
    const b = feedAll(createDecoder(), quatFrame(q.map((c) => -c))).at(-1);
    for (let k = 0; k < 9; k++) expect(Math.abs(a[k] - b[k])).toBeLessThan(1e-3);
  });

  it('returns null instead of NaN for an all-zero quaternion', () => {
    const dec = createDecoder({ scheme: 'quaternion' });
    const out = feedAll(dec, [0, 0, 0, 0].flatMap((_, i) => pair(i, 8191)));
    for (const R of out) for (const x of R) expect(Number.isFinite(x)).toBe(true);
    expect(dec.current()).toBeNull();
  });
});

describe('scheme detection and override', () => {
  it('auto reads YPR until CC 51 or CC 19 arrives, then quaternions', () => {
    const dec = createDecoder();
    expect(dec.scheme).toBe('ypr');
    dec.feed(1, 51, 0);
    expect(dec.scheme).toBe('quaternion');
    const dec2 = createDecoder();
    dec2.feed(1, 19, 64);
    expect(dec2.scheme).toBe('quaternion');
  });

  it("'auto' never shows a quaternion tracker's start-up frame as YPR", () => {
    const q = axisAngleQuaternion([0, 0, 1], 20 * DEG);
    const dec = createDecoder();
    const out = feedAll(dec, quatFrame(q));
    // w, x and y commit before z says "quaternion": read as YPR, w ≈ 1 would be yaw ≈ 180°.
    expect(out).toHaveLength(1);
    expectVec(mv(out[0], [1, 0, 0]), rotateByQuaternion(q, [1, 0, 0]), 1e-3);
  });

  it("'auto' settles on YPR after a whole frame without component 3", () => {
    const dec = createDecoder();
    expect(feedAll(dec, yprFrame(90, 0, 0))).toHaveLength(0);
    const next = feedAll(dec, pair(0, 12288)); // the next frame starts: yaw again
    expect(next).toHaveLength(1);
    expectVec(mv(next[0], [1, 0, 0]), [0, 1, 0], 1e-12);
    expect(feedAll(dec, pair(1, yprValue(10)))).toHaveLength(1);
  });

  it('reinterprets the held values once quaternions are detected', () => {
    const q = axisAngleQuaternion([0, 0, 1], 60 * DEG);
    const out = feedAll(createDecoder(), quatFrame(q));
    expectVec(mv(out.at(-1), [1, 0, 0]), rotateByQuaternion(q, [1, 0, 0]), 1e-3);
  });

  it("a forced 'ypr' ignores component 3 and a forced 'quaternion' needs no CC 19", () => {
    const dec = createDecoder({ scheme: 'ypr' });
    expect(feedAll(dec, pair(3, 5000))).toHaveLength(0);
    expect(dec.scheme).toBe('ypr');
    // A roll-only quaternion changes w and x; y and z are never sent, so auto would not see CC 19.
    const forced = createDecoder({ scheme: 'quaternion' });
    const q = axisAngleQuaternion([1, 0, 0], 90 * DEG);
    const R = feedAll(forced, [...pair(0, quatValue(q[0])), ...pair(1, quatValue(q[1]))]).at(-1);
    expectVec(mv(R, [0, 1, 0]), rotateByQuaternion(q, [0, 1, 0]), 1e-3);
    forced.setScheme('ypr');
    expect(forced.scheme).toBe('ypr');
  });

  it('rejects bad settings and bad messages with clear messages', () => {
    expect(() => createDecoder({ scheme: /** @type {any} */ ('euler') })).toThrow(/'auto', 'ypr' or 'quaternion'/);
    expect(() => createDecoder({ channel: 0 })).toThrow(/channel must be an integer 1\.\.16/);
    const dec = createDecoder();
    expect(() => dec.feed(1, 200, 0)).toThrow(/controller must be an integer 0\.\.127/);
    expect(() => dec.feed(1, 16, 128)).toThrow(/value must be an integer 0\.\.127/);
    expect(() => dec.feed(17, 16, 1)).toThrow(/channel must be an integer 1\.\.16/);
    expect(() => dec.feed(1, 16, NaN)).toThrow(/value/);
  });
});
