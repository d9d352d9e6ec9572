// AudioWorklet processor 'walkthrough-encoder': the Ambisonics encoder of a whole path set in one
// node, replacing paths × channels GainNodes (whose per-node overhead, not their arithmetic, is
// what limited the engine). Inputs are mergers of up to 32 mono lanes; lane l is input
// floor(l/32), channel l%32. A lane feeds a list of Ambisonics channels with one gain each: a plain
// path is one lane feeding every channel, an NFC path one lane per degree n (its NFC output n)
// feeding the degree-n channels. Output c (mono) is Ambisonics channel c.
//
// Gains follow a piecewise-linear timeline of points sent through the port, evaluated per sample
// exactly like AudioParam automation: a 'linear' point is reached by a straight line from the
// previous point (linearRampToValueAtTime), a 'step' point holds the previous value until its
// frame and jumps there (setValueAtTime). Frames are absolute (currentFrame), so a message that
// arrives late lands on the same trajectory instead of shifting it.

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
  return { channels, lanes: laneChannels.length, pairs, laneStart, pairChannel };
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
    /** gains at the last point passed (the start of the current segment) */
    this.prevValues = new Float64Array(t.pairs);
    this.prevFrame = 0;
    /** @type {{frame:number, step:boolean, values:Float32Array}[]} pending points, in frame order */
    this.queue = [];
    this.head = 0;
    /** last queued values: where a NaN target is taken from */
    this.lastValues = new Float32Array(t.pairs);
    this.lastFrame = 0;
    this.g0 = new Float64Array(t.pairs);
    this.dg = new Float64Array(t.pairs);
    /** per lane: feeds every channel in order (a plain path), so it can join a group of four */
    this.full = Uint8Array.from(options.processorOptions.laneChannels, (list) => (list.length === t.channels && list.every((c, i) => c === i) ? 1 : 0));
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
    if (!frames || !values || values.length !== frames.length * this.pairs) return;
    for (let p = 0; p < frames.length; p++) {
      let frame = frames[p];
      if (!Number.isFinite(frame)) continue;
      // Points only move forward; one out of order is taken as simultaneous with the last.
      if (frame < this.lastFrame) frame = this.lastFrame;
      const v = values.subarray(p * this.pairs, (p + 1) * this.pairs);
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
   * Gain of every pair at `frame` and its change per sample until the next point.
   * @param {{frame:number, step:boolean, values:Float32Array}|null} next
   * @param {number} frame
   */
  gains(next, frame) {
    const { g0, dg, prevValues } = this;
    const span = next ? next.frame - this.prevFrame : 0;
    if (!next || next.step || !(span > 0)) {
      g0.set(prevValues);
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
    const { active, signal, full } = this;
    let count = 0;
    for (let l = 0; l < this.lanes; l++) {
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

scope.registerProcessor(ENCODER_PROCESSOR_NAME, EncoderProcessor);
