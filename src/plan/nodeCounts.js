// The exact number of Web Audio nodes the engine builds for a plan, by kind. The engine reuses these
// functions, so the counts shown to the user (and asserted in tests) are the graph that runs.

/** @typedef {import('../acoustics/types.js').AmbiType} AmbiType */
/** @typedef {{channels:number}} BufferLike */
/** @typedef {{order:number, nfc:boolean}} PathLike */
/** @typedef {'worklet'|'nodes'} EncoderMode */

/** Mono lanes per encoder-worklet input: Web Audio's ChannelMerger cap. */
export const LANES_PER_MERGER = 32;

/** @param {BufferLike[]} buffers one AudioBufferSourceNode per file */
export const bufferSourceCount = (buffers) => buffers.length;
/** @param {BufferLike[]} buffers a ChannelSplitterNode only where a file has several channels */
export const splitterCount = (buffers) => buffers.filter((b) => b.channels > 1).length;
/** @param {PathLike[]} paths one DelayNode per path (eq. 7, Doppler) */
export const delayCount = (paths) => paths.length;
/** @param {PathLike[]} paths one GainNode per path: speaker gain × eq. (6) × eq. (5) */
export const pathGainCount = (paths) => paths.length;
/** @param {PathLike[]} paths a BiquadFilterNode on reflected paths only */
export const lowpassCount = (paths) => paths.filter((p) => p.order > 0).length;
/**
 * One AudioWorkletNode per path with NFC with the 'nodes' encoder; none with 'worklet', whose
 * processor runs the NFC filters itself.
 * @param {PathLike[]} paths @param {EncoderMode} [encoder]
 */
export const nfcCount = (paths, encoder = 'nodes') => (encoder === 'worklet' ? 0 : paths.filter((p) => p.nfc).length);
/**
 * One GainNode per path and channel (eq. 1) with the 'nodes' encoder; none with 'worklet', where
 * the encoder worklet applies every gain.
 * @param {PathLike[]} paths @param {number} channels @param {EncoderMode} [encoder]
 */
export const encoderGainCount = (paths, channels, encoder = 'nodes') => (encoder === 'worklet' ? 0 : paths.length * channels);
/**
 * Mono signals the encoder worklet reads: one per path, NFC or not (the worklet filters an NFC
 * lane per degree itself).
 * @param {{nfc:boolean}[]} paths
 */
export const encoderLaneCount = (paths) => paths.length;
/**
 * ChannelMergers feeding the encoder worklet, one per 32 lanes (each is one worklet input).
 * @param {PathLike[]} paths @param {EncoderMode} [encoder]
 */
export const encoderMergerCount = (paths, encoder = 'nodes') => (
  encoder === 'worklet' ? Math.ceil(encoderLaneCount(paths) / LANES_PER_MERGER) : 0);
/**
 * One encoder AudioWorkletNode per path set (it has as many inputs as mergers), none without paths.
 * @param {PathLike[]} paths @param {EncoderMode} [encoder]
 */
export const encoderWorkletCount = (paths, encoder = 'nodes') => (encoder === 'worklet' && paths.length > 0 ? 1 : 0);
/** @param {number} channels one summing GainNode per Ambisonics channel */
export const encoderBusCount = (channels) => channels;
/** @param {number} channels */
export const rotatorBusCount = (channels) => channels;
/** @param {number} channels one stereo-IR ConvolverNode per channel (SH-domain decoder) */
export const convolverCount = (channels) => channels;
/** Crossfade gain + master gain. */
export const outputCount = () => 2;

/**
 * Rotation gains: 3D rotates each degree n ≥ 1 by a full (2n+1)×(2n+1) block; 2D and mixed rotate
 * by yaw only, one 2×2 block per horizontal (sin mφ, cos mφ) pair, m = 1..N. W (and mixed's Z) pass
 * straight through.
 * @param {AmbiType} type
 * @param {number} order
 * @returns {number}
 */
export function rotatorGainCount(type, order) {
  if (type === '3D') {
    let n2 = 0;
    for (let n = 1; n <= order; n++) n2 += (2 * n + 1) * (2 * n + 1);
    return n2;
  }
  if (type === '2D' || type === 'mixed') return 4 * order;
  throw new RangeError(`rotatorGainCount: unknown Ambisonics type ${JSON.stringify(type)}`);
}

/**
 * @param {{buffers: BufferLike[], paths: PathLike[], type: AmbiType, order: number, channels: number,
 *   encoder?: EncoderMode}} g  encoder: default 'nodes'
 * @returns {Record<string, number>} per kind, plus `total`; the worklet kinds (encoderMergers,
 *   encoderWorklets) appear only with encoder 'worklet', so 'nodes' counts keep their old shape
 */
export function nodeCounts({ buffers, paths, type, order, channels, encoder = 'nodes' }) {
  if (encoder !== 'nodes' && encoder !== 'worklet') throw new RangeError(`nodeCounts: encoder must be 'worklet' or 'nodes', got ${JSON.stringify(encoder)}`);
  /** @type {Record<string, number>} */
  const counts = {
    bufferSources: bufferSourceCount(buffers),
    splitters: splitterCount(buffers),
    delays: delayCount(paths),
    pathGains: pathGainCount(paths),
    lowpasses: lowpassCount(paths),
    nfc: nfcCount(paths, encoder),
    encoderGains: encoderGainCount(paths, channels, encoder),
    ...(encoder === 'worklet' ? {
      encoderMergers: encoderMergerCount(paths, encoder),
      encoderWorklets: encoderWorkletCount(paths, encoder),
    } : {}),
    encoderBuses: encoderBusCount(channels),
    rotatorGains: rotatorGainCount(type, order),
    rotatorBuses: rotatorBusCount(channels),
    convolvers: convolverCount(channels),
    output: outputCount(),
  };
  counts.total = Object.values(counts).reduce((a, b) => a + b, 0);
  return counts;
}
