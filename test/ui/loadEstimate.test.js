import { describe, it, expect } from 'vitest';
import { estimateLoad, estimatePlanLoad } from '../../src/ui/loadEstimate.js';

describe('render load estimate', () => {
  const cost = { model: { nodes: { a: 2, b: 1 }, worklet: { a: 1, b: 0.25 } } };
  it('is paths x (a + b C) microseconds over the quantum duration', () => {
    // 48 kHz: a quantum lasts 128/48000 s = 2666.67 µs. 10 paths x (2 + 16) µs = 180 µs.
    expect(estimateLoad({ paths: 10, channels: 16, encoder: 'nodes' }, 48000, cost)).toBeCloseTo(180 / (128e6 / 48000), 12);
    expect(estimateLoad({ paths: 10, channels: 16, encoder: 'worklet' }, 48000, cost)).toBeCloseTo(50 / (128e6 / 48000), 12);
  });
  it('adds the NFC cost per NFC path', () => {
    const c = { model: { nodes: { a: 2, b: 1, nfc: 40 } } };
    const q = 128e6 / 48000;
    expect(estimateLoad({ paths: 10, channels: 4, nfcPaths: 3 }, 48000, c)).toBeCloseTo((10 * 6 + 3 * 40) / q, 12);
  });

  it('doubles with the paths and falls back to the GainNode model for an unknown encoder', () => {
    const one = estimateLoad({ paths: 5, channels: 9 }, 44100, cost);
    expect(estimateLoad({ paths: 10, channels: 9, encoder: 'other' }, 44100, cost)).toBeCloseTo(2 * one, 12);
  });
  it('a plan counts its NFC paths even when no NFC node is built (worklet encoder)', () => {
    const c = { model: { worklet: { a: 2, b: 1, nfc: 40 } } };
    const plan = /** @type {any} */ ({
      channels: 4, settings: { encoder: 'worklet' }, counts: { nfc: 0 },
      paths: [{ nfc: true }, { nfc: true }, { nfc: false }, { nfc: true }, { nfc: false }],
    });
    // 5 paths x (2 + 4) us + 3 NFC paths x 40 us, over a 48 kHz quantum.
    expect(estimatePlanLoad(plan, 48000, c)).toBeCloseTo((5 * 6 + 3 * 40) / (128e6 / 48000), 12);
  });

  it('the shipped model gives a finite, positive estimate', () => {
    const v = estimateLoad({ paths: 35, channels: 16, encoder: 'nodes' }, 48000);
    expect(Number.isFinite(v) && v > 0).toBe(true);
  });
});
