import { describe, it, expect } from 'vitest';
import { readSofa, readSofaDetailed } from '../../src/hrtf/sofa/readSofa.js';
import { HrtfError } from '../../src/hrtf/sofa/HrtfError.js';
import { makeSofa, basicVars } from './makeSofa.js';

const DEG = Math.PI / 180;
// Azimuths are equal modulo 2π (±180° are the same direction).
const expectAzimuth = (got, wantRad) => expect(Math.abs(Math.atan2(Math.sin(got - wantRad), Math.cos(got - wantRad)))).toBeLessThan(1e-6);

describe('geometry: positions into the head frame', () => {
  it('spherical degrees: azimuth and elevation come out in radians, counter-clockwise', async () => {
    const az = [0, 45, 90, 135, 180, 270, 10];
    const el = [0, 10, -20, 30, 0, 45, -80];
    const set = await readSofa(await makeSofa({ vars: basicVars({ az, el }) }));
    expect(set.count).toBe(7);
    az.forEach((a, m) => {
      expectAzimuth(set.azimuth[m], a * DEG);
      expect(set.elevation[m]).toBeCloseTo(el[m] * DEG, 6);
    });
    expect(set.radius).toBe(1.5);
  });

  it('receiver 0 is the left ear, receiver 1 the right', async () => {
    const set = await readSofa(await makeSofa({ vars: basicVars() }));
    // basicVars: left = +(m+1)/(M+1), right = −(m+1)/(M+1) at tap m.
    expect(set.left[16 * 2 + 2]).toBeCloseTo(3 / 9, 7);
    expect(set.right[16 * 2 + 2]).toBeCloseTo(-3 / 9, 7);
  });

  it('cartesian positions with lenient units ("meter") give atan2 directions', async () => {
    const v = basicVars();
    // All at 2 m, so they share one radius.
    const pts = [[1, 0, 0], [1, 1, 0], [0, 2, 0], [-1, 0, 0], [0, -1, 0], [1, 0, 1], [0, 0, -3], [1, -1, -1]]
      .map((p) => p.map((c) => (2 * c) / Math.hypot(...p)));
    v.SourcePosition = { data: pts.flat(), shape: [8, 3], attrs: { Type: 'cartesian', Units: 'meter' } };
    const set = await readSofa(await makeSofa({ vars: v }));
    pts.forEach(([x, y, z], m) => {
      if (x !== 0 || y !== 0) expectAzimuth(set.azimuth[m], Math.atan2(y, x));
      expect(set.elevation[m]).toBeCloseTo(Math.atan2(z, Math.hypot(x, y)), 6);
    });
    expect(set.radius).toBe(2);
  });

  it('ListenerView +y: a source on global +y is in front, one on global −x is to the left', async () => {
    const v = basicVars();
    v.ListenerView = { data: [0, 1, 0], shape: [1, 3], attrs: { Type: 'cartesian', Units: 'metre' } };
    v.ListenerUp = { data: [0, 0, 1], shape: [1, 3] };
    // Source azimuths in the global frame: 90° (global +y) → head front; 180° (global −x) → head left.
    const { hrirSet: set, report } = await readSofaDetailed(await makeSofa({ vars: v }));
    expect(report.listenerRotated).toBe(true);
    const az = [0, 60, 120, 180, 240, 300, 30, 90];
    az.forEach((a, m) => expectAzimuth(set.azimuth[m], (a - 90) * DEG));
  });

  it('ListenerUp −z (head upside down) mirrors elevation and left/right', async () => {
    const v = basicVars({ el: [30, 0, 0, 0, 0, 0, 0, 0] });
    v.ListenerUp = { data: [0, 0, -1], shape: [1, 3] };
    const set = await readSofa(await makeSofa({ vars: v }));
    expect(set.elevation[0]).toBeCloseTo(-30 * DEG, 6);
    expect(set.azimuth[1]).toBeCloseTo(-60 * DEG, 6);
  });

  it('several radii: the most populated one is kept, the others reported', async () => {
    const az = [0, 60, 120, 180, 240, 300, 30, 90, 0, 90];
    const r = [1, 1, 1, 1, 1, 1, 1, 1, 2, 2];
    const { hrirSet: set, report } = await readSofaDetailed(await makeSofa({ vars: basicVars({ az, r }) }));
    expect(set.radius).toBe(1);
    expect(set.count).toBe(8);
    expect(report.droppedRadii).toEqual([{ radius: 2, count: 2 }]);
  });

  it('duplicate directions (and the pole at two azimuths) are merged by averaging', async () => {
    const az = [0, 60, 120, 180, 240, 300, 60, 0, 180];
    const el = [0, 0, 0, 0, 0, 0, 0, 90, 90];
    const { hrirSet: set, report } = await readSofaDetailed(await makeSofa({ vars: basicVars({ az, el }) }));
    expect(set.count).toBe(7);
    expect(report.mergedDuplicates).toBe(2);
    // Direction 1 (60°) merged with measurement 6: IRs 2/10 at tap 1 and 7/10 at tap 6 → halves.
    expect(set.left[16 + 1]).toBeCloseTo(0.1, 7);
    expect(set.left[16 + 6]).toBeCloseTo(0.35, 7);
    expect(set.elevation[6]).toBeCloseTo(Math.PI / 2, 6);
  });
});

