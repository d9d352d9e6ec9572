import { describe, it, expect } from 'vitest';
import { designDecoder } from '../../src/hrtf/design.js';
import { magLsCutOn } from '../../src/hrtf/decoder/magls.js';
import { shBasis } from '../../src/ambisonics/sh.js';
import { maxReChannelWeights } from '../../src/ambisonics/maxre.js';
import { tDesignDirections } from '../../src/ambisonics/tdesign.js';
import { modelHrir, modelSet, fibonacciGrid } from '../ambisonics/support/synthetic-hrir.js';
import { renderPlaneWave, magnitude, energy } from '../ambisonics/support/decoder-metrics.js';
import { rng } from '../ambisonics/support/math.js';

const N_TAPS = 64;
const FS = 48000;
// Measured grid without the bottom cap below -40 degrees, like MIT KEMAR.
const set = modelSet(fibonacciGrid(500, -0.7), N_TAPS, FS);
const probe3D = fibonacciGrid(30, -0.6);
const probeHorizon = { azimuth: Float64Array.from({ length: 24 }, (_, i) => -Math.PI + (i + 0.37) * (Math.PI / 12)), elevation: new Float64Array(24) };

/** Normalised squared error (dB) of decoded plane waves against the model, both ears. */
function errorDb(filters, probe) {
  let err = 0, ref = 0;
  for (let d = 0; d < probe.azimuth.length; d++) {
    for (const ear of /** @type {const} */ (['left', 'right'])) {
      const want = modelHrir(ear, probe.azimuth[d], probe.elevation[d], N_TAPS);
      const got = renderPlaneWave(filters, probe.azimuth[d], probe.elevation[d], ear);
      for (let t = 0; t < N_TAPS; t++) { err += (got[t] - want[t]) ** 2; ref += want[t] ** 2; }
    }
  }
  return 10 * Math.log10(err / ref);
}

/** RMS log-spectral distance (dB) between cut-on x 1.2 and 16 kHz. */
function lsdAboveCutOn(filters, probe) {
  const n = 128;
  const lo = 1.2 * magLsCutOn(filters.order);
  let sum = 0, count = 0;
  for (let d = 0; d < probe.azimuth.length; d++) {
    for (const ear of /** @type {const} */ (['left', 'right'])) {
      const A = magnitude(modelHrir(ear, probe.azimuth[d], probe.elevation[d], N_TAPS), n);
      const B = magnitude(renderPlaneWave(filters, probe.azimuth[d], probe.elevation[d], ear), n);
      for (let k = 1; k <= n / 2; k++) {
        const f = (k * FS) / n;
        if (f < lo || f > 16000) continue;
        sum += (20 * Math.log10(B[k] / A[k])) ** 2;
        count++;
      }
    }
  }
  return Math.sqrt(sum / count);
}

/** Strictly decreasing. @param {number[]} xs */
const falls = (xs) => xs.every((x, i) => i === 0 || x < xs[i - 1]);

describe('decoder design: output shape', () => {
  it('returns per-channel Float32 filters for each ear at the set rate', () => {
    for (const [type, order, K] of [['3D', 3, 16], ['2D', 5, 11], ['mixed', 4, 10]]) {
      for (const method of /** @type {const} */ (['vls', 'magls'])) {
        const f = designDecoder(set, { type, order, method, maxRE: false });
        expect(f).toMatchObject({ type, order, channels: K, sampleRate: FS, method, maxRE: false, length: N_TAPS });
        expect(f.left.length).toBe(K);
        expect(f.right.length).toBe(K);
        for (const h of [...f.left, ...f.right]) {
          expect(h).toBeInstanceOf(Float32Array);
          expect(h.length).toBe(N_TAPS);
          for (const v of h) expect(Number.isFinite(v)).toBe(true);
        }
      }
    }
  });
});

