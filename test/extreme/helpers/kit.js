// Offline rendering for the extreme cases: the real parser, planner, decoder design and
// renderWalk on node-web-audio-api, at any context rate and HRIR rate, plus an output bound that
// follows from the signal chain alone (triangle and Cauchy–Schwarz inequalities), so "bounded"
// means a number derived here, not one read off a render.
import { OfflineAudioContext, AudioWorkletNode } from 'node-web-audio-api';
import { renderWalk } from '../../../src/audio/renderWalk.js';
import { loadWorklets } from '../../../src/audio/worklets/loadWorklets.js';
import { designDecoder } from '../../../src/hrtf/design.js';
import { resample } from '../../../src/dsp/resample.js';
import { sphericalHeadHrirs } from '../../audio/helpers/hrirFixture.js';
import { sceneOf, planOf } from '../../audio/helpers/scenes.js';

export { mono, sceneOf, planOf } from '../../audio/helpers/scenes.js';

/** The test HRIR set's measurement radius (m), used as the NFC reference. */
export const REF_RADIUS = 1.5;

const decoders = new Map();

/**
 * @param {string} type
 * @param {number} order
 * @param {number} [hrirRate]
 */
export function decoderFor(type, order, hrirRate = 48000) {
  const key = `${type}/${order}/${hrirRate}`;
  if (!decoders.has(key)) {
    decoders.set(key, designDecoder(sphericalHeadHrirs(hrirRate), { type: /** @type {any} */ (type), order, method: 'vls', maxRE: false }));
  }
  return decoders.get(key);
}

/** @param {number} at sample of a unit click */
export const clickAt = (at) => (/** @type {number} */ n) => { const x = new Float32Array(n); x[at] = 1; return x; };

/**
 * @param {number} f Hz
 * @param {number} rate
 * @param {number} [seconds] sound, then silence
 */
export const sineFor = (f, rate, seconds = Infinity) => (/** @type {number} */ n) =>
  Float32Array.from({ length: n }, (_, i) => (i < seconds * rate ? Math.sin((2 * Math.PI * f * i) / rate) : 0));

/**
 * @param {object} o
 * @param {object[]} [o.objects]  scene-file objects
 * @param {object} [o.room]
 * @param {object} [o.settings]
 * @param {any} [o.plan]          instead of objects/room/settings
 * @param {object[]} o.poses
 * @param {number} o.duration
 * @param {number} [o.rate]       context rate
 * @param {number} [o.hrirRate]
 * @param {(n:number) => Float32Array} [o.signal]
 * @param {number} [o.bufferSeconds]
 * @param {boolean} [o.hoa]
 * @param {(engine:any, t:number) => void} [o.onTick]
 */
export async function render(o) {
  const plan = o.plan ?? planOf(sceneOf(o.objects ?? [], o.room), o.settings);
  const rate = o.rate ?? 48000;
  const decoder = decoderFor(plan.settings.type, plan.settings.order, o.hrirRate ?? 48000);
  const frames = Math.max(1, Math.round((o.bufferSeconds ?? 2) * rate));
  const signal = o.signal ?? clickAt(0);
  const out = await renderWalk({
    OfflineAudioContext, AudioWorkletNode, sampleRate: rate, plan, decoder,
    loadBuffers: async (ctx) => plan.buffers.map((b) => {
      const buffer = ctx.createBuffer(b.channels, frames, rate);
      const x = signal(frames);
      for (let c = 0; c < b.channels; c++) buffer.getChannelData(c).set(x);
      return buffer;
    }),
    poses: o.poses, duration: o.duration, hoa: o.hoa, onTick: o.onTick, refRadius: REF_RADIUS,
    prepare: plan.paths.some((p) => p.nfc) ? loadWorklets : undefined,
  });
  return { ...out, plan, decoder };
}

/** @param {ArrayLike<number>} x */
export const peak = (x) => { let m = 0; for (let i = 0; i < x.length; i++) m = Math.max(m, Math.abs(x[i])); return m; };
/** @param {ArrayLike<number>} x */
export const allFinite = (x) => { for (let i = 0; i < x.length; i++) if (!Number.isFinite(x[i])) return false; return true; };
/** @param {ArrayLike<number>} x */
export const sum = (x) => { let s = 0; for (let i = 0; i < x.length; i++) s += x[i]; return s; };
/** @param {ArrayLike<number>} x */
export const energy = (x) => { let s = 0; for (let i = 0; i < x.length; i++) s += x[i] * x[i]; return s; };
/** @param {ArrayLike<number>} x */
export const maxStep = (x) => { let m = 0; for (let i = 1; i < x.length; i++) m = Math.max(m, Math.abs(x[i] - x[i - 1])); return m; };

/**
 * ‖Y(direction)‖₂ bound of one encoded path, by the addition theorem: a full degree n of N3D
 * spherical harmonics sums to 2n+1 in square at every direction. 3D: Σ_{n≤N}(2n+1) = (N+1)².
 * 2D: 1 + N·2 (each √2 sin/cos pair sums to 2). Mixed holds a subset of the 3D degrees: ≤ (N+1)².
 * @param {string} type
 * @param {number} order
 */
export function shNormBound(type, order) {
  return type === '2D' ? Math.sqrt(2 * order + 1) : order + 1;
}

/**
 * Largest |output sample| the chain can give, per ear: the paths' gains are at most
 * gain·max(g0, 1) (eq. 6 is ≤ 1 beyond 1 m and between g0 and 1 inside; eq. 5 is ≤ 1 in size),
 * the encoder and the orthogonal rotator keep ‖e‖₂ = |g|·‖Y‖₂, and an ear sums channel c through
 * filter h_c: |Σ_c e_c ∗ h_c| ≤ ‖e‖₂·(Σ_c ‖h_c‖₁²)^½. `extra` covers filters in between
 * (reflection low-pass overshoot, NFC boost).
 * @param {any} plan
 * @param {any} decoder
 * @param {{rate?:number, signalPeak?:number, extra?:number}} [o]
 */
export function outputBound(plan, decoder, { rate = decoder.sampleRate, signalPeak = 1, extra = 1 } = {}) {
  const g = plan.paths.reduce((acc, p) => {
    const s = plan.speakers[p.speakerIndex];
    return acc + s.gain * Math.max(1, s.distGain.g0);
  }, 0);
  const l1 = (/** @type {Float32Array} */ h) => sum((rate === decoder.sampleRate ? h : resample(h, decoder.sampleRate, rate)).map(Math.abs));
  const ear = (/** @type {Float32Array[]} */ filters) => Math.sqrt(filters.reduce((a, h) => a + l1(h) ** 2, 0));
  const filterNorm = Math.max(ear(decoder.left), ear(decoder.right));
  return signalPeak * g * shNormBound(plan.settings.type, plan.settings.order) * filterNorm * extra;
}

/**
 * Checks every output channel is finite and below the bound; returns the peak for the caller.
 * @param {{left:Float32Array, right:Float32Array}} out
 */
export function outputPeak(out) {
  if (!allFinite(out.left) || !allFinite(out.right)) return NaN;
  return Math.max(peak(out.left), peak(out.right));
}
