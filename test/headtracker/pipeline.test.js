import { describe, it, expect } from 'vitest';
import { createPipeline } from '../../src/headtracker/pipeline.js';
import { DEG, azimuthDeg, elevationDeg, fromColumns, mv, rotationDistance, yprAxes } from './reference.js';

function ypr(y, p, r) {
  const a = yprAxes(y * DEG, p * DEG, r * DEG);
  return fromColumns(a.front, a.left, a.up);
}
const T = (R) => [R[0], R[3], R[6], R[1], R[4], R[7], R[2], R[5], R[8]];

describe('orientation pipeline', () => {
  it('undoes an inverted device before recentring', () => {
    const p = createPipeline({ correction: { invert: true }, smoothing: false });
    const out = p.process(T(ypr(40, 0, 0)), 0);
    expect(azimuthDeg(mv(out, [1, 0, 0]))).toBeCloseTo(40, 10);
  });

  it('recentres on demand, keeping pitch with the default yaw mode', () => {
    const p = createPipeline({ smoothing: false });
    p.process(ypr(40, 15, 0), 0);
    const now = p.recentre();
    expect(azimuthDeg(mv(now, [1, 0, 0]))).toBeCloseTo(0, 10);
    expect(elevationDeg(mv(now, [1, 0, 0]))).toBeCloseTo(-15, 10);
    const later = p.process(ypr(70, 15, 0), 10);
    expect(azimuthDeg(mv(later, [1, 0, 0]))).toBeCloseTo(30, 10);
    p.clearRecentre();
    expect(azimuthDeg(mv(p.process(ypr(70, 0, 0), 20), [1, 0, 0]))).toBeCloseTo(70, 10);
  });

  it('auto-recentres on the first sample (phone compass headings)', () => {
    const p = createPipeline({ smoothing: false, autoRecentre: 'yaw' });
    expect(rotationDistance(p.process(ypr(123, 0, 0), 0), ypr(0, 0, 0))).toBeLessThan(1e-12);
    expect(azimuthDeg(mv(p.process(ypr(133, 0, 0), 10), [1, 0, 0]))).toBeCloseTo(10, 10);
  });

  it('a recentre before any data applies to the first sample', () => {
    const p = createPipeline({ smoothing: false });
    expect(p.recentre('full')).toBeNull();
    expect(rotationDistance(p.process(ypr(10, 20, 30), 0), ypr(0, 0, 0))).toBeLessThan(1e-12);
  });

  it('smooths by default', () => {
    const p = createPipeline();
    for (let t = 0; t < 500; t += 10) p.process(ypr(0, 0, 0), t);
    // One jittery sample of 0.5° is mostly suppressed at rest.
    expect(rotationDistance(p.process(ypr(0.5, 0, 0), 500), ypr(0, 0, 0)) / DEG).toBeLessThan(0.25);
  });

  it('rejects a matrix that is not a rotation', () => {
    const p = createPipeline();
    expect(() => p.process([1, 0, 0, 0, 1, 0, 0, 0, -1], 0)).toThrow(/not a rotation/);
    expect(() => p.process([NaN, 0, 0, 0, 1, 0, 0, 0, 1], 0)).toThrow(/not a rotation/);
  });
});