describe('decoder design: exact cases', () => {
  // A set whose IRs are exactly order-N sound fields: h(u) = sum_i Y_i(u) b_i. Any exact decoder
  // must return b_i as its filters.
  const rand = rng(21);
  const N = 3, K = 16, L = 32;
  const b = { left: [], right: [] };
  for (const ear of ['left', 'right']) {
    for (let i = 0; i < K; i++) b[ear].push(Float64Array.from({ length: L }, (_, t) => (t < 24 ? rand() - 0.5 : 0)));
  }
  /** @param {{azimuth: Float64Array, elevation: Float64Array}} grid */
  const fieldSet = (grid) => {
    const M = grid.azimuth.length;
    const left = new Float32Array(M * L), right = new Float32Array(M * L);
    for (let q = 0; q < M; q++) {
      const y = shBasis('3D', N, grid.azimuth[q], grid.elevation[q]);
      for (let i = 0; i < K; i++) for (let t = 0; t < L; t++) {
        left[q * L + t] += y[i] * b.left[i][t];
        right[q * L + t] += y[i] * b.right[i][t];
      }
    }
    return { sampleRate: FS, length: L, count: M, azimuth: grid.azimuth, elevation: grid.elevation, radius: 1, left, right, meta: { title: 'field', license: 'CC0', source: 'test', convention: 'x' } };
  };

  it('VLS on a grid holding the t-design recovers the SH-domain filters (sampling = mode matching)', () => {
    const f = designDecoder(fieldSet(tDesignDirections(2 * N + 1)), { type: '3D', order: N, method: 'vls', maxRE: false });
    for (const ear of /** @type {const} */ (['left', 'right'])) {
      for (let i = 0; i < K; i++) for (let t = 0; t < L; t++) expect(f[ear][i][t]).toBeCloseTo(b[ear][i][t], 5);
    }
  });

  it('MagLS without magnitude fit or regularisation is the exact least-squares fit', () => {
    const f = designDecoder(fieldSet(fibonacciGrid(300)), {
      type: '3D', order: N, method: 'magls', maxRE: false, cutOnHz: Infinity, regularization: 0, fftSize: L,
    });
    for (const ear of /** @type {const} */ (['left', 'right'])) {
      for (let i = 0; i < K; i++) for (let t = 0; t < L; t++) expect(f[ear][i][t]).toBeCloseTo(b[ear][i][t], 5);
    }
  });
});

describe('decoder design: accuracy on a spherical-head-like model', () => {
  it('3D: the decoded plane wave approaches the model HRIR as the order grows', () => {
    for (const method of /** @type {const} */ (['vls', 'magls'])) {
      const errs = [1, 2, 3, 4].map((order) => errorDb(designDecoder(set, { type: '3D', order, method, maxRE: false }), probe3D));
      expect(falls(errs), `${method}: ${errs.map((e) => e.toFixed(2))}`).toBe(true);
    }
  });

  it('2D and mixed: the horizontal plane wave approaches the model as the order grows', () => {
    for (const type of /** @type {const} */ (['2D', 'mixed'])) {
      for (const method of /** @type {const} */ (['vls', 'magls'])) {
        const errs = [1, 2, 4, 6].map((order) => errorDb(designDecoder(set, { type, order, method, maxRE: false }), probeHorizon));
        expect(falls(errs), `${type} ${method}: ${errs.map((e) => e.toFixed(2))}`).toBe(true);
      }
    }
  });

  it('MagLS beats VLS in log-spectral distance above the cut-on at equal order', () => {
    const cases = [['3D', 1, probe3D], ['3D', 2, probe3D], ['3D', 3, probe3D], ['3D', 4, probe3D],
      ['mixed', 2, probeHorizon], ['mixed', 4, probeHorizon], ['mixed', 6, probeHorizon],
      ['2D', 1, probeHorizon], ['2D', 2, probeHorizon], ['2D', 4, probeHorizon], ['2D', 6, probeHorizon]];
    for (const [type, order, probe] of cases) {
      const vls = lsdAboveCutOn(designDecoder(set, { type, order, method: 'vls', maxRE: false }), probe);
      const mag = lsdAboveCutOn(designDecoder(set, { type, order, method: 'magls', maxRE: false }), probe);
      expect(mag, `${type} N${order}: magls ${mag.toFixed(2)} dB, vls ${vls.toFixed(2)} dB`).toBeLessThan(vls);
    }
  });

  it('a source at +90 degrees is louder at the left ear by close to the set\'s own ILD', () => {
    const ild = (l, r) => 10 * Math.log10(energy(l) / energy(r));
    const want = ild(modelHrir('left', Math.PI / 2, 0, N_TAPS), modelHrir('right', Math.PI / 2, 0, N_TAPS));
    expect(want).toBeGreaterThan(5);
    for (const [type, orders] of [['3D', [1, 2, 3, 4]], ['mixed', [1, 4, 8]], ['2D', [1, 4, 8]]]) {
      for (const method of /** @type {const} */ (['vls', 'magls'])) {
        for (const maxRE of [false, true]) {
          const got = orders.map((order) => {
            const f = designDecoder(set, { type, order, method, maxRE });
            return ild(renderPlaneWave(f, Math.PI / 2, 0, 'left'), renderPlaneWave(f, Math.PI / 2, 0, 'right'));
          });
          const label = `${type} ${method} maxRE=${maxRE}: ${got.map((g) => g.toFixed(2))} vs ${want.toFixed(2)}`;
          for (const g of got) expect(g, label).toBeGreaterThan(1);
          expect(Math.abs(got[got.length - 1] - want), label).toBeLessThan(2);
        }
      }
    }
  });
});

