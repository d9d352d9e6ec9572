// Decoder quality on the bundled, measured HRTFs (FHK KU100, 2354-point Lebedev grid; MIT KEMAR,
// 710 points, nothing below -40 degrees). A plane wave from a measured direction is encoded with the
// channel set's basis and decoded through the designed filters; the result is compared with the
// measured HRIR of that direction. Cues come from src/dsp/binauralCues.js (tested on its own).
import { describe, it, expect } from 'vitest';
import { readSofa } from '../../src/hrtf/sofa/readSofa.js';
import { designDecoder } from '../../src/hrtf/design.js';
import { shBasis } from '../../src/ambisonics/sh.js';
import { ildDb, itdSeconds, thirdOctaveCentres, bandEnergies, logSpectralDistanceDb } from '../../src/dsp/binauralCues.js';
import { bundled } from './files.js';

const BAND_FFT = 2048;
const CENTRES = thirdOctaveCentres(250, 16000);
const DEG = Math.PI / 180;

const ku100 = await readSofa(bundled('FHK_HRIR_L2354.sofa'), { name: 'ku100' });
const kemar = await readSofa(bundled('MIT_KEMAR_normal_pinna.sofa'), { name: 'kemar' });

/**
 * Equal-solid-angle probe set: the measured direction nearest to each point of a Fibonacci lattice
 * (every lattice point stands for 4 pi / count sr), keeping only lattice points with a measurement
 * within maxDistance (chord), so a grid's hole is left out rather than stood in for by its rim.
 * @param {import('../../src/hrtf/types.js').HrirSet} set @param {number} count @param {number} maxDistance
 * @returns {number[]} measured indices (repeats allowed: each carries one lattice cell)
 */
function uniformProbes(set, count, maxDistance) {
  const golden = Math.PI * (3 - Math.sqrt(5));
  const out = [];
  for (let s = 0; s < count; s++) {
    const z = 1 - (2 * s + 1) / count, r = Math.sqrt(1 - z * z);
    const p = [r * Math.cos(golden * s), r * Math.sin(golden * s), z];
    let best = Infinity, idx = -1;
    for (let q = 0; q < set.count; q++) {
      const c = Math.cos(set.elevation[q]);
      const d = (c * Math.cos(set.azimuth[q]) - p[0]) ** 2 + (c * Math.sin(set.azimuth[q]) - p[1]) ** 2 + (Math.sin(set.elevation[q]) - p[2]) ** 2;
      if (d < best) { best = d; idx = q; }
    }
    if (Math.sqrt(best) <= maxDistance) out.push(idx);
  }
  return out;
}

/** Measured directions on the horizon. @param {import('../../src/hrtf/types.js').HrirSet} set */
const horizon = (set) => Array.from({ length: set.count }, (_, q) => q).filter((q) => Math.abs(set.elevation[q]) < 0.1 * DEG);

/**
 * Decoded binaural IR of a plane wave from (az, el): sum_i Y_i(az, el) f_i, per ear.
 * @param {import('../../src/hrtf/types.js').DecoderFilters} dec @param {number} az @param {number} el
 */
function decoded(dec, az, el) {
  const y = shBasis(dec.type, dec.order, az, el);
  const left = new Float64Array(dec.length), right = new Float64Array(dec.length);
  for (let i = 0; i < dec.channels; i++) {
    for (let t = 0; t < dec.length; t++) { left[t] += y[i] * dec.left[i][t]; right[t] += y[i] * dec.right[i][t]; }
  }
  return { left, right };
}

/** @param {import('../../src/hrtf/types.js').HrirSet} set @param {number} q */
const measured = (set, q) => ({
  left: set.left.subarray(q * set.length, (q + 1) * set.length),
  right: set.right.subarray(q * set.length, (q + 1) * set.length),
});

/**
 * Mean errors over probe directions: ITD (us), ILD (dB) and LSD (dB, both ears) over the third
 * octaves with centre >= lsdFromHz.
 * @param {import('../../src/hrtf/types.js').HrirSet} set
 * @param {import('../../src/hrtf/types.js').DecoderFilters} dec
 * @param {number[]} probes
 * @param {number} [lsdFromHz]
 */
function errors(set, dec, probes, lsdFromHz = 0) {
  const bands = CENTRES.map((f, b) => [f, b]).filter(([f]) => f >= lsdFromHz).map(([, b]) => b);
  const pick = (/** @type {Float64Array} */ e) => bands.map((b) => e[b]);
  const fs = set.sampleRate;
  let itd = 0, ild = 0, lsd = 0;
  for (const q of probes) {
    const got = decoded(dec, set.azimuth[q], set.elevation[q]);
    const want = measured(set, q);
    itd += Math.abs(itdSeconds(got.left, got.right, fs) - itdSeconds(want.left, want.right, fs)) * 1e6;
    ild += Math.abs(ildDb(got.left, got.right) - ildDb(want.left, want.right));
    for (const ear of /** @type {const} */ (['left', 'right'])) {
      lsd += 0.5 * logSpectralDistanceDb(pick(bandEnergies(got[ear], fs, CENTRES, BAND_FFT)), pick(bandEnergies(want[ear], fs, CENTRES, BAND_FFT)));
    }
  }
  return { itd: itd / probes.length, ild: ild / probes.length, lsd: lsd / probes.length };
}

