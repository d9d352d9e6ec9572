// The listener's walk during a measured render: 1 m/s along +y with the head swinging ±30° at
// 0.5 Hz, so every delay, gain and rotation parameter keeps ramping, as in real use.
import { LISTENER } from './syntheticScene.js';

/**
 * @param {number} t  s
 * @returns {import('../../src/acoustics/types.js').Pose}
 */
export function walkPose(t) {
  return {
    x: LISTENER.x,
    y: LISTENER.y + 1.0 * t,
    z: LISTENER.z,
    yaw: Math.PI / 2 + (Math.PI / 6) * Math.sin(Math.PI * t),
    pitch: 0.1 * Math.sin(2 * Math.PI * 0.3 * t),
    roll: 0,
  };
}