describe('Data.Delay', () => {
  it('integer delays M×R shift each IR exactly; the common part is dropped', async () => {
    const v = basicVars();
    const d = [3, 5, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 10];
    v['Data.Delay'] = { data: d, shape: [8, 2] };
    const { hrirSet: set, report } = await readSofaDetailed(await makeSofa({ vars: v }));
    expect(set.length).toBe(16 + 7);
    expect(report.delay).toMatchObject({ applied: true, minSamples: 3, maxSamples: 10, fractional: false });
    const L = set.length;
    // Direction 0: right ear delayed by 5 − 3 = 2 samples relative to the left.
    expect(set.left[0]).toBeCloseTo(1 / 9, 7);
    expect(set.right[2]).toBeCloseTo(-1 / 9, 7);
    // Direction 7: impulse at tap 7, right ear shifted by 10 − 3 = 7.
    expect(set.right[7 * L + 14]).toBeCloseTo(-8 / 9, 7);
  });

  it('a fractional delay of half a sample gives a symmetric pair around the new onset', async () => {
    const v = basicVars({ N: 64 });
    v['Data.Delay'] = { data: [0.5, 0], shape: [1, 2] };
    const { hrirSet: set, report } = await readSofaDetailed(await makeSofa({ vars: v }));
    expect(report.delay.fractional).toBe(true);
    const L = set.length;
    // Right ear: integer shift (by the interpolator pad); its impulse sits at some tap p.
    let p = 0;
    for (let n = 0; n < L; n++) if (Math.abs(set.right[n]) > Math.abs(set.right[p])) p = n;
    expect(set.right[p]).toBeCloseTo(-1 / 9, 7);
    // Left ear: the same impulse half a sample later, so taps p and p+1 are equal and largest.
    expect(set.left[p]).toBeCloseTo(set.left[p + 1], 6);
    expect(set.left[p]).toBeGreaterThan(0.5 / 9);
    // A fractional delay keeps the DC gain (the sum of the taps) of the impulse.
    const dc = set.left.subarray(0, L).reduce((a, x) => a + x, 0);
    expect(dc).toBeCloseTo(1 / 9, 3);
  });
});

describe('SimpleFreeFieldHRTF: spectra back to impulse responses', () => {
  it('an inverse DFT of X[k] = Σ h[n] e^(−j2πkn/L) on bins 0…L/2 returns h', async () => {
    const L = 16;
    const M = 6;
    const fs = 32000;
    const K = L / 2 + 1;
    const h = (m, r, n) => Math.sin(1 + m + 3 * r + n * n * 0.37) * Math.exp(-n / 4) / 2;
    const re = new Float64Array(M * 2 * K);
    const im = new Float64Array(M * 2 * K);
    for (let m = 0; m < M; m++) for (let r = 0; r < 2; r++) for (let k = 0; k < K; k++) {
      let a = 0;
      let b = 0;
      for (let n = 0; n < L; n++) {
        a += h(m, r, n) * Math.cos((2 * Math.PI * k * n) / L);
        b -= h(m, r, n) * Math.sin((2 * Math.PI * k * n) / L);
      }
      re[(2 * m + r) * K + k] = a;
      im[(2 * m + r) * K + k] = b;
    }
    const v = basicVars({ az: [0, 60, 120, 180, 240, 300] });
    delete v['Data.IR'];
    delete v['Data.SamplingRate'];
    v['Data.Real'] = { data: re, shape: [M, 2, K] };
    v['Data.Imag'] = { data: im, shape: [M, 2, K] };
    v.N = { data: Array.from({ length: K }, (_, k) => (k * fs) / L), shape: [K], attrs: { Units: 'hertz' } };
    const { hrirSet: set, report } = await readSofaDetailed(await makeSofa({ attrs: { SOFAConventions: 'SimpleFreeFieldHRTF' }, vars: v }));
    expect(report.fromSpectrum).toBe(true);
    expect([set.length, set.sampleRate]).toEqual([L, fs]);
    for (let m = 0; m < M; m++) for (let n = 0; n < L; n++) {
      expect(set.left[m * L + n]).toBeCloseTo(h(m, 0, n), 6);
      expect(set.right[m * L + n]).toBeCloseTo(h(m, 1, n), 6);
    }
  });
});

describe('GeneralFIR with two receivers', () => {
  it('reads like SimpleFreeFieldHRIR', async () => {
    const set = await readSofa(await makeSofa({ attrs: { SOFAConventions: 'GeneralFIR' }, vars: basicVars() }));
    expect(set.count).toBe(8);
    expect(set.meta.convention).toBe('GeneralFIR 1.0');
  });
});

