// Offline rendering of test scenes in Node (node-web-audio-api) through the real renderWalk,
// with every file replaced by a synthetic signal.
import { OfflineAudioContext, AudioWorkletNode } from 'node-web-audio-api';
import { renderWalk } from '../../../src/audio/renderWalk.js';
import { loadWorklets } from '../../../src/audio/worklets/loadWorklets.js';
import { sceneOf, planOf } from './scenes.js';
import { decoderFor } from './engineKit.js';

export const RATE = 48000;

/** A unit click at sample 0 of a 2 s buffer (long enough never to loop within a test). */
export const click = (n) => clickAt(0)(n);
/** @param {number} at sample index of the click */
export const clickAt = (at) => (n) => { const x = new Float32Array(n); x[at] = 1; return x; };
/** @param {number} f Hz */
export const sine = (f) => (n) => Float32Array.from({ length: n }, (_, i) => Math.sin((2 * Math.PI * f * i) / RATE));

/**
 * @param {object} o
 * @param {object[]} o.objects
 * @param {object} [o.room]
 * @param {object} [o.settings]
 * @param {object[]} o.poses   timed poses, degrees
 * @param {number} [o.duration]
 * @param {(n:number) => Float32Array} [o.signal]  default click
 * @param {number} [o.bufferSeconds]
 * @param {boolean} [o.hoa]
 * @param {(engine:any, t:number) => void} [o.onTick]
 */
export async function renderScene(o) {
  const plan = planOf(sceneOf(o.objects, o.room), o.settings);
  const signal = o.signal ?? click;
  const frames = Math.round((o.bufferSeconds ?? 2) * RATE);
  const out = await renderWalk({
    OfflineAudioContext, AudioWorkletNode, sampleRate: RATE, plan,
    decoder: decoderFor(plan.settings.type, plan.settings.order),
    loadBuffers: async (ctx) => plan.buffers.map((b) => {
      const buffer = ctx.createBuffer(b.channels, frames, RATE);
      for (let c = 0; c < b.channels; c++) buffer.getChannelData(c).set(signal(frames));
      return buffer;
    }),
    poses: o.poses, duration: o.duration, hoa: o.hoa, onTick: o.onTick, refRadius: 1.5,
    prepare: plan.paths.some((p) => p.nfc) ? loadWorklets : undefined,
  });
  return { ...out, plan };
}

/** @param {Float32Array} x */
export const sum = (x) => x.reduce((a, b) => a + b, 0);
/** @param {Float32Array} x */
export const energy = (x) => x.reduce((a, b) => a + b * b, 0);
/** index of the largest |x| */
export const peakIndex = (x) => { let k = 0; for (let i = 1; i < x.length; i++) if (Math.abs(x[i]) > Math.abs(x[k])) k = i; return k; };
/** first index where |x| exceeds `fraction` of its peak */
export const onset = (x, fraction = 0.05) => {
  const p = Math.abs(x[peakIndex(x)]);
  return x.findIndex((v) => Math.abs(v) > fraction * p);
};
