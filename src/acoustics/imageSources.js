// Allen & Berkley image method for the shoebox [0,W]×[0,L]×[0,H]. A path that hits walls w1, w2
// (in that order, from the source) is heard from the image M_w2(M_w1(s)): reflect the source across
// the first wall, then the result across the second. Facing directions are mirrored the same way
// (the component normal to the wall changes sign), which keeps the angle between a speaker's
// facing and its outgoing ray, so eq. (5) stays right for every image.
//
// Second order: reflections across perpendicular walls commute (x0 then y0 gives the same image as
// y0 then x0, and which wall the ray really meets first depends on where the listener stands), so
// each pair of different axes is one path, listed in x, y, z order; two parallel walls do not
// commute, so x0→x1 and x1→x0 are distinct paths. A wall never follows itself (that would undo the
// reflection). 6 + 4·3 + 2·3 = 6 first-order and 18 second-order paths.

/** @typedef {import('../scene/types.js').Vec3} Vec3 */
/** @typedef {import('../scene/types.js').Room} Room */
/** @typedef {'x0'|'x1'|'y0'|'y1'|'z0'|'z1'} Wall */
/** @typedef {{order:0|1|2, walls:Wall[], position:Vec3, facing:Vec3}} ImagePath */

/** @type {readonly Wall[]} */
export const WALLS = Object.freeze(['x0', 'x1', 'y0', 'y1', 'z0', 'z1']);

const AXIS = /** @type {const} */ ({ x: 'width', y: 'length', z: 'height' });

/**
 * Mirror a point and a direction across one wall of the room.
 * @param {Wall} wall
 * @param {Room} room
 * @param {Vec3} position
 * @param {Vec3} facing
 * @returns {{position:Vec3, facing:Vec3}}
 */
export function mirrorAcrossWall(wall, room, position, facing) {
  const axis = /** @type {'x'|'y'|'z'} */ (wall[0]);
  const plane = wall[1] === '0' ? 0 : room[AXIS[axis]];
  const p = { ...position };
  const f = { ...facing };
  p[axis] = 2 * plane - position[axis];
  f[axis] = -facing[axis];
  return { position: p, facing: f };
}

/** @returns {Wall[][]} the 18 second-order wall sequences, in a fixed order */
function secondOrderSequences() {
  /** @type {Wall[][]} */
  const out = [];
  for (const a of WALLS) {
    for (const b of WALLS) {
      if (a === b) continue;
      // Different axes commute: keep only the x<y<z order. Same axis: both orders.
      if (a[0] !== b[0] && a[0] > b[0]) continue;
      out.push([a, b]);
    }
  }
  return out;
}

const SEQUENCES = Object.freeze([[[]], WALLS.map((w) => [w]), secondOrderSequences()]);

/**
 * The direct path and image sources of one speaker up to `maxOrder`: 1, 7 or 25 paths.
 * @param {{position:Vec3, facing:Vec3}} speaker
 * @param {Room} room
 * @param {number} maxOrder 0, 1 or 2
 * @returns {ImagePath[]}
 */
export function imagePaths(speaker, room, maxOrder) {
  if (!Number.isInteger(maxOrder) || maxOrder < 0 || maxOrder > 2) {
    throw new RangeError(`imagePaths: maxOrder must be 0, 1 or 2, got ${maxOrder}`);
  }
  for (const k of /** @type {const} */ (['width', 'length', 'height'])) {
    if (!room || !(room[k] > 0) || !Number.isFinite(room[k])) {
      throw new RangeError(`imagePaths: room.${k} must be a positive number of metres, got ${room && room[k]}`);
    }
  }
  /** @type {ImagePath[]} */
  const paths = [];
  for (let order = 0; order <= maxOrder; order++) {
    for (const walls of SEQUENCES[order]) {
      let state = { position: { ...speaker.position }, facing: { ...speaker.facing } };
      for (const w of walls) state = mirrorAcrossWall(w, room, state.position, state.facing);
      paths.push({ order: /** @type {0|1|2} */ (order), walls: [...walls], ...state });
    }
  }
  return paths;
}