describe('decoder design: MagLS keeps the bulk delay', () => {
  it('puts the filters where the HRIRs are, even with a magnitude-only fit at every frequency', () => {
    // Cut-on 0: magnitude fit at every frequency. Without restoring the common delay the filter would be zero-phase,
    // centred on t = 0 and wrapped to the end of the buffer.
    const f = designDecoder(set, { type: '3D', order: 0, method: 'magls', maxRE: false, cutOnHz: 0 });
    for (const h of [f.left[0], f.right[0]]) {
      let e = 0, et = 0, tail = 0;
      h.forEach((v, t) => { e += v * v; et += t * v * v; if (t >= (3 * N_TAPS) / 4) tail += v * v; });
      // The model's pulses sit at 20 +- 12 samples (plus the echo 1..7 samples later).
      expect(et / e).toBeGreaterThan(12);
      expect(et / e).toBeLessThan(32);
      expect(tail / e).toBeLessThan(0.01);
    }
  });
});

describe('decoder design: ears and max-rE', () => {
  it('designs each ear from its own data (no left/right symmetry assumed)', () => {
    // Both methods are homogeneous in the data (MagLS keeps phases, scales magnitudes), so scaling
    // one ear's IRs must scale that ear's filters and leave the other ear's alone.
    const changed = { ...set, right: set.right.map((v) => 1.5 * v) };
    for (const method of /** @type {const} */ (['vls', 'magls'])) {
      const a = designDecoder(set, { type: '3D', order: 2, method, maxRE: false });
      const b = designDecoder(changed, { type: '3D', order: 2, method, maxRE: false });
      for (let i = 0; i < 9; i++) {
        expect(Array.from(b.left[i])).toEqual(Array.from(a.left[i]));
        for (let t = 0; t < N_TAPS; t++) expect(b.right[i][t]).toBeCloseTo(1.5 * a.right[i][t], 5);
      }
    }
  });

  it('full-band max-rE (crossover 0) scales channel i by a_n(i) (paper eq. (2))', () => {
    for (const [type, order] of [['3D', 3], ['2D', 5], ['mixed', 3]]) {
      for (const normalization of /** @type {const} */ (['amplitude', 'energy'])) {
        const plain = designDecoder(set, { type, order, method: 'magls', maxRE: false });
        const tapered = designDecoder(set, { type, order, method: 'magls', maxRE: true, maxRENormalization: normalization, maxRECrossoverHz: 0 });
        const a = maxReChannelWeights(type, order, { normalization });
        for (let i = 0; i < plain.channels; i++) {
          for (let t = 0; t < N_TAPS; t++) expect(tapered.right[i][t]).toBeCloseTo(a[i] * plain.right[i][t], 6);
        }
      }
    }
  });

  it('dual-band max-rE leaves the spectrum below the crossover and scales it by a_n(i) above', () => {
    // Complex DFT of the filters, written out here; compare tapered with plain bin by bin.
    const n = 256;
    /** @param {ArrayLike<number>} x @param {number} k */
    const dft = (x, k) => {
      let re = 0, im = 0;
      for (let t = 0; t < x.length; t++) { re += x[t] * Math.cos((2 * Math.PI * k * t) / n); im -= x[t] * Math.sin((2 * Math.PI * k * t) / n); }
      return [re, im];
    };
    const crossover = 3000;
    for (const [type, order] of [['3D', 3], ['mixed', 4]]) {
      for (const method of /** @type {const} */ (['vls', 'magls'])) {
        const plain = designDecoder(set, { type, order, method, maxRE: false });
        const tapered = designDecoder(set, { type, order, method, maxRE: true, maxRECrossoverHz: crossover });
        const a = maxReChannelWeights(type, order);
        for (let i = 0; i < plain.channels; i++) {
          let peak = 0;
          for (let k = 0; k <= n / 2; k++) peak = Math.max(peak, Math.hypot(...dft(plain.left[i], k)));
          for (let k = 0; k <= n / 2; k++) {
            const f = (k * FS) / n;
            // One octave of transition centred on the crossover; leave a margin either side.
            const g = f < crossover / 2 ? 1 : f > 2 * crossover ? a[i] : null;
            if (g === null) continue;
            const [pr, pi] = dft(plain.left[i], k), [tr, ti] = dft(tapered.left[i], k);
            const label = `${type} ${method} channel ${i} at ${f.toFixed(0)} Hz (a = ${a[i].toFixed(3)})`;
            expect(Math.hypot(tr - g * pr, ti - g * pi) / peak, label).toBeLessThan(0.05);
          }
        }
      }
    }
  });
});

