// MrHeadTracker's MIDI protocol (design.md §4): each orientation component i is a 14-bit value
// sent as two Control Changes, LSB on CC 48+i first, then MSB on CC 16+i, which commits.
// The firmware only sends components that changed, so the decoder keeps the others.
//
// Pitch sign: the firmware's YPR mode sends the z-y'-x'' Tait–Bryan angles of its quaternion
// (pitch = asin(2(wy − xz)), a right-handed rotation about y, y pointing left), so a positive
// pitch is nose DOWN, exactly our convention: no sign change at this boundary. The tests pin this
// by checking that a YPR message and the equivalent quaternion message give the same matrix.

import { fromYawPitchRoll, quaternionToMatrix } from './rotation.js';

/** @typedef {'auto'|'ypr'|'quaternion'} SchemeSetting */
/** @typedef {'ypr'|'quaternion'} Scheme */

const MSB_BASE = 16;
const LSB_BASE = 48;
const COMPONENTS = 4;
const DEG = Math.PI / 180;

/**
 * Degrees of a 14-bit YPR value: v·360/16384 − 180.
 * @param {number} v 0..16383
 * @returns {number}
 */
export function yprAngleFromValue(v) {
  return (v * 360) / 16384 - 180;
}

/**
 * Quaternion component of a 14-bit value: v/8191 − 1 (before normalisation).
 * @param {number} v 0..16383
 * @returns {number}
 */
export function quaternionComponentFromValue(v) {
  return v / 8191 - 1;
}

const SCHEMES = ['auto', 'ypr', 'quaternion'];

/**
 * @param {unknown} s
 * @returns {SchemeSetting}
 */
function checkScheme(s) {
  if (!SCHEMES.includes(/** @type {string} */ (s))) {
    throw new RangeError(`head tracker scheme must be 'auto', 'ypr' or 'quaternion', got ${JSON.stringify(s)}`);
  }
  return /** @type {SchemeSetting} */ (s);
}

/**
 * @param {unknown} c
 * @returns {number|'all'}
 */
function checkChannel(c) {
  if (c === 'all') return c;
  if (!Number.isInteger(c) || /** @type {number} */ (c) < 1 || /** @type {number} */ (c) > 16) {
    throw new RangeError(`MIDI channel must be an integer 1..16 or 'all', got ${JSON.stringify(c)}`);
  }
  return /** @type {number} */ (c);
}

/**
 * A stateful decoder: feed it every Control Change; it returns R_head (row-major, head frame x
 * front, y left, z up) whenever an MSB commits a component, otherwise null.
 *
 * Emitting on every commit (rather than waiting for a whole frame) keeps the latency at one MIDI
 * message; a frame in which several components change passes through at most three intermediate
 * orientations, each a valid (normalised) rotation mixing old and new components, gone within
 * the same millisecond.
 *
 * @param {{scheme?: SchemeSetting, channel?: number|'all'}} [options] channel 1..16 (default 1)
 */
export function createDecoder(options = {}) {
  let setting = checkScheme(options.scheme ?? 'auto');
  let channel = checkChannel(options.channel ?? 1);
  /** Latched once CC 19 or 51 has been seen: a YPR tracker never sends component 3. */
  let sawComponent3 = false;
  // 'auto' stays silent until it knows: a quaternion tracker's start-up frame (w, x, y, z) read
  // as YPR would flash "facing backwards" (w ≈ 1 reads as yaw ≈ 180°). The firmware sends a frame
  // in component order, so a commit on an index not above the previous one starts a new frame;
  // a whole frame without component 3 means YPR (until a CC 19/51 says otherwise).
  let frameWithout3 = false;
  let lastCommitted = -1;
  /** Raw 14-bit values; null until the component has been committed once. */
  const values = new Array(COMPONENTS).fill(null);
  /** LSB received since the last commit of each component. */
  const pendingLsb = new Array(COMPONENTS).fill(null);
  /** Last LSB ever seen: the best guess if an LSB message is lost in transit. */
  const lastLsb = new Array(COMPONENTS).fill(0);

  /** @returns {Scheme} */
  function scheme() {
    if (setting !== 'auto') return setting;
    return sawComponent3 ? 'quaternion' : 'ypr';
  }

  /** @returns {Float64Array | null} */
  function orientation() {
    if (scheme() === 'ypr') {
      // A component never sent yet sits at the device's zero (8192 = 0°).
      const a = [0, 1, 2].map((i) => yprAngleFromValue(values[i] ?? 8192) * DEG);
      return fromYawPitchRoll(a[0], a[1], a[2]);
    }
    // Unsent quaternion components default to the identity (w = 1, x = y = z = 0).
    const defaults = [16382, 8191, 8191, 8191];
    const q = [0, 1, 2, 3].map((i) => quaternionComponentFromValue(values[i] ?? defaults[i]));
    return quaternionToMatrix(q);
  }

  return {
    /**
     * @param {number} ch MIDI channel 1..16
     * @param {number} controller 0..127
     * @param {number} value 0..127
     * @returns {Float64Array | null} R_head after a commit, else null
     */
    feed(ch, controller, value) {
      for (const [name, v, max, min] of [['channel', ch, 16, 1], ['controller', controller, 127, 0], ['value', value, 127, 0]]) {
        if (!Number.isInteger(v) || v < min || v > max) {
          throw new RangeError(`MIDI ${name} must be an integer ${min}..${max}, got ${JSON.stringify(v)}`);
        }
      }
      if (channel !== 'all' && ch !== channel) return null;
      let i = controller - LSB_BASE;
      if (i >= 0 && i < COMPONENTS) {
        if (i === 3) sawComponent3 = true;
        pendingLsb[i] = value;
        lastLsb[i] = value;
        return null;
      }
      i = controller - MSB_BASE;
      if (i < 0 || i >= COMPONENTS) return null;
      if (i === 3) sawComponent3 = true;
      const lsb = pendingLsb[i] ?? lastLsb[i];
      pendingLsb[i] = null;
      values[i] = 128 * value + lsb;
      if (setting === 'auto' && !sawComponent3 && !frameWithout3) {
        if (i > lastCommitted) { lastCommitted = i; return null; }
        frameWithout3 = true;
      }
      if (i === 3 && scheme() === 'ypr') return null; // forced YPR: component 3 means nothing
      return orientation();
    },
    /** @returns {Scheme} the scheme in use ('auto' reads 'ypr' until CC 19/51 arrives) */
    get scheme() { return scheme(); },
    /** @param {SchemeSetting} s */
    setScheme(s) { setting = checkScheme(s); },
    /** @param {number|'all'} c */
    setChannel(c) { channel = checkChannel(c); },
    /** Forgets half-received pairs, e.g. after the device was unplugged mid-message. */
    resetPending() { pendingLsb.fill(null); lastLsb.fill(0); },
    /** The orientation from the values held now (identity before any message), or null. */
    current() { return orientation(); },
  };
}
