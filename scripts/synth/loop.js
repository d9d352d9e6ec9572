// The shared musical clock of every demo loop, and the two ways a loop is made seamless:
// events whose tails run past the end wrap round to the start (the loop is periodic by
// construction), and continuous generators render a little extra and cross-fade it into the head.

/**
 * @typedef {object} LoopSpec
 * @property {number} sampleRate  Hz
 * @property {number} bpm         quarter notes per minute
 * @property {number} beatsPerBar
 * @property {number} bars
 */

/** @type {LoopSpec} 4 bars of 4/4 at 120 BPM: 8 s. */
export const DEMO_LOOP = Object.freeze({ sampleRate: 48000, bpm: 120, beatsPerBar: 4, bars: 4 });

/**
 * Frames in one beat. The demo tempo makes this an integer, so every loop has the same length.
 * @param {LoopSpec} spec
 * @returns {number}
 */
export function beatFrames(spec) {
  const f = spec.sampleRate * 60 / spec.bpm;
  if (!Number.isInteger(f)) throw new Error(`loop: ${spec.bpm} BPM at ${spec.sampleRate} Hz is not a whole number of frames per beat`);
  return f;
}

/**
 * @param {LoopSpec} spec
 * @returns {number}
 */
export function loopFrames(spec) {
  return beatFrames(spec) * spec.beatsPerBar * spec.bars;
}

/**
 * Add `note` into the periodic buffer `out` starting at frame `start`, wrapping round the end.
 * @param {Float64Array} out
 * @param {ArrayLike<number>} note
 * @param {number} start  frame (any integer; taken modulo the loop length)
 * @param {number} [gain]
 */
export function addCircular(out, note, start, gain = 1) {
  const n = out.length;
  let j = ((Math.round(start) % n) + n) % n;
  for (let i = 0; i < note.length; i++) {
    out[j] += gain * note[i];
    if (++j === n) j = 0;
  }
}

/**
 * Turn `x` (loop length + fade frames) into a loop of `x.length - fade` frames whose end runs
 * continuously into its start: the extra tail fades out over the head while the head fades in.
 * 'equal-gain' (gains sum to 1) keeps a steady tone's level through the seam; 'equal-power'
 * (squared gains sum to 1) keeps the level of noise, whose head and tail are uncorrelated.
 * @param {Float64Array} x
 * @param {number} fade  frames
 * @param {'equal-gain'|'equal-power'} [law]
 * @returns {Float64Array}
 */
export function crossfadeLoop(x, fade, law = 'equal-gain') {
  const n = x.length - fade;
  if (!Number.isInteger(fade) || fade < 1 || n < fade) {
    throw new Error(`crossfadeLoop: fade ${fade} does not fit ${x.length} frames`);
  }
  const y = x.slice(0, n);
  for (let i = 0; i < fade; i++) {
    const s = Math.sin((Math.PI / 2) * (i + 0.5) / fade);
    const c = Math.cos((Math.PI / 2) * (i + 0.5) / fade);
    const [gIn, gOut] = law === 'equal-power' ? [s, c] : [s * s, c * c];
    y[i] = gIn * x[i] + gOut * x[n + i];
  }
  return y;
}

/**
 * Scale to a target RMS, or less if that would push the peak above `maxPeak`: loops of different
 * crest factor (drums vs organ) come out similarly loud without clipping. Silence stays silence.
 * @param {Float64Array} x
 * @param {number} rms      linear
 * @param {number} maxPeak  linear
 * @returns {Float64Array}
 */
export function normalizeLevel(x, rms, maxPeak) {
  let peak = 0;
  let energy = 0;
  for (const v of x) { peak = Math.max(peak, Math.abs(v)); energy += v * v; }
  if (peak === 0) return x;
  const g = Math.min(rms / Math.sqrt(energy / x.length), maxPeak / peak);
  return x.map((v) => v * g);
}

/**
 * Attack–exponential-decay envelope sample, t in seconds.
 * @param {number} t
 * @param {number} attack  s
 * @param {number} decay   s (time constant)
 * @returns {number}
 */
export function percEnvelope(t, attack, decay) {
  if (t < 0) return 0;
  return t < attack ? t / attack : Math.exp(-(t - attack) / decay);
}
