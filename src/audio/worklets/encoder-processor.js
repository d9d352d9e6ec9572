// AudioWorklet processor 'walkthrough-encoder': the Ambisonics encoder of a whole path set in one
// node, replacing paths × channels GainNodes (whose per-node overhead, not their arithmetic, is
// what limited the engine). Inputs are mergers of up to 32 mono lanes; lane l is input
// floor(l/32), channel l%32. A lane feeds a list of Ambisonics channels with one gain each; a
// path is one lane feeding every channel. Output c (mono) is Ambisonics channel c.
//
// Near-field compensation runs here too, for the same reason (one AudioWorkletNode per NFC path
// cost about ten plain paths): an NFC lane goes through the degree-n cascades of nfcSections, and
// channel c takes the output of degree(c). Its distance is one more entry of the gain points, read
// once per render quantum like the NFC node's k-rate AudioParam; the coefficients change only when
// the clamped distance does, and the filter state is kept across changes. The coefficient code is
// imported, not copied (Vite bundles it into this file, node-web-audio-api imports it from disk).
//
// Gains follow a piecewise-linear timeline of points sent through the port, evaluated per sample
// exactly like AudioParam automation: a 'linear' point is reached by a straight line from the
// previous point (linearRampToValueAtTime), a 'step' point holds the previous value until its
// frame and jumps there (setValueAtTime). Frames are absolute (currentFrame), so a message that
// arrives late lands on the same trajectory instead of shifting it.

import { nfcSections, clampNfcDistance } from '../../acoustics/nfc.js';
import { BiquadCascade } from '../../dsp/biquadCascade.js';

export const ENCODER_PROCESSOR_NAME = 'walkthrough-encoder';
export const LANES_PER_INPUT = 32;

// Below this a lane's block or a gain counts as silence: skipping it is the denormal flush (and
// free work saved); -400 dB is far under float32 audio's own noise.
const TINY = 1e-20;

// TypeScript ships no AudioWorkletGlobalScope library: reach its globals through an untyped alias.
/** @type {any} */
const scope = globalThis;

/**
 * @typedef {object} EncoderLayoutOptions
 * @property {number} channels            Ambisonics channels = outputs, 1..32
 * @property {number[][]} laneChannels    per lane, the channels it feeds (each 0..channels-1)
 */

/**
 * @typedef {object} EncoderNfcOptions
 * @property {number[]} lanes       lanes to filter; each must feed channels 0..C-1 in order
 * @property {number[]} degrees     SH degree of each channel
 * @property {number} refRadius     m, radius the HRIRs were measured at
 * @property {number} [maxBoostDb]  default 24 (clampNfcDistance)
 * @property {number} [start]       distance before the first point, m (default refRadius)
 */

/**
 * Checks processorOptions.nfc against the lane tables; returns what the NFC lanes need.
 * @param {any} o
 * @param {number} channels
 * @param {number[][]} laneChannels
 */
export function encoderNfcTables(o, channels, laneChannels) {
  const none = { nfcLanes: new Int32Array(0), degrees: new Int32Array(0), maxDegree: 0, refRadius: 1, maxBoostDb: 24, start: 1 };
  if (o === undefined || o === null) return none;
  if (typeof o !== 'object') throw new TypeError('walkthrough-encoder: processorOptions.nfc must be an object {lanes, degrees, refRadius}');
  const { lanes, degrees, refRadius } = o;
  if (!Array.isArray(lanes)) throw new TypeError('walkthrough-encoder: processorOptions.nfc.lanes must be an array of lane indices');
  if (!Array.isArray(degrees) || degrees.length !== channels || !degrees.every((n) => Number.isInteger(n) && n >= 0 && n <= 30)) {
    throw new RangeError(`walkthrough-encoder: processorOptions.nfc.degrees must list ${channels} degrees 0..30`);
  }
  if (typeof refRadius !== 'number' || !Number.isFinite(refRadius) || refRadius <= 0) {
    throw new RangeError(`walkthrough-encoder: processorOptions.nfc.refRadius must be a distance > 0 m, got ${refRadius}`);
  }
  const maxBoostDb = o.maxBoostDb === undefined ? 24 : o.maxBoostDb;
  if (typeof maxBoostDb !== 'number' || !Number.isFinite(maxBoostDb) || maxBoostDb < 0) {
    throw new RangeError(`walkthrough-encoder: processorOptions.nfc.maxBoostDb must be finite and >= 0 dB, got ${maxBoostDb}`);
  }
  const start = o.start === undefined ? refRadius : o.start;
  if (typeof start !== 'number' || !Number.isFinite(start) || start < 0) {
    throw new RangeError(`walkthrough-encoder: processorOptions.nfc.start must be a distance >= 0 m, got ${start}`);
  }
  const seen = new Set();
  for (const l of lanes) {
    if (!Number.isInteger(l) || l < 0 || l >= laneChannels.length || seen.has(l)) {
      throw new RangeError(`walkthrough-encoder: processorOptions.nfc.lanes names lane ${l}: not a distinct lane 0..${laneChannels.length - 1}`);
    }
    seen.add(l);
    const list = laneChannels[l];
    // The pair k of an NFC lane is channel k: its degree is found without a table per pair.
    if (list.length !== channels || !list.every((c, i) => c === i)) {
      throw new RangeError(`walkthrough-encoder: NFC lane ${l} must feed every channel 0..${channels - 1} in order`);
    }
  }
  return { nfcLanes: Int32Array.from(lanes), degrees: Int32Array.from(degrees), maxDegree: Math.max(...degrees), refRadius, maxBoostDb, start };
}

