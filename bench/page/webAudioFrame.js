// World frame (x width, y length, z up) to Web Audio's listener frame (y up, -z ahead by default),
// for the baselines, which speak Web Audio's coordinates.

/** @param {{x:number, y:number, z:number}} p */
export const toWebAudio = (p) => [p.x, p.z, -p.y];

/**
 * Forward and up vectors of a pose in Web Audio axes.
 * @param {import('../../src/acoustics/types.js').Pose} pose  pitch positive = nose down
 * @returns {{forward:number[], up:number[]}}
 */
export function orientationVectors(pose) {
  const cy = Math.cos(pose.yaw), sy = Math.sin(pose.yaw), cp = Math.cos(pose.pitch), sp = Math.sin(pose.pitch);
  const forward = { x: cy * cp, y: sy * cp, z: -sp };
  const up = { x: cy * sp, y: sy * sp, z: cp };
  return { forward: toWebAudio(forward), up: toWebAudio(up) };
}
