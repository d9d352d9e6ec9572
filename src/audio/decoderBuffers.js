// Decoder filters become one stereo AudioBuffer per Ambisonics channel (left filter, right
// filter), at the context's rate: Chromium refuses a ConvolverNode buffer at another rate, and
// letting the browser resample costs up to 8 dB at 20 kHz, so the filters go through our
// Kaiser-windowed sinc resampler instead.
import { resample } from '../dsp/resample.js';

/**
 * @param {BaseAudioContext} ctx
 * @param {import('../hrtf/types.js').DecoderFilters} filters
 * @returns {AudioBuffer[]} one 2-channel buffer per Ambisonics channel
 */
export function decoderBuffers(ctx, filters) {
  checkFilters(filters);
  const rate = ctx.sampleRate;
  // The resampler keeps sample values (right for signals); an impulse response must keep its
  // frequency response instead, whose DC gain is the sum of its taps: at twice the rate there are
  // twice as many taps, so each is scaled by from/to (without it 96 kHz played 48 kHz HRIRs +6 dB).
  const scale = filters.sampleRate / rate;
  const convert = (/** @type {Float32Array} */ x) => {
    if (filters.sampleRate === rate) return x;
    const y = resample(x, filters.sampleRate, rate);
    for (let i = 0; i < y.length; i++) y[i] *= scale;
    return y;
  };
  const out = [];
  for (let c = 0; c < filters.channels; c++) {
    const left = convert(filters.left[c]);
    const right = convert(filters.right[c]);
    const buffer = ctx.createBuffer(2, Math.max(1, left.length, right.length), rate);
    buffer.getChannelData(0).set(left);
    buffer.getChannelData(1).set(right);
    out.push(buffer);
  }
  return out;
}

/** @param {import('../hrtf/types.js').DecoderFilters} f */
function checkFilters(f) {
  if (!f || !Array.isArray(f.left) || !Array.isArray(f.right)) {
    throw new TypeError('decoder filters must come from designDecoder (left/right arrays of Float32Array)');
  }
  if (!Number.isInteger(f.channels) || f.channels < 1 || f.left.length !== f.channels || f.right.length !== f.channels) {
    throw new RangeError(`decoder filters: ${f.channels} channels declared, ${f.left.length} left and ${f.right.length} right filters given`);
  }
  if (!(f.sampleRate > 0)) throw new RangeError(`decoder filters: sample rate must be positive, got ${f.sampleRate}`);
  for (let c = 0; c < f.channels; c++) {
    for (const [ear, x] of [['left', f.left[c]], ['right', f.right[c]]]) {
      for (let i = 0; i < x.length; i++) {
        if (!Number.isFinite(x[i])) throw new RangeError(`decoder filters: ${ear} filter of channel ${c}, tap ${i} is ${x[i]}`);
      }
    }
  }
}