/**
 * Checks processorOptions; returns the flat pair tables or throws a message naming the field.
 * @param {any} o
 */
export function encoderTables(o) {
  if (!o || typeof o !== 'object') throw new TypeError('walkthrough-encoder: processorOptions {channels, laneChannels} are missing');
  const { channels, laneChannels } = o;
  if (!Number.isInteger(channels) || channels < 1 || channels > 32) {
    throw new RangeError(`walkthrough-encoder: channels must be an integer 1..32, got ${channels}`);
  }
  if (!Array.isArray(laneChannels) || laneChannels.length < 1) {
    throw new TypeError('walkthrough-encoder: laneChannels must be a non-empty array of channel lists');
  }
  let pairs = 0;
  laneChannels.forEach((list, l) => {
    if (!Array.isArray(list) || list.length < 1) throw new TypeError(`walkthrough-encoder: laneChannels[${l}] must be a non-empty array`);
    for (const c of list) {
      if (!Number.isInteger(c) || c < 0 || c >= channels) {
        throw new RangeError(`walkthrough-encoder: laneChannels[${l}] names channel ${c}, outside 0..${channels - 1}`);
      }
    }
    pairs += list.length;
  });
  const laneStart = new Int32Array(laneChannels.length + 1);
  const pairChannel = new Int32Array(pairs);
  let k = 0;
  laneChannels.forEach((list, l) => {
    laneStart[l] = k;
    for (const c of list) pairChannel[k++] = c;
  });
  laneStart[laneChannels.length] = k;
  const nfc = encoderNfcTables(o.nfc, channels, laneChannels);
  // Entries per point: the gains, then one distance per NFC lane.
  const width = pairs + nfc.nfcLanes.length;
  return { channels, lanes: laneChannels.length, pairs, width, laneStart, pairChannel, ...nfc };
}

