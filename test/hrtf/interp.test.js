import { describe, it, expect } from 'vitest';
import { createHrirInterpolator, interpolateHrir } from '../../src/hrtf/interpolate.js';

const deg = Math.PI / 180;

/**
 * Set whose IR at each direction is a unit impulse at a delay that grows linearly with the
 * direction's azimuth and elevation (in degrees), so every IR is distinct and recognisable.
 * @param {number[][]} dirsDeg [az, el] in degrees
 */
function delaySet(dirsDeg, length = 400) {
  const M = dirsDeg.length;
  const left = new Float32Array(M * length), right = new Float32Array(M * length);
  dirsDeg.forEach(([a, e], q) => {
    // Delays 0..360 and 40..330 samples: inside the IR.
    left[q * length + Math.round((a + 180) / 2 + (e + 90))] = 1;
    right[q * length + Math.round(40 + (180 - a) / 2 + (90 - e) / 2)] = 0.5;
  });
  return {
    sampleRate: 48000, length, count: M,
    azimuth: Float64Array.from(dirsDeg, (d) => d[0] * deg), elevation: Float64Array.from(dirsDeg, (d) => d[1] * deg),
    radius: 1, left, right, meta: { title: 't', license: 'CC0', source: 'test', convention: 'x' },
  };
}

/** Rings every 10 degrees of elevation from -40 to 90, 10 degrees of azimuth apart (KEMAR-like gap). */
function ringDirs() {
  const d = [];
  for (let e = -40; e < 90; e += 10) for (let a = -180; a < 180; a += 10) d.push([a, e]);
  d.push([0, 90]);
  return d;
}