// Each case: what is wrong with the file, and a fragment the user-facing message must contain.
const bad = [
  ['SingleRoomDRIR convention', { attrs: { SOFAConventions: 'SingleRoomDRIR' } }, /SingleRoomDRIR.*not supported/],
  ['MultiSpeakerBRIR convention', { attrs: { SOFAConventions: 'MultiSpeakerBRIR' } }, /MultiSpeakerBRIR.*not supported/],
  ['HDF5 without Conventions=SOFA', { attrs: { Conventions: 'netCDF' } }, /not SOFA/],
  ['rank-4 Data.IR', { vars: { 'Data.IR': { data: new Float64Array(8 * 2 * 16 * 2), shape: [8, 2, 16, 2] } } }, /4 dimensions/],
  ['missing Data.IR', { vars: { 'Data.IR': null } }, /Data\.IR is missing/],
  ['missing SourcePosition', { vars: { SourcePosition: null } }, /SourcePosition is missing/],
  ['missing Data.SamplingRate', { vars: { 'Data.SamplingRate': null } }, /SamplingRate is missing/],
  ['SourcePosition rows ≠ measurements', { vars: { SourcePosition: { data: new Float64Array(7 * 3).fill(1), shape: [7, 3] } } }, /SourcePosition has shape 7×3; expected 1×3 or 8×3/],
  ['three receivers', { vars: { 'Data.IR': { data: new Float64Array(8 * 3 * 16).fill(0.1), shape: [8, 3, 16] } } }, /3 receivers/],
  ['Data.Delay of wrong shape', { vars: { 'Data.Delay': { data: [0, 0, 0], shape: [1, 3] } } }, /Data\.Delay has shape 1×3/],
  ['NaN in Data.IR', { ir: (ir) => { ir[37] = NaN; } }, /non-finite/],
  ['absurd IR magnitude (−231)', { ir: (ir) => { ir[37] = -231; } }, /sample of -231.*below 4/],
  ['all-zero IRs', { ir: (ir) => ir.fill(0) }, /silent/],
  ['sample rate 1 kHz', { vars: { 'Data.SamplingRate': { data: [1000], shape: [1] } } }, /1000 Hz is outside 8000–384000/],
  ['sample rate 500 kHz', { vars: { 'Data.SamplingRate': { data: [500000], shape: [1] } } }, /500000 Hz is outside/],
  ['five directions', { basic: { az: [0, 72, 144, 216, 288] } }, /5 directions: at least 6/],
  ['unknown unit', { vars: { SourcePosition: { data: basicVars().SourcePosition.data, shape: [8, 3], attrs: { Type: 'spherical', Units: 'furlong, degree, metre' } } } }, /unit "furlong"/],
  ['unknown coordinate type', { vars: { SourcePosition: { data: basicVars().SourcePosition.data, shape: [8, 3], attrs: { Type: 'polar' } } } }, /coordinate type "polar"/],
  ['source at the listener', { basic: { r: [0, 1, 1, 1, 1, 1, 1, 1] } }, /coincides with the listener/],
  ['Data.Delay spanning a second', { vars: { 'Data.Delay': { data: [0, 48000], shape: [1, 2] } } }, /spans 48000 samples/],
];

describe('bad files are rejected with a message that says what is wrong', () => {
  for (const [what, spec, pattern] of bad) {
    it(what, async () => {
      const vars = { ...basicVars(spec.basic), ...(spec.vars ?? {}) };
      if (spec.ir) spec.ir(vars['Data.IR'].data);
      const bytes = await makeSofa({ attrs: spec.attrs, vars });
      const err = await readSofa(bytes, { name: 'bad.sofa' }).then(() => null, (e) => e);
      expect(err).toBeInstanceOf(HrtfError);
      expect(err.message).toMatch(pattern);
      expect(err.message).toMatch(/^bad\.sofa/);
    });
  }

  it('bytes that are not HDF5 (text, a WAV header, nothing)', async () => {
    for (const bytes of [new TextEncoder().encode('hello, not a SOFA file'), new Uint8Array([0x52, 0x49, 0x46, 0x46, 1, 2, 3, 4]), new Uint8Array(0)]) {
      const err = await readSofa(bytes, { name: 'x.sofa' }).then(() => null, (e) => e);
      expect(err).toBeInstanceOf(HrtfError);
      expect(err.message).toMatch(/x\.sofa is not a SOFA file.*no HDF5 signature/);
    }
  });

  it('a non-Uint8Array argument', async () => {
    const err = await readSofa(/** @type {any} */ ('file.sofa'), { name: 'y' }).then(() => null, (e) => e);
    expect(err).toBeInstanceOf(HrtfError);
    expect(err.message).toMatch(/Uint8Array/);
  });

  it('a truncated real-looking file (first 4 KiB of a valid one)', async () => {
    const bytes = (await makeSofa({ vars: basicVars({ N: 256 }) })).slice(0, 4096);
    const err = await readSofa(bytes, { name: 'cut.sofa' }).then(() => null, (e) => e);
    expect(err).toBeInstanceOf(HrtfError);
    expect(err.message).toMatch(/cut\.sofa/);
  });
});
