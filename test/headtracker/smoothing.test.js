import { describe, it, expect } from 'vitest';
import { createSmoother } from '../../src/headtracker/smoothing.js';
import { DEG, azimuthDeg, fromColumns, gaussian, mv, rotationDistance, seeded, yprAxes } from './reference.js';

function ypr(y, p, r) {
  const a = yprAxes(y * DEG, p * DEG, r * DEG);
  return fromColumns(a.front, a.left, a.up);
}

const IDENTITY = ypr(0, 0, 0);

describe('one-euro rotation smoother', () => {
  it('settles a step to within 1° in 20 ms at 100 Hz input', () => {
    for (const target of [ypr(90, 0, 0), ypr(10, 0, 0), ypr(3, 0, 0), ypr(-60, 25, 15), ypr(170, 0, 0)]) {
      const s = createSmoother();
      let t = 0;
      for (; t < 500; t += 10) s.update(IDENTITY, t);
      const t0 = t;
      let out;
      for (; t <= t0 + 20; t += 10) out = s.update(target, t);
      expect(rotationDistance(out, target) / DEG).toBeLessThan(1);
    }
  });

  it('makes a constant noisy orientation quieter', () => {
    const rand = seeded(2024);
    const truth = ypr(30, 10, 0);
    const s = createSmoother();
    let inSq = 0, outSq = 0, n = 0;
    for (let k = 0, t = 0; k < 3000; k++, t += 10) {
      const noisy = ypr(30 + 0.3 * gaussian(rand), 10 + 0.3 * gaussian(rand), 0.3 * gaussian(rand));
      const out = s.update(noisy, t);
      if (k < 100) continue; // let the filter state settle
      inSq += rotationDistance(noisy, truth) ** 2;
      outSq += rotationDistance(out, truth) ** 2;
      n++;
    }
    expect(Math.sqrt(outSq / n)).toBeLessThan(0.75 * Math.sqrt(inSq / n));
  });

  it('follows a turn through 180° the short way (q/−q cover and the ±180° yaw seam)', () => {
    const s = createSmoother();
    // 150° → 210° (= −150°) at 60°/s: the raw quaternion's w changes sign at 180°.
    for (let k = 0, t = 0; k <= 100; k++, t += 10) {
      const yaw = 150 + 0.6 * k;
      const out = s.update(ypr(yaw, 0, 0), t);
      const az = azimuthDeg(mv(out, [1, 0, 0]));
      const behind = ((az % 360) + 360) % 360; // 0..360: the long way would pass near 0
      expect(behind).toBeGreaterThan(145);
      expect(behind).toBeLessThan(215);
      expect(rotationDistance(out, ypr(yaw, 0, 0)) / DEG).toBeLessThan(2);
    }
  });

  it('holds still when fed the same rotation with alternating quaternion signs', () => {
    // A 180° turn about z is both q and −q: the filter must not wander between them.
    const s = createSmoother();
    const R = ypr(180, 0, 0);
    let out;
    for (let t = 0; t < 200; t += 10) out = s.update(R, t);
    expect(rotationDistance(out, R)).toBeLessThan(1e-9);
  });

  it('reset passes the next sample through unchanged', () => {
    const s = createSmoother();
    s.update(IDENTITY, 0);
    s.reset();
    const out = s.update(ypr(45, 0, 0), 10);
    expect(rotationDistance(out, ypr(45, 0, 0))).toBeLessThan(1e-12);
  });

  it('tolerates repeated timestamps and rejects bad settings', () => {
    const s = createSmoother();
    s.update(IDENTITY, 5);
    const out = s.update(ypr(20, 0, 0), 5);
    for (const x of out) expect(Number.isFinite(x)).toBe(true);
    expect(() => s.update(IDENTITY, NaN)).toThrow(/finite time/);
    expect(() => createSmoother({ beta: -1 })).toThrow(/beta must be a finite number >= 0/);
    expect(() => createSmoother({ minCutoff: 0, beta: 0 })).toThrow(/never move/);
  });
});
