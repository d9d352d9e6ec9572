// The chain from a device's raw rotation to the tracker rotation the engine composes with the UI:
// device correction (invert, flips) → recentre → smoothing. Order matters: the reference is taken
// on corrected data so recentring means the same whatever the switches say, and smoothing runs
// last so a recentre is not smeared into a slow glide.

import { correctDevice, recentreReference, relativeTo } from './orientation.js';
import { identity, isRotation } from './rotation.js';
import { createSmoother } from './smoothing.js';

/**
 * @typedef {object} PipelineOptions
 * @property {import('./orientation.js').DeviceCorrection} [correction]
 * @property {import('./smoothing.js').SmootherOptions | false} [smoothing] false = raw
 * @property {false|'yaw'|'full'} [autoRecentre] recentre on the first sample (a phone's compass
 *   heading means nothing in the room); false for MrHeadTracker, whose button sets its own front
 */

/** @param {PipelineOptions} [options] */
export function createPipeline(options = {}) {
  let correction = { ...(options.correction ?? {}) };
  let smoother = options.smoothing === false ? null : createSmoother(options.smoothing ?? {});
  /** @type {false|'yaw'|'full'} */
  let pendingRecentre = options.autoRecentre ?? false;
  let ref = identity();
  /** @type {Float64Array | null} last corrected device rotation */
  let last = null;
  /** the last raw device rotation, so a change of correction applies at once */
  let lastRaw = null;
  let lastTime = 0;

  /** @returns {Float64Array} */
  function output() {
    const rel = relativeTo(last, ref);
    return smoother ? smoother.update(rel, lastTime) : rel;
  }

  return {
    /**
     * @param {ArrayLike<number>} R raw device rotation
     * @param {number} timeMs
     * @returns {Float64Array} tracker rotation relative to the recentred front
     */
    process(R, timeMs) {
      if (!isRotation(R, 1e-4)) throw new RangeError('head tracker produced a matrix that is not a rotation');
      lastRaw = Float64Array.from(R);
      last = correctDevice(R, correction);
      lastTime = timeMs;
      if (pendingRecentre) {
        ref = recentreReference(last, pendingRecentre);
        pendingRecentre = false;
        smoother?.reset();
      }
      return output();
    },
    /**
     * Makes the current orientation straight ahead. Before any sample, it applies to the first.
     * @param {'yaw'|'full'} [mode] default 'yaw'
     * @returns {Float64Array | null} the recentred rotation now, or null before any sample
     */
    recentre(mode = 'yaw') {
      recentreReference(identity(), mode); // validates mode before changing any state
      if (!last) { pendingRecentre = mode; return null; }
      ref = recentreReference(last, mode);
      smoother?.reset();
      return output();
    },
    /** Forget the reference (identity = the device's own front). */
    clearRecentre() { ref = identity(); pendingRecentre = false; smoother?.reset(); },
    /**
     * A reference taken under other corrections would be meaningless: this clears the recentre.
     * @param {import('./orientation.js').DeviceCorrection} c
     */
    /**
     * New device correction (invert, flips). A still tracker sends nothing, so the last sample is
     * corrected again and returned for the caller to emit (null before any sample).
     * @param {import('./orientation.js').DeviceCorrection} c
     * @returns {Float64Array | null}
     */
    setCorrection(c) {
      correction = { ...c };
      ref = identity();
      smoother?.reset();
      if (!lastRaw) return null;
      last = correctDevice(lastRaw, correction);
      return output();
    },
    /** @param {import('./smoothing.js').SmootherOptions | false} s */
    setSmoothing(s) { smoother = s === false ? null : createSmoother(s); },
    /** Clears the sample history (source switched or unplugged) but keeps the reference. */
    resetHistory() { smoother?.reset(); },
  };
}
