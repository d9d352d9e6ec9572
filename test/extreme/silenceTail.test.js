import { describe, it, expect } from 'vitest';
import { render, mono, sineFor } from './helpers/kit.js';

// After the sound stops, recursive filters decay exponentially towards subnormal floats, which
// x86 processes up to ~100× slower. Nothing is timed here (see denormal-bench.js): instead the
// output tail must be exactly 0 or a normal float (|x| ≥ 2^−126), and the NFC filter state must
// reach exact zeros.
const FLT_MIN = 2 ** -126;
const subnormals = (x, from) => { let n = 0; for (let i = from; i < x.length; i++) if (x[i] !== 0 && Math.abs(x[i]) < FLT_MIN) n++; return n; };

describe('a long silence after sound', () => {
  it('60 s of silence after 0.2 s of sound: finite, no subnormal samples, the last second exactly 0', async () => {
    const rate = 48000;
    const out = await render({
      objects: [mono({ position: { x: 3, y: 5, z: 1.6 } })], settings: { type: '3D', order: 1, imageOrder: 1 },
      signal: sineFor(440, rate, 0.2), bufferSeconds: 61, poses: [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 90 }], duration: 60.2,
    });
    expect(out.left.slice(0, rate / 5).some((v) => v !== 0)).toBe(true);
    for (const x of [out.left, out.right]) {
      expect(x.every(Number.isFinite)).toBe(true);
      expect(subnormals(x, 0)).toBe(0);
      expect(x.slice(-rate).every((v) => v === 0)).toBe(true);
    }
  });

  it('the NFC processor flushes its filter state to exact zeros during silence', async () => {
    // Load the real processor file against a minimal AudioWorkletGlobalScope.
    let Processor = null;
    globalThis.AudioWorkletProcessor = class {};
    globalThis.registerProcessor = (name, cls) => { Processor = cls; };
    globalThis.sampleRate = 48000;
    await import('../../src/audio/worklets/nfc-processor.js');
    expect(Processor).not.toBe(null);
    const p = new Processor({ numberOfOutputs: 5, processorOptions: { maxDegree: 4, refRadius: 1.5 } });
    const outs = () => Array.from({ length: 5 }, () => [new Float32Array(128)]);
    const impulse = new Float32Array(128); impulse[0] = 1;
    // Closest allowed source: the largest boost, the slowest decay.
    const params = { distance: new Float32Array([0.1]) };
    p.process([[impulse]], outs(), params);
    const silent = [[new Float32Array(128)]];
    let quanta = 0;
    while (quanta < 20000 && p.filters.some((f) => f.state.some((v) => v !== 0))) { p.process(silent, outs(), params); quanta++; }
    // The slowest pole, c·|q|/r at the clamp (r ≥ 0.75 m for order 4), decays 1e-30 within a few
    // thousand samples: far fewer than 20000 quanta.
    expect(quanta).toBeLessThan(20000);
    expect(p.filters.every((f) => f.state.every((v) => v === 0))).toBe(true);
    const o = outs();
    p.process(silent, o, params);
    expect(o.every(([x]) => x.every((v) => v === 0))).toBe(true);
  });
});
