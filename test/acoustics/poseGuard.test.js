import { describe, it, expect } from 'vitest';
import { finitePose, POSITION_LIMIT } from '../../src/acoustics/poseGuard.js';

const fallback = { x: 1, y: 2, z: 1.6, yaw: 0.5, pitch: 0.1, roll: -0.2 };

describe('finitePose', () => {
  it('passes a finite pose through unchanged', () => {
    const p = { x: 3, y: -1, z: 0, yaw: 7, pitch: -1, roll: 2 };
    expect(finitePose(p, fallback)).toEqual(p);
  });
  it('replaces each NaN or ±Infinity component by the fallback component only', () => {
    const p = finitePose({ x: NaN, y: 5, z: Infinity, yaw: -Infinity, pitch: 0.3, roll: NaN }, fallback);
    expect(p).toEqual({ x: 1, y: 5, z: 1.6, yaw: 0.5, pitch: 0.3, roll: -0.2 });
  });
  it('treats missing or non-numeric components like NaN', () => {
    expect(finitePose(/** @type {any} */ ({ x: '3', y: null }), fallback)).toEqual(fallback);
    expect(finitePose(/** @type {any} */ (undefined), fallback)).toEqual(fallback);
  });
  it('clamps huge positions to ±POSITION_LIMIT', () => {
    const p = finitePose({ ...fallback, x: 1e300, y: -1e300 }, fallback);
    expect(p.x).toBe(POSITION_LIMIT);
    expect(p.y).toBe(-POSITION_LIMIT);
  });
  it('writes into `out` when given (holding the last finite pose is `finitePose(next, last, last)`)', () => {
    const last = { ...fallback };
    expect(finitePose({ ...fallback, x: 9, yaw: NaN }, last, last)).toBe(last);
    expect(last.x).toBe(9);
    expect(last.yaw).toBe(0.5);
  });
});