class EncoderProcessor extends scope.AudioWorkletProcessor {
  /** @param {{processorOptions?: EncoderLayoutOptions, numberOfOutputs?: number, numberOfInputs?: number}} options */
  constructor(options) {
    super();
    const t = encoderTables(options && options.processorOptions);
    const inputsNeeded = Math.ceil(t.lanes / LANES_PER_INPUT);
    if (options.numberOfInputs !== inputsNeeded) {
      throw new RangeError(`walkthrough-encoder: ${t.lanes} lanes need numberOfInputs = ${inputsNeeded}, got ${options.numberOfInputs}`);
    }
    if (options.numberOfOutputs !== t.channels) {
      throw new RangeError(`walkthrough-encoder: numberOfOutputs must equal channels = ${t.channels}, got ${options.numberOfOutputs}`);
    }
    Object.assign(this, t);
    /** values at the last point passed (the start of the current segment) */
    this.prevValues = new Float64Array(t.width).fill(t.start, t.pairs);
    this.prevFrame = 0;
    /** @type {{frame:number, step:boolean, values:Float32Array}[]} pending points, in frame order */
    this.queue = [];
    this.head = 0;
    /** last queued values: where a NaN target is taken from */
    this.lastValues = new Float32Array(t.width).fill(t.start, t.pairs);
    this.lastFrame = 0;
    this.g0 = new Float64Array(t.pairs);
    this.dg = new Float64Array(t.pairs);
    /** per lane: feeds every channel in order (a plain path), so it can join a group of four */
    this.full = Uint8Array.from(options.processorOptions.laneChannels, (list) => (list.length === t.channels && list.every((c, i) => c === i) ? 1 : 0));
    /** per lane: its index among the NFC lanes, or -1 */
    this.nfcIndex = new Int32Array(t.lanes).fill(-1);
    t.nfcLanes.forEach((l, j) => { this.nfcIndex[l] = j; this.full[l] = 0; });
    /** @type {BiquadCascade[][]} per NFC lane, the cascade of each degree (0: none, the lane as is) */
    this.filters = Array.from(t.nfcLanes, () => Array.from({ length: t.maxDegree + 1 }, (_, n) => new BiquadCascade(Math.ceil(n / 2))));
    /** per NFC lane, the clamped distance its coefficients are for (NaN: none yet) */
    this.distance = new Float64Array(t.nfcLanes.length).fill(NaN);
    /** @type {Float32Array[][]} per NFC lane, this block's output of each degree (0: the input) */
    this.filtered = Array.from(t.nfcLanes, () => Array.from({ length: t.maxDegree + 1 }, () => new Float32Array(128)));
    /** per NFC lane: silent input and settled filters this block, nothing to mix */
    this.idle = new Uint8Array(t.nfcLanes.length);
    for (let j = 0; j < t.nfcLanes.length; j++) this.setDistance(j, t.start);
    /** @type {Float32Array[]} this block's input of each active lane */
    this.signal = new Array(t.lanes);
    this.active = new Int32Array(t.lanes);
    /** @type {number[]} */
    this.group = [];
    this.live = true;
    this.port.onmessage = (/** @type {MessageEvent} */ e) => this.receive(e.data);
  }

  /** @param {any} msg */
  receive(msg) {
    if (!msg || typeof msg !== 'object') return;
    if (msg.type === 'dispose') { this.live = false; return; }
    // Messages arrive in order: answering a sync proves every earlier point is here.
    if (msg.type === 'sync') { this.port.postMessage({ type: 'synced', id: msg.id }); return; }
    if (msg.type !== 'points') return;
    const { frames, steps, values } = msg;
    if (!frames || !values || values.length !== frames.length * this.width) return;
    for (let p = 0; p < frames.length; p++) {
      let frame = frames[p];
      if (!Number.isFinite(frame)) continue;
      // Points only move forward; one out of order is taken as simultaneous with the last.
      if (frame < this.lastFrame) frame = this.lastFrame;
      const v = values.subarray(p * this.width, (p + 1) * this.width);
      // A non-finite target keeps the last gain of that pair, as a rejected AudioParam value would.
      for (let k = 0; k < v.length; k++) if (!Number.isFinite(v[k])) v[k] = this.lastValues[k];
      this.lastValues = v;
      this.lastFrame = frame;
      this.queue.push({ frame, step: !!(steps && steps[p]), values: v });
    }
  }

  /** Passes every point at or before `frame`; the last one passed starts the current segment. */
  advance(frame) {
    const q = this.queue;
    while (this.head < q.length && q[this.head].frame <= frame) {
      const p = q[this.head++];
      this.prevValues.set(p.values);
      this.prevFrame = p.frame;
    }
    if (this.head > 64 && this.head * 2 > q.length) { q.splice(0, this.head); this.head = 0; }
    return this.head < q.length ? q[this.head] : null;
  }

  /**
   * @param {Float32Array[][]} inputs
   * @param {Float32Array[][]} outputs
   */
  process(inputs, outputs) {
    if (!this.live) return false;
    const n = outputs[0] && outputs[0][0] ? outputs[0][0].length : 128;
    for (let c = 0; c < this.channels; c++) if (outputs[c] && outputs[c][0]) outputs[c][0].fill(0);
    // Number(): node-web-audio-api hands currentFrame over as a BigInt.
    const f0 = Number(scope.currentFrame);
    if (this.nfcLanes.length > 0) this.nearField(inputs, f0, n);
    let a = 0;
    while (a < n) {
      const next = this.advance(f0 + a);
      let b = n;
      if (next) b = Math.min(n, Math.max(a + 1, Math.ceil(next.frame - f0)));
      this.gains(next, f0 + a);
      this.mix(inputs, outputs, a, b);
      a = b;
    }
    this.flush(outputs, n);
    return true;
  }

