// AudioWorklet processor 'walkthrough-nfc': one mono input, maxDegree + 1 mono outputs; output 0
// is the input as is, output n the input through the degree-n NFC filter for the current
// `distance` (k-rate AudioParam, m). The coefficient code is imported, not copied: Vite bundles
// it into this file for the browser (?worker&url), node-web-audio-api imports it from disk.

import { nfcSections, clampNfcDistance } from '../../acoustics/nfc.js';
import { BiquadCascade } from '../../dsp/biquadCascade.js';

export const NFC_PROCESSOR_NAME = 'walkthrough-nfc';

// TypeScript ships no AudioWorkletGlobalScope library: reach its globals through an untyped alias.
/** @type {any} */
const scope = globalThis;

class NfcProcessor extends scope.AudioWorkletProcessor {
  static get parameterDescriptors() {
    return [{ name: 'distance', defaultValue: 1, minValue: 0, maxValue: 1e6, automationRate: 'k-rate' }];
  }

  /** @param {{processorOptions?: {maxDegree?: number, refRadius?: number, maxBoostDb?: number}, numberOfOutputs?: number}} options */
  constructor(options) {
    super();
    const o = (options && options.processorOptions) || {};
    const maxDegree = o.maxDegree;
    const refRadius = o.refRadius;
    if (!Number.isInteger(maxDegree) || maxDegree < 0 || maxDegree > 30) {
      throw new RangeError(`walkthrough-nfc: processorOptions.maxDegree must be an integer 0..30, got ${maxDegree}`);
    }
    if (typeof refRadius !== 'number' || !Number.isFinite(refRadius) || refRadius <= 0) {
      throw new RangeError(`walkthrough-nfc: processorOptions.refRadius must be a distance > 0 m, got ${refRadius}`);
    }
    if (options.numberOfOutputs !== maxDegree + 1) {
      throw new RangeError(`walkthrough-nfc: numberOfOutputs must be maxDegree + 1 = ${maxDegree + 1}, got ${options.numberOfOutputs}`);
    }
    this.maxDegree = maxDegree;
    this.refRadius = refRadius;
    this.maxBoostDb = typeof o.maxBoostDb === 'number' && o.maxBoostDb >= 0 ? o.maxBoostDb : 24;
    this.filters = [];
    for (let n = 0; n <= maxDegree; n++) this.filters.push(new BiquadCascade(Math.ceil(n / 2)));
    this.distance = NaN;
    this.scratch = new Float32Array(128);
  }

  /** @param {number} d */
  updateDistance(d) {
    // NaN, negative or infinite requests keep the last valid distance (the first one falls back to
    // the reference radius, i.e. no filtering).
    if (!Number.isFinite(d) || d < 0) {
      if (!Number.isNaN(this.distance)) return;
      d = this.refRadius;
    }
    const r = clampNfcDistance(d, this.refRadius, this.maxDegree, this.maxBoostDb);
    if (r === this.distance) return;
    this.distance = r;
    for (let n = 1; n <= this.maxDegree; n++) this.filters[n].setSections(nfcSections(n, r, this.refRadius, scope.sampleRate));
  }

  /**
   * @param {Float32Array[][]} inputs
   * @param {Float32Array[][]} outputs
   * @param {Record<string, Float32Array>} parameters
   */
  process(inputs, outputs, parameters) {
    const p = parameters.distance;
    this.updateDistance(p[p.length - 1]);
    const frames = outputs[0] && outputs[0][0] ? outputs[0][0].length : 128;
    let x = inputs[0] && inputs[0][0];
    if (!x) {
      // Disconnected input: keep the filters running on silence so their tails decay.
      if (this.scratch.length !== frames) this.scratch = new Float32Array(frames);
      this.scratch.fill(0);
      x = this.scratch;
    }
    for (let n = 0; n <= this.maxDegree; n++) {
      const out = outputs[n] && outputs[n][0];
      if (!out) continue;
      if (n === 0) out.set(x);
      else this.filters[n].process(x, out);
    }
    return true;
  }
}

scope.registerProcessor(NFC_PROCESSOR_NAME, NfcProcessor);
