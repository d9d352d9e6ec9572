// How a path set's signals reach the encoder worklet: lanes (mono signals), the channels each lane
// feeds, and where each path's numbers sit in the flat array the worklet ramps. Every path is one
// lane into every channel; an NFC lane is filtered per degree inside the worklet (output n of its
// degree-n cascade into the degree-n channels), so no NFC node and no per-degree lanes are needed.
// Lanes are packed 32 to a ChannelMerger, one merger per worklet input.
import { encoderLaneCount, LANES_PER_MERGER } from '../plan/nodeCounts.js';

// An NFC lane's distance before its first point, m: what the NFC node's SmoothParam starts at, so
// both encoders hold the same filters until a path is primed.
export const NFC_START_DISTANCE = 1;
// The NFC node's distance SmoothParam clamps to this: the same floor keeps the modes equal.
export const NFC_MIN_DISTANCE = 1e-3;

/**
 * @typedef {object} EncoderLayout
 * @property {number} channels           Ambisonics channels
 * @property {number[]} degrees          SH degree of each channel (processorOptions, for NFC)
 * @property {number[][]} laneChannels   per lane, the channels it feeds (processorOptions)
 * @property {number[][]} pathLanes      per path, its lanes (one)
 * @property {number[]} nfcLanes         the lanes the worklet runs NFC filters on (processorOptions)
 * @property {Int32Array} pathOffset     per path, its first gain entry; length paths + 1
 * @property {Int32Array} pathDistance   per path, the entry of its NFC distance, or -1
 * @property {Int32Array} pairChannel    per gain entry, its channel
 * @property {number} pairs              gain entries = paths × channels
 * @property {number} width              entries per point: the gains, then one distance per NFC lane
 * @property {number[]} mergerSizes      inputs of each ChannelMerger (32, …, the rest)
 */

/**
 * @param {{nfc:boolean}[]} paths
 * @param {ArrayLike<number>} degrees  SH degree of each channel (channelDegrees)
 * @returns {EncoderLayout}
 */
export function encoderLayout(paths, degrees) {
  if (!Array.isArray(paths)) throw new TypeError('encoderLayout: paths must be an array');
  const channels = degrees.length;
  if (!(channels >= 1 && channels <= 32)) throw new RangeError(`encoderLayout: 1..32 channels, got ${channels}`);
  const all = Array.from({ length: channels }, (_, c) => c);
  const laneChannels = paths.map(() => all);
  const pathLanes = paths.map((_, i) => [i]);
  const pathOffset = Int32Array.from({ length: paths.length + 1 }, (_, i) => i * channels);
  const pairs = paths.length * channels;
  const nfcLanes = [];
  const pathDistance = new Int32Array(paths.length).fill(-1);
  paths.forEach((p, i) => {
    if (!p.nfc) return;
    pathDistance[i] = pairs + nfcLanes.length;
    nfcLanes.push(i);
  });
  const pairChannel = Int32Array.from({ length: pairs }, (_, k) => k % channels);
  const lanes = laneChannels.length;
  if (lanes !== encoderLaneCount(paths)) throw new Error('encoderLayout: lane count disagrees with the plan');
  const mergerSizes = [];
  for (let first = 0; first < lanes; first += LANES_PER_MERGER) mergerSizes.push(Math.min(LANES_PER_MERGER, lanes - first));
  return {
    channels, degrees: Array.from(degrees), laneChannels, pathLanes, nfcLanes, pathOffset, pathDistance,
    pairChannel, pairs, width: pairs + nfcLanes.length, mergerSizes,
  };
}