  /**
   * @param {number} j  NFC lane index
   * @param {number} d  requested distance, m
   */
  setDistance(j, d) {
    // NaN, negative or infinite keep the last valid distance (the processor also screens points).
    if (!Number.isFinite(d) || d < 0) return;
    const r = clampNfcDistance(d, this.refRadius, this.maxDegree, this.maxBoostDb);
    if (r === this.distance[j]) return;
    this.distance[j] = r;
    const f = this.filters[j];
    for (let n = 1; n <= this.maxDegree; n++) f[n].setSections(nfcSections(n, r, this.refRadius, scope.sampleRate));
  }

  /**
   * Runs every NFC lane through its cascades for the whole block, at the distance of the block's
   * first frame (what a k-rate AudioParam holds for the quantum).
   * @param {Float32Array[][]} inputs
   * @param {number} f0  the block's first frame
   * @param {number} n   block length
   */
  nearField(inputs, f0, n) {
    const next = this.advance(f0);
    const span = next ? next.frame - this.prevFrame : 0;
    const ramp = next && !next.step && span > 0;
    for (let j = 0; j < this.nfcLanes.length; j++) {
      const k = this.pairs + j;
      const d = ramp ? this.prevValues[k] + (next.values[k] - this.prevValues[k]) * ((f0 - this.prevFrame) / span) : this.prevValues[k];
      // AudioParam values are float32: rounding the same way gives the NFC node's coefficients.
      this.setDistance(j, Math.fround(d));
      const l = this.nfcLanes[j];
      const input = inputs[(l / LANES_PER_INPUT) | 0];
      let x = input && input[l % LANES_PER_INPUT];
      let peak = 0;
      if (x) for (let i = 0; i < n; i++) { const v = Math.abs(x[i]); if (v > peak) peak = v; }
      // Silence, or NaN (muted, as a plain lane is): the filters still run on zeros so tails decay.
      if (!(peak >= TINY)) x = null;
      const f = this.filters[j];
      if (!x && f.every(settled)) { this.idle[j] = 1; continue; }
      this.idle[j] = 0;
      const y = this.filtered[j];
      if (y[0].length !== n) for (let m = 0; m <= this.maxDegree; m++) y[m] = new Float32Array(n);
      if (x) y[0].set(x.subarray(0, n)); else y[0].fill(0);
      for (let m = 1; m <= this.maxDegree; m++) f[m].process(y[0], y[m]);
    }
  }

  /**
   * Gain of every pair at `frame` and its change per sample until the next point.
   * @param {{frame:number, step:boolean, values:Float32Array}|null} next
   * @param {number} frame
   */
  gains(next, frame) {
    const { g0, dg, prevValues } = this;
    const span = next ? next.frame - this.prevFrame : 0;
    if (!next || next.step || !(span > 0)) {
      g0.set(prevValues.subarray(0, this.pairs));
      dg.fill(0);
      return;
    }
    const into = (frame - this.prevFrame) / span;
    for (let k = 0; k < g0.length; k++) {
      const d = next.values[k] - prevValues[k];
      g0[k] = prevValues[k] + d * into;
      dg[k] = d / span;
    }
  }

  /**
   * Adds every lane × gain into its channel over samples [a, b). Lanes that feed every channel (plain
   * paths) go four at a time: one load and store of the output per four products halves the cost
   * in V8, where the loop is not vectorised.
   * @param {Float32Array[][]} inputs
   * @param {Float32Array[][]} outputs
   * @param {number} a
   * @param {number} b
   */
  mix(inputs, outputs, a, b) {
    const { active, signal, full, nfcIndex } = this;
    let count = 0;
    for (let l = 0; l < this.lanes; l++) {
      const j = nfcIndex[l];
      if (j >= 0) {
        if (!this.idle[j]) this.mixNfc(j, l, outputs, a, b);
        continue;
      }
      const input = inputs[(l / LANES_PER_INPUT) | 0];
      const x = input && input[l % LANES_PER_INPUT];
      if (!x) continue;
      let peak = 0;
      for (let i = a; i < b; i++) { const v = Math.abs(x[i]); if (v > peak) peak = v; }
      // NaN fails this test too: a poisoned lane is muted rather than spread into every channel.
      if (!(peak >= TINY)) continue;
      signal[l] = x;
      active[count++] = l;
    }
    /** @type {number[]} plain lanes waiting for a group of four */
    const group = this.group;
    group.length = 0;
    for (let j = 0; j < count; j++) {
      const l = active[j];
      if (full[l]) {
        group.push(l);
        if (group.length === 4) { this.mix4(group, outputs, a, b); group.length = 0; }
        continue;
      }
      this.mix1(l, outputs, a, b);
    }
    for (const l of group) this.mix1(l, outputs, a, b);
  }

