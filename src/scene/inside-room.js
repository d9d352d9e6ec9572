// Is a point inside the room box [0,width]×[0,length]×[0,height]? Points on a wall count as inside.

import { SCENE_LIMITS } from './limits.js';

/**
 * @param {{width:number, length:number, height:number}} room
 * @param {import('./types.js').Vec3} p
 * @returns {string|null} null when inside, else which bounds are crossed, in words
 */
export function outsideRoom(room, p) {
  const eps = SCENE_LIMITS.roomTolerance;
  const issues = [];
  /** @param {'x'|'y'|'z'} axis @param {number} extent @param {string} name */
  const check = (axis, extent, name) => {
    const v = p[axis];
    if (v < -eps) issues.push(`${axis} = ${v} < 0`);
    else if (v > extent + eps) issues.push(`${axis} = ${v} > ${name} ${extent}`);
  };
  check('x', room.width, 'width');
  check('y', room.length, 'length');
  check('z', room.height, 'height');
  return issues.length ? issues.join(', ') : null;
}
