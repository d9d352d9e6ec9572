import { describe, it, expect } from 'vitest';
import { OfflineAudioContext } from 'node-web-audio-api';
import { PathChain } from '../../src/audio/pathChain.js';
import { NodeRegistry } from '../../src/audio/nodeRegistry.js';

const RATE = 48000;

/** |H| of the Audio EQ Cookbook low-pass (what Web Audio specifies) with Q = 1/sqrt(2), at f */
function cookbookLowpass(f0, f) {
  const w0 = (2 * Math.PI * f0) / RATE;
  const alpha = Math.sin(w0) / (2 * Math.SQRT1_2);
  const cw = Math.cos(w0);
  const b = [(1 - cw) / 2, 1 - cw, (1 - cw) / 2];
  const a = [1 + alpha, -2 * cw, 1 - alpha];
  const w = (2 * Math.PI * f) / RATE;
  const eval2 = (c) => {
    const re = c[0] + c[1] * Math.cos(w) + c[2] * Math.cos(2 * w);
    const im = -c[1] * Math.sin(w) - c[2] * Math.sin(2 * w);
    return Math.hypot(re, im);
  };
  return eval2(b) / eval2(a);
}

/** magnitude of the DFT of x at frequency f */
function dft(x, f) {
  let re = 0, im = 0;
  for (let n = 0; n < x.length; n++) {
    const p = (2 * Math.PI * f * n) / RATE;
    re += x[n] * Math.cos(p);
    im -= x[n] * Math.sin(p);
  }
  return Math.hypot(re, im);
}

async function impulseThroughChain(path, frame, sh = [1]) {
  const ctx = new OfflineAudioContext({ numberOfChannels: 1, length: 2048, sampleRate: RATE });
  const registry = new NodeRegistry();
  const bus = ctx.createGain();
  bus.connect(ctx.destination);
  const chain = new PathChain(ctx, registry, path, { maxDelay: 0.1, degrees: [0], buses: [bus] });
  chain.prime(frame, 0, sh, 0);
  const src = ctx.createBufferSource();
  const b = ctx.createBuffer(1, 2048, RATE);
  b.getChannelData(0)[0] = 1;
  src.buffer = b;
  src.connect(chain.input);
  src.start(0);
  const out = await ctx.startRendering();
  return { y: out.getChannelData(0), registry };
}

const frame = (delay, gain) => ({ delay: [delay], gain: [gain], nearField: [1], nfcDistance: [1] });

describe('path chain on a real context', () => {
  it('reflection low-pass follows the Butterworth (Q = 1/sqrt2) cookbook response: -3 dB at the cut-off', async () => {
    const path = { id: 'p@x0', speakerIndex: 0, order: 1, walls: ['x0'], position: { x: 0, y: 0, z: 0 }, facing: { x: 1, y: 0, z: 0 }, lowpassHz: 8000, nfc: false };
    const { y } = await impulseThroughChain(path, frame(0, 1));
    const dc = y.reduce((s, v) => s + v, 0);
    expect(dc).toBeCloseTo(1, 4);
    for (const f of [1000, 4000, 8000, 12000, 16000]) {
      const measuredDb = 20 * Math.log10(dft(y, f));
      expect(measuredDb).toBeCloseTo(20 * Math.log10(cookbookLowpass(8000, f)), 1);
    }
    expect(20 * Math.log10(dft(y, 8000))).toBeCloseTo(-3.01, 1);
  });

  it('direct paths have no filter: an integer delay gives a pure delayed, scaled impulse', async () => {
    const path = { id: 'p', speakerIndex: 0, order: 0, walls: [], position: { x: 0, y: 0, z: 0 }, facing: { x: 1, y: 0, z: 0 }, lowpassHz: null, nfc: false };
    const { y, registry } = await impulseThroughChain(path, frame(100 / RATE, 0.25), [2]);
    // delayTime is float32, so 100 samples is off by ~1e-5 sample: a 1e-5 interpolation leak.
    expect(y[100]).toBeCloseTo(0.5, 4);
    expect(y.reduce((s, v) => s + Math.abs(v), 0)).toBeCloseTo(0.5, 4);
    expect(registry.counts()).toEqual({ delays: 1, pathGains: 1, encoderGains: 1 });
  });

  it('clamps delays to [0, maxDelay] instead of passing them on', async () => {
    const path = { id: 'p', speakerIndex: 0, order: 0, walls: [], position: { x: 0, y: 0, z: 0 }, facing: { x: 1, y: 0, z: 0 }, lowpassHz: null, nfc: false };
    const { y } = await impulseThroughChain(path, frame(5, 1));
    // maxDelay is 0.1 s = 4800 samples: beyond this render, so silence, and no exception.
    expect(y.every((v) => v === 0)).toBe(true);
    const neg = await impulseThroughChain(path, frame(-1, 1));
    expect(neg.y[0]).toBeCloseTo(1, 6);
  });
});
