// Jitter removal for head rotations: a one-euro filter (Casiez, Roussel & Vogel, CHI 2012) whose
// state is a unit quaternion and whose low-pass step is a slerp.
//
// Why one-euro: a fixed low-pass trades jitter against lag; a head at rest wants heavy smoothing
// (sensor noise is audible as a wobbling source) while a head turning wants almost none. The
// cut-off rises with the filtered angular speed, f_c = f_min + β·ω, so the lag τ = 1/(2π f_c)
// shrinks as the head moves; the angular error of a steady turn, ω·τ, never exceeds 1/(2πβ) rad.
// Slerp follows the shorter arc (q ≡ −q), and a quaternion has no ±180° yaw seam, so a turn
// through the back of the head never spins the long way.

import { angleBetween, matrixToQuaternion, quaternionToMatrix, slerp } from './rotation.js';

/**
 * @typedef {object} SmootherOptions
 * @property {number} [minCutoff]   Hz, cut-off at rest (default 1.5)
 * @property {number} [beta]        Hz per rad/s of angular speed (default 12: steady-turn error ≤ 0.8°)
 * @property {number} [speedCutoff] Hz, low-pass on the speed estimate (default 25)
 */

/** Samples closer than this (ms) belong to one tracker frame. */
const SAME_INSTANT_MS = 1;

/** @param {number} cutoff Hz @param {number} dt s @returns {number} first-order smoothing factor */
function alpha(cutoff, dt) {
  const tau = 1 / (2 * Math.PI * cutoff);
  return 1 / (1 + tau / dt);
}

/**
 * @param {string} name
 * @param {unknown} v
 * @param {number} dflt
 * @returns {number}
 */
function positive(name, v, dflt) {
  if (v === undefined) return dflt;
  if (typeof v !== 'number' || !Number.isFinite(v) || v < 0) {
    throw new RangeError(`smoothing ${name} must be a finite number >= 0, got ${JSON.stringify(v)}`);
  }
  return v;
}

/**
 * @param {SmootherOptions} [options]
 */
export function createSmoother(options = {}) {
  const minCutoff = positive('minCutoff', options.minCutoff, 1.5);
  const beta = positive('beta', options.beta, 12);
  const speedCutoff = positive('speedCutoff', options.speedCutoff, 25);
  if (minCutoff === 0 && beta === 0) throw new RangeError('smoothing minCutoff and beta cannot both be 0 (the output would never move)');
  if (speedCutoff === 0) throw new RangeError('smoothing speedCutoff must be > 0');

  /** @type {import('./rotation.js').Quat | null} */
  let qHat = null;
  /** @type {import('./rotation.js').Quat | null} */
  let qPrevRaw = null;
  let tPrev = 0;
  let speed = 0;
  /** state before the last sample, to redo it when a same-instant sample corrects it */
  let before = null;
  let lastTime = -Infinity;

  return {
    /**
     * @param {ArrayLike<number>} R rotation (row-major)
     * @param {number} timeMs sample time, milliseconds (event timestamps)
     * @returns {Float64Array} the smoothed rotation
     */
    update(R, timeMs) {
      if (!Number.isFinite(timeMs)) throw new RangeError(`smoothing needs a finite time in ms, got ${timeMs}`);
      const q = matrixToQuaternion(R);
      // A tracker frame arrives as several messages within a millisecond (w, then x, y, z each
      // commit on their own): the later ones complete the same instant, so they replace the
      // previous sample instead of counting as a new, almost weightless step.
      if (before && timeMs - lastTime < SAME_INSTANT_MS) ({ qHat, qPrevRaw, tPrev, speed } = before);
      before = { qHat, qPrevRaw, tPrev, speed };
      lastTime = timeMs;
      if (qHat === null) {
        qHat = q; qPrevRaw = q; tPrev = timeMs;
        return quaternionToMatrix(qHat);
      }
      // A floor keeps the rates finite should two instants still be this close.
      const dt = Math.max(timeMs - tPrev, 0.1) / 1000;
      tPrev = timeMs;
      const rawSpeed = angleBetween(qPrevRaw, q) / dt;
      qPrevRaw = q;
      speed += alpha(speedCutoff, dt) * (rawSpeed - speed);
      qHat = slerp(qHat, q, alpha(minCutoff + beta * speed, dt));
      return quaternionToMatrix(qHat);
    },
    /** Forget the state: the next sample passes through unchanged (after a recentre or a source switch). */
    reset() { qHat = null; qPrevRaw = null; speed = 0; before = null; lastTime = -Infinity; },
  };
}
