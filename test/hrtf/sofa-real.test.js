import { describe, it, expect } from 'vitest';
import { readSofa, readSofaDetailed } from '../../src/hrtf/sofa/readSofa.js';
import { bundled } from './files.js';

const DEG = Math.PI / 180;

// Independent reference: the head-frame unit vector of (az, el) in degrees.
const unit = (azDeg, elDeg) => [Math.cos(elDeg * DEG) * Math.cos(azDeg * DEG), Math.cos(elDeg * DEG) * Math.sin(azDeg * DEG), Math.sin(elDeg * DEG)];
const unitOf = (set, m) => unit(set.azimuth[m] / DEG, set.elevation[m] / DEG);

describe('readSofa on MIT KEMAR (values from the shared README, measured with h5py)', async () => {
  const set = await readSofa(bundled('MIT_KEMAR_normal_pinna.sofa'), { name: 'kemar' });

  it('has 710 directions of 512 taps at 44.1 kHz, r = 1.4 m', () => {
    expect([set.count, set.length, set.sampleRate, set.radius]).toEqual([710, 512, 44100, 1.4]);
  });

  it('Data.IR[100, 1, 37] is the right ear (receiver 1) sample 0.19354248046875', () => {
    expect(set.right[100 * 512 + 37]).toBe(0.19354248046875);
  });

  it('the sum of all IR samples is −25.36346435546875', () => {
    let sum = 0;
    for (const x of set.left) sum += x;
    for (const x of set.right) sum += x;
    expect(sum).toBeCloseTo(-25.36346435546875, 9);
  });

  it('SourcePosition[709] = [0°, 90°] is straight up', () => {
    expect(set.elevation[709]).toBeCloseTo(Math.PI / 2, 6);
  });

  it('a source at +90° azimuth (left) is louder in the left ear', () => {
    let m = -1;
    for (let i = 0; i < set.count; i++) {
      const [, y, z] = unitOf(set, i);
      if (Math.abs(z) < 1e-6 && y > 0.9999) m = i;
    }
    expect(m).toBeGreaterThanOrEqual(0);
    const energy = (ir) => ir.subarray(m * 512, (m + 1) * 512).reduce((a, v) => a + v * v, 0);
    expect(energy(set.left)).toBeGreaterThan(4 * energy(set.right));
  });

  it('meta carries title, source and convention', () => {
    expect(set.meta.convention).toBe('SimpleFreeFieldHRIR 1.0');
    expect(set.meta.source).toBe('kemar');
    expect(set.meta.title).toContain('KEMAR');
  });
});

describe('readSofa on the other bundled sets', () => {
  it('Neumann KU100: 2354 directions, 128 taps, 48 kHz, r = 3.25 m, full sphere', async () => {
    const set = await readSofa(bundled('FHK_HRIR_L2354.sofa'));
    expect([set.count, set.length, set.sampleRate, set.radius]).toEqual([2354, 128, 48000, 3.25]);
    expect(Math.min(...set.elevation)).toBeCloseTo(-Math.PI / 2, 5);
    expect(Math.max(...set.elevation)).toBeCloseTo(Math.PI / 2, 5);
  });

  it('IRCAM Listen 1002: 187 directions, 512 taps, 48 kHz', async () => {
    const set = await readSofa(bundled('LISTEN_1002_IRC_1002_C_HRIR.sofa'));
    expect([set.count, set.length, set.sampleRate]).toEqual([187, 512, 48000]);
    expect(set.radius).toBe(1.95);
  });
});

describe('CIPIC: Data.Delay is put back into the IRs', async () => {
  const { hrirSet: set, report } = await readSofaDetailed(bundled('CIPIC_subject_003_hrir_final_itdInDelayField.sofa'));

  it('1250 directions at 44.1 kHz; taps grow from 200 by the delay span 26 − 5', () => {
    expect([set.count, set.sampleRate]).toEqual([1250, 44100]);
    expect(report.fileTaps).toBe(200);
    expect(set.length).toBe(200 + (26 - 5));
    expect(report.delay).toMatchObject({ applied: true, minSamples: 5, maxSamples: 26, fractional: false });
  });

  it('every direction\'s ITD moves by exactly its stored delay difference (up to 181 µs, README)', async () => {
    // Raw file values read straight from h5wasm, independently of our reader.
    const h5wasm = await import('h5wasm');
    const { FS } = await h5wasm.ready;
    FS.writeFile('/cipic-raw.sofa', bundled('CIPIC_subject_003_hrir_final_itdInDelayField.sofa'));
    const f = new h5wasm.File('/cipic-raw.sofa', 'r');
    const pos = f.get('SourcePosition').value;
    const ir = f.get('Data.IR').value;
    const delay = f.get('Data.Delay').value;
    f.close();
    FS.unlink('/cipic-raw.sofa');
    // Onset = first sample reaching half the peak: invariant under an integer shift.
    const onset = (arr, off, n) => {
      let peak = 0;
      for (let i = 0; i < n; i++) peak = Math.max(peak, Math.abs(arr[off + i]));
      for (let i = 0; i < n; i++) if (Math.abs(arr[off + i]) >= 0.5 * peak) return i;
      return -1;
    };
    const L = set.length;
    let maxShift = 0;
    let lateral = 0;
    for (let m = 0; m < 1250; m++) {
      const raw = onset(ir, m * 400, 200) - onset(ir, m * 400 + 200, 200);
      const ours = onset(set.left, m * L, L) - onset(set.right, m * L, L);
      const stored = delay[2 * m] - delay[2 * m + 1];
      if (ours !== raw + stored) throw new Error(`direction ${m}: ITD ${ours} samples, expected ${raw} + ${stored}`);
      maxShift = Math.max(maxShift, Math.abs(stored));
      if (unit(pos[3 * m], pos[3 * m + 1])[1] > unit(pos[3 * lateral], pos[3 * lateral + 1])[1]) lateral = m;
    }
    expect(maxShift / 44100).toBeCloseTo(181e-6, 6);
    // The most lateral left direction (CIPIC stops at ±80°): left ear leads after the delay is applied.
    expect(unit(pos[3 * lateral], pos[3 * lateral + 1])[1]).toBeGreaterThan(0.98);
    const itd = (onset(set.left, lateral * L, L) - onset(set.right, lateral * L, L)) / 44100;
    const rawItd = (onset(ir, lateral * 400, 200) - onset(ir, lateral * 400 + 200, 200)) / 44100;
    expect(itd).toBeLessThan(-300e-6);
    expect(itd).not.toBe(rawItd);
  });
});
