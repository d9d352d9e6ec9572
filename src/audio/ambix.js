// Our Ambisonics streams are N3D; files for other tools are AmbiX, i.e. ACN/SN3D. The two differ
// by sqrt(2n+1) per degree n. Only the 3D channel set has an AmbiX layout: the 2D and mixed sets
// have no standard file format, so they are refused rather than written mislabelled.
import { channelDegrees } from '../ambisonics/channels.js';

/**
 * @param {Float32Array[]} channels  N3D, ACN order
 * @param {import('../acoustics/types.js').AmbiType} type
 * @param {number} order
 * @returns {Float32Array[]} SN3D copies
 */
export function n3dToAmbix(channels, type, order) {
  if (type !== '3D') throw new RangeError(`AmbiX (ACN/SN3D) needs 3D Ambisonics; ${type} has no AmbiX layout`);
  const degrees = channelDegrees(type, order);
  if (channels.length !== degrees.length) {
    throw new RangeError(`3D order ${order} has ${degrees.length} channels, got ${channels.length}`);
  }
  return channels.map((x, c) => {
    const scale = 1 / Math.sqrt(2 * degrees[c] + 1);
    const y = new Float32Array(x.length);
    for (let i = 0; i < x.length; i++) y[i] = x[i] * scale;
    return y;
  });
}
