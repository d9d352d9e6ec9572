// Simulated recording of a four-capsule array: each capsule is an ideal cardioid (0.5 + 0.5 cos θ)
// at the position and facing the scene's virtual speaker k will have (docs/conventions.md: speaker
// k at center + centerDistance·u_k, u_k at world azimuth rotation + 90°(k−1), facing outward).
// Free field only: each source arrives once, delayed by r/c and attenuated by 1/r; the room the
// renderer adds later would otherwise be counted twice.

import { addDelayedCircular } from './fractional-delay.js';

/** @typedef {{x:number, y:number, z:number}} Vec3 */

/**
 * @typedef {object} RecordedSource
 * @property {ArrayLike<number>} signal  one loop period
 * @property {Vec3} position
 * @property {number} [gain]          linear, default 1
 * @property {number} [directivity]   γ of eq. (5) for the source's own radiation, default 1 (omni)
 * @property {{azim:number, elev:number}} [orientation]  source facing, world degrees
 */

const DEG = Math.PI / 180;
const EAR_HEIGHT = 1.6;

/**
 * Capsule k (index k-1) position and outward unit axis.
 * @param {{x:number, y:number, z?:number}} center
 * @param {number} centerDistance  m
 * @param {number} [rotation]      world degrees
 * @returns {{position: Vec3, axis: Vec3}[]}
 */
export function capsuleGeometry(center, centerDistance, rotation = 0) {
  const z = center.z ?? EAR_HEIGHT;
  return [0, 1, 2, 3].map((k) => {
    const az = (rotation + 90 * k) * DEG;
    const axis = { x: Math.cos(az), y: Math.sin(az), z: 0 };
    return {
      position: { x: center.x + centerDistance * axis.x, y: center.y + centerDistance * axis.y, z },
      axis,
    };
  });
}

/**
 * Amplitude and delay (s) with which a capsule hears a source.
 * @param {{position: Vec3, axis: Vec3}} capsule
 * @param {RecordedSource} source
 * @param {{c?: number, minDistance?: number}} [options]  minDistance keeps 1/r finite (default 0.1 m)
 * @returns {{gain: number, delay: number, distance: number}}
 */
export function capsulePickup(capsule, source, { c = 343, minDistance = 0.1 } = {}) {
  const dx = source.position.x - capsule.position.x;
  const dy = source.position.y - capsule.position.y;
  const dz = source.position.z - capsule.position.z;
  const distance = Math.hypot(dx, dy, dz);
  const r = Math.max(distance, minDistance);
  const cosTheta = distance > 0 ? (dx * capsule.axis.x + dy * capsule.axis.y + dz * capsule.axis.z) / distance : 1;
  const cardioid = 0.5 + 0.5 * cosTheta;
  const gamma = source.directivity ?? 1;
  let radiation = 1;
  if (gamma !== 1 && distance > 0) {
    const az = (source.orientation?.azim ?? 0) * DEG;
    const el = (source.orientation?.elev ?? 0) * DEG;
    // φ: between the source's facing and the direction from the source to the capsule.
    const cosPhi = -(Math.cos(el) * Math.cos(az) * dx + Math.cos(el) * Math.sin(az) * dy + Math.sin(el) * dz) / distance;
    radiation = gamma + (1 - gamma) * cosPhi;
  }
  return { gain: (source.gain ?? 1) * radiation * cardioid / r, delay: distance / c, distance };
}

/**
 * Four channels, channel k-1 = capsule k, each one loop period like the sources.
 * @param {{center: {x:number, y:number, z?:number}, centerDistance: number, rotation?: number}} array
 * @param {RecordedSource[]} sources
 * @param {number} sampleRate
 * @param {{c?: number, minDistance?: number}} [options]
 * @returns {Float64Array[]}
 */
export function recordArray(array, sources, sampleRate, options = {}) {
  if (!(array.centerDistance > 0)) throw new Error(`recordArray: centerDistance must be > 0, got ${array.centerDistance}`);
  if (sources.length === 0) throw new Error('recordArray: no sources to record');
  const frames = sources[0].signal.length;
  for (const s of sources) {
    if (s.signal.length !== frames) throw new Error(`recordArray: sources differ in length (${s.signal.length} vs ${frames})`);
  }
  return capsuleGeometry(array.center, array.centerDistance, array.rotation ?? 0).map((capsule) => {
    const out = new Float64Array(frames);
    for (const s of sources) {
      const { gain, delay } = capsulePickup(capsule, s, options);
      addDelayedCircular(out, s.signal, delay * sampleRate, gain);
    }
    return out;
  });
}
