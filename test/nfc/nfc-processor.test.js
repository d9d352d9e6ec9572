import { describe, it, expect, beforeAll } from 'vitest';
import { nfcSections, clampNfcDistance } from '../../src/acoustics/nfc.js';
import { filterCascade } from './reference.js';

// The processor module is loaded with the three globals an AudioWorkletGlobalScope provides,
// so its guards can be driven directly with values an AudioParam would never deliver.
let Processor;
beforeAll(async () => {
  globalThis.AudioWorkletProcessor = class {};
  globalThis.sampleRate = 44100;
  globalThis.registerProcessor = (name, cls) => { if (name === 'walkthrough-nfc') Processor = cls; };
  await import('../../src/audio/worklets/nfc-processor.js');
});

function make(maxDegree, refRadius) {
  return new Processor({ numberOfOutputs: maxDegree + 1, processorOptions: { maxDegree, refRadius } });
}

function run(proc, x, distances) {
  const outs = [];
  for (let q = 0; q * 128 < x.length; q++) {
    const outputs = Array.from({ length: proc.maxDegree + 1 }, () => [new Float32Array(128)]);
    proc.process([[x.subarray(q * 128, q * 128 + 128)]], outputs, { distance: new Float32Array([distances(q)]) });
    outs.push(outputs);
  }
  return (n) => {
    const y = new Float32Array(x.length);
    outs.forEach((o, q) => y.set(o[n][0], q * 128));
    return y;
  };
}

describe('walkthrough-nfc processor (driven directly)', () => {
  it('registers under its name and declares a k-rate distance parameter', () => {
    expect(typeof Processor).toBe('function');
    const d = Processor.parameterDescriptors.find((p) => p.name === 'distance');
    expect(d.automationRate).toBe('k-rate');
  });

  it('a NaN, negative or infinite distance keeps the last value', () => {
    const x = new Float32Array(1024);
    x[5] = 1;
    const bad = [NaN, -1, Infinity, NaN, NaN, -Infinity, NaN, NaN];
    const y = run(make(3, 1), x, (q) => (q === 0 ? 2 : bad[q]));
    for (let n = 1; n <= 3; n++) {
      const ref = filterCascade(nfcSections(n, 2, 1, 44100), x);
      for (let i = 0; i < x.length; i++) expect(y(n)[i]).toBeCloseTo(ref[i], 6);
    }
  });

  it('a NaN first distance means r = R (no filtering) until a valid one arrives', () => {
    const x = new Float32Array(256).map((_, i) => Math.sin(i));
    const y = run(make(2, 1.3), x, () => NaN);
    for (let i = 0; i < x.length; i++) expect(y(2)[i]).toBeCloseTo(x[i], 6);
  });

  it('distances below the clamp are filtered as the clamp', () => {
    const x = new Float32Array(512);
    x[0] = 1;
    const y = run(make(4, 1), x, () => 0.05);
    const rc = clampNfcDistance(0.05, 1, 4);
    const ref = filterCascade(nfcSections(4, rc, 1, 44100), x);
    for (let i = 0; i < x.length; i++) expect(y(4)[i]).toBeCloseTo(ref[i], 5);
  });

  it('NaN input samples do not poison later output', () => {
    const x = new Float32Array(512);
    x[3] = NaN;
    x[300] = 1;
    const y = run(make(2, 1), x, () => 0.7);
    const clean = new Float32Array(512);
    clean[300] = 1;
    const ref = filterCascade(nfcSections(2, 0.7, 1, 44100), clean);
    for (let i = 256; i < 512; i++) expect(y(2)[i]).toBeCloseTo(ref[i], 6);
  });

  it('flushes denormals: a decaying tail reaches exact zero', () => {
    const x = new Float32Array(128 * 400);
    x[0] = 1e-20;
    const proc = make(1, 1);
    run(proc, x, () => 3);
    const st = proc.filters[1].state;
    for (const v of st) expect(v === 0 || Math.abs(v) >= 1e-30).toBe(true);
  });

  it('rejects bad options with a message', () => {
    expect(() => new Processor({ numberOfOutputs: 3, processorOptions: { maxDegree: 2 } })).toThrow(/refRadius/);
    expect(() => new Processor({ numberOfOutputs: 3, processorOptions: { maxDegree: -1, refRadius: 1 } })).toThrow(/maxDegree/);
    expect(() => new Processor({ numberOfOutputs: 2, processorOptions: { maxDegree: 2, refRadius: 1 } })).toThrow(/numberOfOutputs/);
  });
});