/** Strictly decreasing. @param {number[]} xs */
const falls = (xs) => xs.every((x, i) => i === 0 || x < xs[i - 1]);
/** @param {{itd: number, ild: number, lsd: number}[]} rows */
const show = (rows) => rows.map((r) => `${r.lsd.toFixed(2)} dB/${r.itd.toFixed(0)} us/${r.ild.toFixed(2)} dB`).join(', ');

const ORDERS = [1, 2, 3, 4];
/** @type {Map<string, import('../../src/hrtf/types.js').DecoderFilters>} */
const cache = new Map();
/**
 * @param {import('../../src/hrtf/types.js').HrirSet} set
 * @param {import('../../src/hrtf/design.js').DesignOptions} options
 */
function design(set, options) {
  const key = `${set === ku100 ? 'ku100' : 'kemar'} ${JSON.stringify(options)}`;
  if (!cache.has(key)) cache.set(key, designDecoder(set, options));
  return /** @type {import('../../src/hrtf/types.js').DecoderFilters} */ (cache.get(key));
}

// About 200 equal-area cells; the KU100's Lebedev spacing is ~4 degrees, so every cell has a
// measurement well within 0.1 (chord ~ 5.7 degrees).
const kuProbes = uniformProbes(ku100, 200, 0.1);
const kuHorizon = horizon(ku100);

describe('3D decoders on the KU100', () => {
  it('uses about 200 equal-area probes and the 56-direction horizon', () => {
    expect(kuProbes.length).toBe(200);
    expect(kuHorizon.length).toBe(56);
  });

  it('MagLS: LSD and ITD error fall with every order 1 -> 4, and the LSD ends well under 2 dB', () => {
    const rows = ORDERS.map((order) => errors(ku100, design(ku100, { type: '3D', order, method: 'magls', maxRE: false }), kuProbes));
    expect(falls(rows.map((r) => r.lsd)), show(rows)).toBe(true);
    expect(falls(rows.map((r) => r.itd)), show(rows)).toBe(true);
    // Schoerkhuber et al. 2018 and Zaunschirm et al. 2018 report MagLS LSDs well below 2 dB at N = 3-4.
    expect(rows[2].lsd, show(rows)).toBeLessThan(1.6);
    expect(rows[3].lsd, show(rows)).toBeLessThan(1.4);
    // Order 4 reproduces the low-frequency phase: ITD within the ~10 us just-noticeable difference.
    expect(rows[3].itd, show(rows)).toBeLessThan(10);
  });

  it('MagLS beats VLS in spectral distance above the cut-on at every order', () => {
    for (const order of ORDERS) {
      // The bands clearly above the default cut-on max(N c / 2 pi r, 2 kHz).
      const from = 1.3 * Math.max((order * 343) / (2 * Math.PI * 0.0875), 2000);
      const mag = errors(ku100, design(ku100, { type: '3D', order, method: 'magls', maxRE: false }), kuProbes, from);
      const vls = errors(ku100, design(ku100, { type: '3D', order, method: 'vls', maxRE: false }), kuProbes, from);
      expect(mag.lsd, `N=${order}: magls ${mag.lsd.toFixed(2)} dB, vls ${vls.lsd.toFixed(2)} dB above ${from.toFixed(0)} Hz`).toBeLessThan(vls.lsd - 0.5);
    }
  });

  it('a source at +90 degrees is louder at the left ear by the KU100\'s own ILD', () => {
    const q = kuHorizon.find((d) => Math.abs(ku100.azimuth[d] - 90 * DEG) < 0.1 * DEG);
    expect(q).toBeDefined();
    const want = ildDb(measured(ku100, /** @type {number} */ (q)).left, measured(ku100, /** @type {number} */ (q)).right);
    expect(want).toBeGreaterThan(8);
    for (const order of ORDERS) {
      const h = decoded(design(ku100, { type: '3D', order, method: 'magls', maxRE: false }), 90 * DEG, 0);
      const got = ildDb(h.left, h.right);
      // Within 2 dB (a sixth of the ILD) from order 1; VLS misses by 3.8 dB at order 4.
      expect(Math.abs(got - want), `N=${order}: ${got.toFixed(2)} vs ${want.toFixed(2)} dB`).toBeLessThan(2);
    }
  });
});