describe('HRIR interpolation', () => {
  const dirs = ringDirs();
  const set = delaySet(dirs);
  const interp = createHrirInterpolator(set);

  it('returns the measurement itself at every measured direction', () => {
    dirs.forEach(([a, e], q) => {
      const h = interp.hrir(a * deg, e * deg);
      expect(Array.from(h.left)).toEqual(Array.from(set.left.subarray(q * set.length, (q + 1) * set.length)));
      expect(Array.from(h.right)).toEqual(Array.from(set.right.subarray(q * set.length, (q + 1) * set.length)));
    });
  });

  it('without alignment, is the mean of the two measurements halfway between them on a ring', () => {
    // At az 15 deg on the 0 deg ring, 10 and 20 deg are nearest and the next two (0 and 30 deg) tie,
    // so the third neighbour's weight (R - d3) vanishes by symmetry.
    const qa = dirs.findIndex(([a, e]) => a === 10 && e === 0), qb = dirs.findIndex(([a, e]) => a === 20 && e === 0);
    const h = createHrirInterpolator(set, { align: false }).hrir(15 * deg, 0);
    const L = set.length;
    for (let t = 0; t < L; t++) {
      expect(h.left[t]).toBeCloseTo((set.left[qa * L + t] + set.left[qb * L + t]) / 2, 6);
    }
  });

  it('with alignment, puts one impulse halfway between the two measured delays', () => {
    // Left-ear delays at az 10 and 20 deg on the horizon: 185 and 190 samples; halfway: 187.5.
    const h = interp.hrir(15 * deg, 0).left;
    expect(h[187]).toBeCloseTo(h[188], 5);
    expect(h[187]).toBeGreaterThan(0.55); // sinc(0.5) = 0.64 under the window
    for (let t = 0; t < h.length; t++) if (t !== 187 && t !== 188) expect(Math.abs(h[t])).toBeLessThan(0.25);
    for (let t = 0; t < h.length; t++) if (t < 179 || t > 196) expect(h[t]).toBe(0);
    expect(h.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 2);
    // Without alignment the two copies stay apart: a comb filter.
    const plain = createHrirInterpolator(set, { align: false }).hrir(15 * deg, 0).left;
    expect(plain[185]).toBeCloseTo(0.5, 6);
    expect(plain[190]).toBeCloseTo(0.5, 6);
  });

  it('only blends nearby measurements, with positive weights summing to one', () => {
    for (let k = 0; k < 50; k++) {
      const a = -180 + 7.3 * k, e = -40 + ((k * 13) % 125);
      const { indices, weights } = interp.weights(a * deg, e * deg);
      expect(weights.reduce((s, w) => s + w, 0)).toBeCloseTo(1, 12);
      for (const w of weights) expect(w).toBeGreaterThanOrEqual(0);
      const u = [Math.cos(a * deg) * Math.cos(e * deg), Math.sin(a * deg) * Math.cos(e * deg), Math.sin(e * deg)];
      for (const q of indices) {
        const v = [Math.cos(set.azimuth[q]) * Math.cos(set.elevation[q]), Math.sin(set.azimuth[q]) * Math.cos(set.elevation[q]), Math.sin(set.elevation[q])];
        // Within one grid cell diagonal (~14 deg) plus margin.
        expect(Math.acos(Math.min(1, u[0] * v[0] + u[1] * v[1] + u[2] * v[2])) / deg).toBeLessThan(16);
      }
    }
  });

  it('changes continuously as the direction moves (no nearest-neighbour jumps)', () => {
    /** Largest change of any tap between steps of `step` degrees along a sweep. */
    const worstStep = (ip, step) => {
      let prev = ip.hrir(-30 * deg, 3 * deg).left;
      let worst = 0;
      for (let a = -30 + step; a <= 30; a += step) {
        const cur = ip.hrir(a * deg, 3 * deg).left;
        for (let t = 0; t < cur.length; t++) worst = Math.max(worst, Math.abs(cur[t] - prev[t]));
        prev = cur;
      }
      return worst;
    };
    // A nearest-neighbour switch moves a unit impulse: a jump of 1 however small the step. A
    // continuous interpolation's largest change shrinks with the step.
    for (const ip of [interp, createHrirInterpolator(set, { align: false })]) {
      const coarse = worstStep(ip, 0.04), fine = worstStep(ip, 0.01);
      expect(fine).toBeLessThan(0.05);
      expect(fine).toBeLessThan(0.4 * coarse);
    }
  });

  it('falls back to the lowest measured ring below the grid', () => {
    for (const a of [-170, -20, 0, 45, 133]) {
      const { indices } = interp.weights(a * deg, -80 * deg);
      for (const q of indices) expect(set.elevation[q] / deg).toBeCloseTo(-40, 9);
    }
    // Straight down, every point of the -40 ring is equally near: equal weights among the tied ones.
    const { weights } = interp.weights(0, -90 * deg);
    for (const w of weights) expect(w).toBeCloseTo(1 / weights.length, 12);
  });

  it('works with fewer measurements than neighbours and one-off calls', () => {
    const tiny = delaySet([[0, 0], [90, 0]]);
    const h = interpolateHrir(tiny, 45 * deg, 0, { neighbours: 3, align: false });
    const L = tiny.length;
    for (let t = 0; t < L; t++) expect(h.left[t]).toBeCloseTo((tiny.left[t] + tiny.left[L + t]) / 2, 6);
  });

  it('rejects malformed sets and directions', () => {
    expect(() => createHrirInterpolator(/** @type {any} */ ({ ...set, left: new Float32Array(3) }))).toThrow(/left must hold/);
    expect(() => createHrirInterpolator(/** @type {any} */ ({ ...set, sampleRate: 0 }))).toThrow(/sampleRate/);
    const bad = delaySet([[0, 0]]);
    bad.right[2] = NaN;
    expect(() => createHrirInterpolator(bad)).toThrow(/not finite/);
    expect(() => interp.hrir(NaN, 0)).toThrow(/finite/);
    expect(() => createHrirInterpolator(set, { neighbours: 0 })).toThrow(/neighbours/);
    expect(() => createHrirInterpolator(set, /** @type {any} */ ({ align: 'yes' }))).toThrow(/align/);
  });
});
