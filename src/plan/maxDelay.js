// DelayNodes need their maximum delay when they are created. The longest path a listener inside the
// room can hear is, for each image, its distance to the farthest room corner (distance to a fixed
// point is convex, so over the box its maximum sits at a corner). This is exact for any speaker,
// also one outside the room, and grows with the image order: for a source inside the room it is at
// most the diagonal D for direct paths, √(4W²+L²+H²)-like for first order and up to 3W along one
// axis for second order. Margin: ×1.1 plus 10 ms, so a listener dragged a little past a wall or a
// smoothed delay overshoot stays inside the line.

import { SPEED_OF_SOUND } from '../acoustics/propagation.js';

/** @typedef {import('../scene/types.js').Vec3} Vec3 */
/** @typedef {import('../scene/types.js').Room} Room */

export const DELAY_MARGIN_FACTOR = 1.1;
export const DELAY_MARGIN_SECONDS = 0.01;
/** Web Audio refuses maxDelayTime >= 180 s. */
export const WEB_AUDIO_MAX_DELAY = 179;

/**
 * Longest distance from any of `positions` to a point of the room box, never less than the room's
 * diagonal (so an empty scene still gets a sensible line).
 * @param {Room} room
 * @param {Vec3[]} positions image-source positions
 * @returns {number} m
 */
export function longestPath(room, positions) {
  const W = room.width, L = room.length, H = room.height;
  let longest = Math.hypot(W, L, H);
  for (const p of positions) {
    const dx = Math.max(Math.abs(p.x), Math.abs(p.x - W));
    const dy = Math.max(Math.abs(p.y), Math.abs(p.y - L));
    const dz = Math.max(Math.abs(p.z), Math.abs(p.z - H));
    longest = Math.max(longest, Math.hypot(dx, dy, dz));
  }
  return longest;
}

/**
 * @param {Room} room
 * @param {Vec3[]} positions
 * @returns {number} s, in (0, 179]
 */
export function maxDelayFor(room, positions) {
  const t = (longestPath(room, positions) / SPEED_OF_SOUND) * DELAY_MARGIN_FACTOR + DELAY_MARGIN_SECONDS;
  return Math.min(t, WEB_AUDIO_MAX_DELAY);
}