describe('dual-band max-rE on the KU100', () => {
  it('keeps the ITD of the basic decoder, which full-band max-rE multiplies', () => {
    for (const method of /** @type {const} */ (['magls', 'vls'])) {
      const basic = errors(ku100, design(ku100, { type: '3D', order: 4, method, maxRE: false }), kuProbes);
      const dual = errors(ku100, design(ku100, { type: '3D', order: 4, method, maxRE: true }), kuProbes);
      const full = errors(ku100, design(ku100, { type: '3D', order: 4, method, maxRE: true, maxRECrossoverHz: 0 }), kuProbes);
      const label = `${method}: basic ${basic.itd.toFixed(1)}, dual ${dual.itd.toFixed(1)}, full band ${full.itd.toFixed(1)} us`;
      expect(dual.itd, label).toBeLessThan(basic.itd + 3);
      expect(full.itd, label).toBeGreaterThan(3 * basic.itd);
    }
  });
});

describe('2D and mixed decoders on the KU100 horizon', () => {
  const orders = { '2D': [1, 2, 4, 8], mixed: [1, 2, 4, 8] };
  it('horizontal LSD and ITD error fall with the order', () => {
    for (const type of /** @type {const} */ (['2D', 'mixed'])) {
      for (const method of /** @type {const} */ (['magls', 'vls'])) {
        const rows = orders[type].map((order) => errors(ku100, design(ku100, { type, order, method, maxRE: false }), kuHorizon));
        const label = `${type} ${method}: ${show(rows)}`;
        expect(falls(rows.map((r) => r.lsd)), label).toBe(true);
        expect(falls(rows.map((r) => r.itd)), label).toBe(true);
      }
    }
  });

  it('mixed order N decodes horizontal sources exactly as 2D order N (Z and the sectoral cos^m vanish / equal 1 there)', () => {
    for (const method of /** @type {const} */ (['magls', 'vls'])) {
      for (const order of [2, 8]) {
        const mixed = design(ku100, { type: 'mixed', order, method, maxRE: false });
        const flat = design(ku100, { type: '2D', order, method, maxRE: false });
        for (const az of [0, 37, 90, 181, 300]) {
          const a = decoded(mixed, az * DEG, 0), b = decoded(flat, az * DEG, 0);
          let diff = 0, ref = 0;
          for (let t = 0; t < a.left.length; t++) { diff += (a.left[t] - b.left[t]) ** 2 + (a.right[t] - b.right[t]) ** 2; ref += b.left[t] ** 2 + b.right[t] ** 2; }
          expect(diff / ref, `${method} N=${order} az ${az}`).toBeLessThan(1e-10);
        }
      }
    }
  });

  it('mixed order 8 beats 2D order 8 in ITD for elevated sources (its X and Y shrink with cos el, like the lateral angle)', () => {
    // 2D ignores elevation and renders a source at 50 degrees up with the full horizontal ITD.
    const elevated = kuProbes.filter((q) => Math.abs(ku100.elevation[q]) > 20 * DEG);
    for (const method of /** @type {const} */ (['magls', 'vls'])) {
      const mixed = errors(ku100, design(ku100, { type: 'mixed', order: 8, method, maxRE: false }), elevated);
      const flat = errors(ku100, design(ku100, { type: '2D', order: 8, method, maxRE: false }), elevated);
      expect(mixed.itd, `${method}: mixed ${show([mixed])} vs 2D ${show([flat])}`).toBeLessThan(0.8 * flat.itd);
    }
  });
});

describe('MIT KEMAR: a grid without its bottom cap', () => {
  // Only lattice cells with a measurement within ~6 degrees: the probes stay above -40 degrees.
  const probes = uniformProbes(kemar, 200, 0.1);

  it('MagLS LSD and ITD error fall with the order over the measured part of the sphere', () => {
    expect(probes.length).toBeGreaterThan(150);
    const rows = ORDERS.map((order) => errors(kemar, design(kemar, { type: '3D', order, method: 'magls', maxRE: false }), probes));
    expect(falls(rows.map((r) => r.lsd)), show(rows)).toBe(true);
    expect(falls(rows.map((r) => r.itd)), show(rows)).toBe(true);
  });

  it('stays bounded inside the hole: below -40 degrees the level stays within 6 dB of the -40 degree ring', () => {
    const ring = Array.from({ length: kemar.count }, (_, q) => q).filter((q) => Math.abs(kemar.elevation[q] + 40 * DEG) < 0.1 * DEG);
    expect(ring.length).toBeGreaterThan(40);
    const energy = (/** @type {ArrayLike<number>} */ x) => Array.prototype.reduce.call(x, (/** @type {number} */ s, /** @type {number} */ v) => s + v * v, 0);
    let rim = 0;
    for (const q of ring) rim += energy(measured(kemar, q).left) + energy(measured(kemar, q).right);
    rim /= ring.length;
    for (const order of ORDERS) {
      const dec = design(kemar, { type: '3D', order, method: 'magls', maxRE: false });
      for (const el of [-55, -70, -90]) {
        for (const az of [0, 90, 180, 270]) {
          const h = decoded(dec, az * DEG, el * DEG);
          const db = 10 * Math.log10((energy(h.left) + energy(h.right)) / rim);
          expect(Math.abs(db), `N=${order} (${az}, ${el}): ${db.toFixed(1)} dB`).toBeLessThan(6);
        }
      }
    }
  });
});
