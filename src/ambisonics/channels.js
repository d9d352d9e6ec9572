// Channel sets of docs/conventions.md: which types exist, how many channels an order has and the
// SH degree behind each channel. Every module that takes (type, order) validates through here so
// the limits live in one place.

/** @typedef {import('../acoustics/types.js').AmbiType} AmbiType */

// 3D stops at 4 and 2D at 15 because Web Audio mergers/splitters cap at 32 channels; mixed stops at
// 10 because its virtual loudspeakers need a t-design of degree 2N+1 <= 21.
const LIMITS = Object.freeze({
  '3D': Object.freeze([0, 4]),
  '2D': Object.freeze([0, 15]),
  mixed: Object.freeze([1, 10]),
});

/**
 * @param {unknown} type
 * @returns {asserts type is AmbiType}
 */
export function checkType(type) {
  if (typeof type !== 'string' || !Object.prototype.hasOwnProperty.call(LIMITS, type)) {
    throw new TypeError(`Ambisonics type must be '3D', '2D' or 'mixed', got ${JSON.stringify(type)}`);
  }
}

/**
 * Highest order the type supports.
 * @param {AmbiType} type
 * @returns {number}
 */
export function maxOrder(type) {
  checkType(type);
  return LIMITS[type][1];
}

/**
 * Lowest order the type supports (mixed needs first-order height, so starts at 1).
 * @param {AmbiType} type
 * @returns {number}
 */
export function minOrder(type) {
  checkType(type);
  return LIMITS[type][0];
}

/**
 * Throws a readable error unless `order` is an integer in the type's range.
 * @param {AmbiType} type
 * @param {unknown} order
 */
export function checkTypeOrder(type, order) {
  checkType(type);
  const [lo, hi] = LIMITS[type];
  if (typeof order !== 'number' || !Number.isInteger(order) || order < lo || order > hi) {
    throw new RangeError(`${type} Ambisonics order must be an integer from ${lo} to ${hi}, got ${String(order)}`);
  }
}

/**
 * Number of channels: 3D (N+1)^2, 2D 2N+1, mixed 2N+2.
 * @param {AmbiType} type
 * @param {number} order
 * @returns {number}
 */
export function channelCount(type, order) {
  checkTypeOrder(type, order);
  if (type === '3D') return (order + 1) * (order + 1);
  if (type === '2D') return 2 * order + 1;
  return 2 * order + 2;
}

/**
 * SH (or circular-harmonic) degree n of every channel, in channel order.
 * @param {AmbiType} type
 * @param {number} order
 * @returns {Int32Array}
 */
export function channelDegrees(type, order) {
  const count = channelCount(type, order);
  const out = new Int32Array(count);
  if (type === '3D') {
    for (let n = 0, i = 0; n <= order; n++) for (let k = 0; k < 2 * n + 1; k++) out[i++] = n;
  } else if (type === '2D') {
    for (let i = 1; i < count; i++) out[i] = (i + 1) >> 1;
  } else {
    out[1] = out[2] = out[3] = 1;
    for (let i = 4; i < count; i++) out[i] = i >> 1;
  }
  return out;
}
