// The single gate every HrirSet passes, whether it came from SOFA or from the packed format: the
// decoder designer downstream trusts these invariants and never re-checks them.

import { HrtfError } from './HrtfError.js';
import {
  MAX_ABS_SAMPLE, MIN_SAMPLE_RATE, MAX_SAMPLE_RATE, MIN_DIRECTIONS, MAX_DIRECTIONS, MAX_TAPS, MAX_RADIUS,
} from './limits.js';

/** @typedef {import('../types.js').HrirSet} HrirSet */

const META_KEYS = ['title', 'license', 'source', 'convention'];

/**
 * Throws HrtfError naming the first violated invariant; returns the set unchanged otherwise.
 * @param {HrirSet} set
 * @param {string} [name]  file name for the messages
 * @returns {HrirSet}
 */
export function validateHrirSet(set, name = 'HRTF') {
  const fail = (msg) => { throw new HrtfError(`${name}: ${msg}`); };
  if (set == null || typeof set !== 'object') fail('no HRIR set');
  const { sampleRate, length, count, radius } = set;
  if (!Number.isFinite(sampleRate) || sampleRate < MIN_SAMPLE_RATE || sampleRate > MAX_SAMPLE_RATE) {
    fail(`sample rate ${sampleRate} Hz is outside ${MIN_SAMPLE_RATE}–${MAX_SAMPLE_RATE} Hz`);
  }
  if (!Number.isInteger(length) || length < 1 || length > MAX_TAPS) fail(`IR length ${length} is not 1–${MAX_TAPS} taps`);
  if (!Number.isInteger(count) || count < MIN_DIRECTIONS || count > MAX_DIRECTIONS) {
    fail(`${count} directions: at least ${MIN_DIRECTIONS} (at most ${MAX_DIRECTIONS}) are needed`);
  }
  if (!Number.isFinite(radius) || radius <= 0 || radius > MAX_RADIUS) fail(`measurement radius ${radius} m is not in (0, ${MAX_RADIUS}] m`);
  if (!(set.azimuth instanceof Float64Array) || set.azimuth.length !== count) fail('azimuth must be a Float64Array of one value per direction');
  if (!(set.elevation instanceof Float64Array) || set.elevation.length !== count) fail('elevation must be a Float64Array of one value per direction');
  // Directions travel as float32 in packed files: float32(π) exceeds π by 9e-8, so allow 1e-6 rad.
  const tol = 1e-6;
  for (let m = 0; m < count; m++) {
    const az = set.azimuth[m];
    const el = set.elevation[m];
    if (!Number.isFinite(az) || az < -Math.PI - tol || az > Math.PI + tol) fail(`direction ${m}: azimuth ${az} rad is not in [-π, π]`);
    if (!Number.isFinite(el) || Math.abs(el) > Math.PI / 2 + tol) fail(`direction ${m}: elevation ${el} rad is not in [-π/2, π/2]`);
  }
  checkEar(set.left, 'left', count, length, fail);
  checkEar(set.right, 'right', count, length, fail);
  if (set.meta == null || typeof set.meta !== 'object') fail('metadata missing');
  for (const k of META_KEYS) if (typeof set.meta[k] !== 'string') fail(`metadata "${k}" must be a string`);
  for (const [k, v] of Object.entries(set.meta)) if (typeof v !== 'string') fail(`metadata "${k}" must be a string`);
  return set;
}

/**
 * @param {Float32Array} ir
 * @param {string} ear
 * @param {number} count
 * @param {number} length
 * @param {(msg: string) => never} fail
 */
function checkEar(ir, ear, count, length, fail) {
  if (!(ir instanceof Float32Array) || ir.length !== count * length) {
    fail(`${ear}-ear IRs must be a Float32Array of ${count}×${length} samples`);
  }
  let energy = 0;
  for (let i = 0; i < ir.length; i++) {
    const v = ir[i];
    if (!Number.isFinite(v)) fail(`${ear}-ear IR of direction ${Math.floor(i / length)} holds a non-finite sample (${v})`);
    if (Math.abs(v) > MAX_ABS_SAMPLE) {
      fail(`${ear}-ear IR of direction ${Math.floor(i / length)} has a sample of ${v}: real HRIRs stay below ${MAX_ABS_SAMPLE} (corrupt data?)`);
    }
    energy += v * v;
  }
  if (energy === 0) fail(`every ${ear}-ear IR is silent`);
}