  /**
   * @param {number} l
   * @param {Float32Array[][]} outputs
   * @param {number} a
   * @param {number} b
   */
  mix1(l, outputs, a, b) {
    const { g0, dg, laneStart, pairChannel } = this;
    const x = this.signal[l];
    const len = b - a;
    for (let k = laneStart[l]; k < laneStart[l + 1]; k++) {
      const g = g0[k], d = dg[k];
      if (Math.abs(g) < TINY && Math.abs(g + d * len) < TINY) continue;
      const out = outputs[pairChannel[k]] && outputs[pairChannel[k]][0];
      if (!out) continue;
      if (d === 0) for (let i = a; i < b; i++) out[i] += g * x[i];
      else for (let i = a, j = 0; i < b; i++, j++) out[i] += (g + d * j) * x[i];
    }
  }

  /**
   * An NFC lane: channel c takes the degree(c) output of its cascades.
   * @param {number} j  NFC lane index
   * @param {number} l  lane
   * @param {Float32Array[][]} outputs
   * @param {number} a
   * @param {number} b
   */
  mixNfc(j, l, outputs, a, b) {
    const { g0, dg, degrees } = this;
    const y = this.filtered[j];
    const len = b - a;
    const s = this.laneStart[l];
    for (let c = 0; c < this.channels; c++) {
      const g = g0[s + c], d = dg[s + c];
      if (Math.abs(g) < TINY && Math.abs(g + d * len) < TINY) continue;
      const out = outputs[c] && outputs[c][0];
      if (!out) continue;
      const x = y[degrees[c]];
      if (d === 0) for (let i = a; i < b; i++) out[i] += g * x[i];
      else for (let i = a, k = 0; i < b; i++, k++) out[i] += (g + d * k) * x[i];
    }
  }

  /**
   * Four lanes that each feed channels 0..C-1 in order.
   * @param {number[]} lanes
   * @param {Float32Array[][]} outputs
   * @param {number} a
   * @param {number} b
   */
  mix4(lanes, outputs, a, b) {
    const { g0, dg, laneStart } = this;
    const x0 = this.signal[lanes[0]], x1 = this.signal[lanes[1]], x2 = this.signal[lanes[2]], x3 = this.signal[lanes[3]];
    const s0 = laneStart[lanes[0]], s1 = laneStart[lanes[1]], s2 = laneStart[lanes[2]], s3 = laneStart[lanes[3]];
    for (let c = 0; c < this.channels; c++) {
      const out = outputs[c] && outputs[c][0];
      if (!out) continue;
      let h0 = g0[s0 + c], h1 = g0[s1 + c], h2 = g0[s2 + c], h3 = g0[s3 + c];
      const d0 = dg[s0 + c], d1 = dg[s1 + c], d2 = dg[s2 + c], d3 = dg[s3 + c];
      if (d0 === 0 && d1 === 0 && d2 === 0 && d3 === 0) {
        for (let i = a; i < b; i++) out[i] += h0 * x0[i] + h1 * x1[i] + h2 * x2[i] + h3 * x3[i];
      } else {
        for (let i = a; i < b; i++) {
          out[i] += h0 * x0[i] + h1 * x1[i] + h2 * x2[i] + h3 * x3[i];
          h0 += d0; h1 += d1; h2 += d2; h3 += d3;
        }
      }
    }
  }

  /**
   * Denormal flush of the outputs: sums of tiny products can still land below float32's normals.
   * @param {Float32Array[][]} outputs
   * @param {number} n
   */
  flush(outputs, n) {
    for (let c = 0; c < this.channels; c++) {
      const out = outputs[c] && outputs[c][0];
      if (!out) continue;
      for (let i = 0; i < n; i++) if (out[i] !== 0 && Math.abs(out[i]) < TINY) out[i] = 0;
    }
  }
}

/**
 * A cascade whose state is all zero (BiquadCascade flushes its denormals to 0): on silent input
 * it would only output zeros.
 * @param {BiquadCascade} f
 */
function settled(f) {
  const st = f.state;
  for (let i = 0; i < 4 * f.count; i++) if (st[i] !== 0) return false;
  return true;
}

scope.registerProcessor(ENCODER_PROCESSOR_NAME, EncoderProcessor);
