// Per-frame numbers for every path (paper Fig. 4: distance → delay, distance gain, directivity;
// direction → encoder). Runs at 60 Hz over thousands of paths, so the plan is packed once into a
// typed array (cached per plan; plans are treated as immutable) and nothing is allocated per call
// when the caller passes `out`.

import { headRotation } from './pose.js';
import { finitePose } from './poseGuard.js';
import { propagationDelay } from './propagation.js';
import { nearFieldWeight } from './nearField.js';
import { distanceGain } from './distanceGain.js';
import { directivityGain } from './directivity.js';
import { DEG } from './vec3.js';

/** @typedef {import('./types.js').FrameParams} FrameParams */
/** @typedef {import('./types.js').RenderPlan} RenderPlan */
/** @typedef {import('./types.js').Pose} Pose */

/** Below this distance (m) a path has no usable direction: it is treated as r = 0. */
export const COINCIDENCE_EPSILON = 1e-9;

// Packed path layout: position, facing, speaker gain, gamma, alpha, g0.
const STRIDE = 10;

/** @type {WeakMap<object, {data: Float64Array, count: number, start: Pose}>} */
const packs = new WeakMap();

const R = new Float64Array(9);
const safePose = { x: 0, y: 0, z: 0, yaw: 0, pitch: 0, roll: 0 };

/**
 * Preallocated output for computeFrame.
 * @param {number} count number of paths
 * @returns {FrameParams}
 */
export function createFrameParams(count) {
  if (!Number.isInteger(count) || count < 0) {
    throw new RangeError(`createFrameParams: count must be a non-negative integer, got ${count}`);
  }
  const a = () => new Float64Array(count);
  return {
    distance: a(), delay: a(), distGain: a(), dirGain: a(), gain: a(), azimuth: a(), elevation: a(),
    headAzimuth: a(), headElevation: a(), nearField: a(), nfcDistance: a(),
  };
}

/**
 * @param {RenderPlan} plan
 * @returns {{data: Float64Array, count: number, start: Pose}}
 */
function packOf(plan) {
  const cached = packs.get(plan);
  if (cached && cached.count === plan.paths.length) return cached;
  const count = plan.paths.length;
  const data = new Float64Array(count * STRIDE);
  plan.paths.forEach((p, i) => {
    const s = plan.speakers[p.speakerIndex];
    if (!s) throw new RangeError(`computeFrame: path ${p.id} refers to missing speaker ${p.speakerIndex}`);
    data.set([p.position.x, p.position.y, p.position.z, p.facing.x, p.facing.y, p.facing.z,
      s.gain, s.directivity, s.distGain.a, s.distGain.g0], i * STRIDE);
  });
  const ls = plan.room.listenerStart;
  const start = { x: ls.x, y: ls.y, z: ls.z, yaw: plan.room.listenerYaw * DEG, pitch: 0, roll: 0 };
  const pack = { data, count, start: finitePose(start, { x: 0, y: 0, z: 0, yaw: Math.PI / 2, pitch: 0, roll: 0 }) };
  packs.set(plan, pack);
  return pack;
}

/**
 * Fills `out` with every path's numbers for the listener `pose`. Non-finite pose components are
 * replaced by the scene's start pose (use finitePose with the previous pose beforehand to hold the
 * last finite value instead); delays are capped at plan.maxDelay, which the DelayNodes could not
 * exceed anyway (it matters only for a listener outside the room).
 * @param {RenderPlan} plan
 * @param {Pose} pose radians, metres
 * @param {FrameParams} [out] reused when given (length plan.paths.length)
 * @returns {FrameParams}
 */
export function computeFrame(plan, pose, out) {
  if (!plan || !Array.isArray(plan.paths) || !Array.isArray(plan.speakers) || !plan.room) {
    throw new TypeError('computeFrame: expected a RenderPlan from makeRenderPlan');
  }
  const { data, count, start } = packOf(plan);
  const o = out ?? createFrameParams(count);
  if (o.distance.length !== count) {
    throw new RangeError(`computeFrame: out holds ${o.distance.length} paths, the plan has ${count}`);
  }
  const p = finitePose(pose, start, safePose);
  headRotation(p, R);
  const maxDelay = plan.maxDelay > 0 ? plan.maxDelay : Infinity;
  // View direction (first column of R): where a path at r = 0 is encoded.
  const viewAz = Math.atan2(R[3], R[0]);
  const viewEl = Math.atan2(R[6], Math.hypot(R[0], R[3]));

  for (let i = 0; i < count; i++) {
    const b = i * STRIDE;
    const dx = data[b] - p.x, dy = data[b + 1] - p.y, dz = data[b + 2] - p.z;
    const r = Math.sqrt(dx * dx + dy * dy + dz * dz);
    const gamma = data[b + 7], alpha = data[b + 8], g0 = data[b + 9];

    o.distance[i] = r;
    o.nfcDistance[i] = r;
    const delay = propagationDelay(r);
    o.delay[i] = delay < maxDelay ? delay : maxDelay;
    const gDist = distanceGain(r, alpha, g0);
    o.distGain[i] = gDist;

    let gDir, near;
    if (r < COINCIDENCE_EPSILON) {
      // No direction: encode straight ahead, keep only W (near = 0) and the pattern's omni part γ.
      gDir = gamma;
      near = 0;
      o.azimuth[i] = viewAz; o.elevation[i] = viewEl;
      o.headAzimuth[i] = 0; o.headElevation[i] = 0;
    } else {
      // cos φ between the facing and the direction path → listener, which is −d/r.
      // Clamped because rounding can push |cos φ| a hair past 1.
      const c = -(data[b + 3] * dx + data[b + 4] * dy + data[b + 5] * dz) / r;
      const cosPhi = c > 1 ? 1 : c < -1 ? -1 : c;
      gDir = directivityGain(gamma, cosPhi);
      near = nearFieldWeight(r);
      o.azimuth[i] = Math.atan2(dy, dx);
      o.elevation[i] = Math.atan2(dz, Math.sqrt(dx * dx + dy * dy));
      const hx = R[0] * dx + R[3] * dy + R[6] * dz;
      const hy = R[1] * dx + R[4] * dy + R[7] * dz;
      const hz = R[2] * dx + R[5] * dy + R[8] * dz;
      o.headAzimuth[i] = Math.atan2(hy, hx);
      o.headElevation[i] = Math.atan2(hz, Math.sqrt(hx * hx + hy * hy));
    }
    o.dirGain[i] = gDir;
    o.nearField[i] = near;
    o.gain[i] = data[b + 6] * gDist * gDir;
  }
  return o;
}