describe('decoder design: bad input', () => {
  it('names the problem', () => {
    expect(() => designDecoder(set, /** @type {any} */ ({ type: '3D', order: 2, method: 'allrad', maxRE: false }))).toThrow(/'vls' or 'magls'/);
    expect(() => designDecoder(set, { type: '3D', order: 7, method: 'vls', maxRE: false })).toThrow(/0 to 4/);
    expect(() => designDecoder(set, /** @type {any} */ ({ type: '3D', order: 1, method: 'vls', maxRE: 'yes' }))).toThrow(/boolean/);
    expect(() => designDecoder(set, /** @type {any} */ (undefined))).toThrow(/options/);
    expect(() => designDecoder(/** @type {any} */ ({ ...set, count: 3 }), { type: '3D', order: 1, method: 'vls', maxRE: false })).toThrow(/azimuth must have 3/);
    expect(() => designDecoder(set, { type: '3D', order: 1, method: 'magls', maxRE: false, fftSize: 48 })).toThrow(/power of two/);
    expect(() => designDecoder(set, { type: '3D', order: 1, method: 'magls', maxRE: false, regularization: -1 })).toThrow(/regularization/);
    expect(() => designDecoder(set, { type: '3D', order: 1, method: 'magls', maxRE: false, cutOnHz: NaN })).toThrow(/cutOnHz/);
    expect(() => designDecoder(set, { type: '3D', order: 1, method: 'vls', maxRE: true, maxRECrossoverHz: -5 })).toThrow(/maxRECrossoverHz/);
    expect(() => designDecoder(set, /** @type {any} */ ({ type: '3D', order: 1, method: 'vls', maxRE: true, maxRECrossoverHz: 'low' }))).toThrow(/maxRECrossoverHz/);
  });
});
