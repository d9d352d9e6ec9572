// How a path set's signals reach the encoder worklet: lanes (mono signals), the channels each lane
// feeds, and where each path's gains sit in the flat gain array the worklet ramps. A plain path is
// one lane into every channel; an NFC path is one lane per degree n (its NFC node's output n) into
// the degree-n channels, so NFC stays exactly as with GainNode encoders. Lanes are packed 32 to a
// ChannelMerger, one merger per worklet input.
import { encoderLaneCount, LANES_PER_MERGER } from '../plan/nodeCounts.js';

/**
 * @typedef {object} EncoderLayout
 * @property {number} channels           Ambisonics channels
 * @property {number[][]} laneChannels   per lane, the channels it feeds (processorOptions)
 * @property {number[][]} pathLanes      per path, its lanes (NFC: index n = degree n)
 * @property {Int32Array} pathOffset     per path, its first entry in the gain array; length paths + 1
 * @property {Int32Array} pairChannel    per gain entry, its channel
 * @property {number} pairs              gain entries = paths × channels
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
  const maxDegree = Math.max(...Array.from(degrees));
  const all = Array.from({ length: channels }, (_, c) => c);
  const byDegree = Array.from({ length: maxDegree + 1 }, (_, n) => all.filter((c) => degrees[c] === n));
  /** @type {number[][]} */
  const laneChannels = [];
  const pathLanes = [];
  const pathOffset = new Int32Array(paths.length + 1);
  const pairChannel = [];
  paths.forEach((p, i) => {
    pathOffset[i] = pairChannel.length;
    const groups = p.nfc ? byDegree : [all];
    const lanes = [];
    for (const group of groups) {
      lanes.push(laneChannels.length);
      laneChannels.push(group);
      pairChannel.push(...group);
    }
    pathLanes.push(lanes);
  });
  pathOffset[paths.length] = pairChannel.length;
  const lanes = laneChannels.length;
  if (lanes !== encoderLaneCount(paths, maxDegree)) throw new Error('encoderLayout: lane count disagrees with the plan');
  const mergerSizes = [];
  for (let first = 0; first < lanes; first += LANES_PER_MERGER) mergerSizes.push(Math.min(LANES_PER_MERGER, lanes - first));
  return { channels, laneChannels, pathLanes, pathOffset, pairChannel: Int32Array.from(pairChannel), pairs: pairChannel.length, mergerSizes };
}
