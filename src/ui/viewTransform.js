// Maps the room (metres, y up) onto the canvas (pixels, y down), keeping the room to scale.

/**
 * @typedef {object} ViewTransform
 * @property {number} scale   pixels per metre
 * @property {number} ox      canvas x of the room's x = 0
 * @property {number} oy      canvas y of the room's y = 0
 */

/**
 * Fits a room of width x length into a canvas with a margin, centred.
 * @param {{width:number, length:number}} room
 * @param {number} cw canvas width (CSS px)
 * @param {number} ch canvas height (CSS px)
 * @param {number} [margin] px
 * @returns {ViewTransform}
 */
export function fitRoom(room, cw, ch, margin = 24) {
  const aw = Math.max(1, cw - 2 * margin);
  const ah = Math.max(1, ch - 2 * margin);
  const scale = Math.min(aw / room.width, ah / room.length);
  const ox = (cw - room.width * scale) / 2;
  const oy = (ch + room.length * scale) / 2;
  return { scale, ox, oy };
}

/**
 * @param {ViewTransform} t
 * @param {number} x metres
 * @param {number} y metres
 * @returns {[number, number]} canvas px
 */
export function toCanvas(t, x, y) {
  return [t.ox + x * t.scale, t.oy - y * t.scale];
}

/**
 * @param {ViewTransform} t
 * @param {number} px
 * @param {number} py
 * @returns {[number, number]} metres
 */
export function toRoom(t, px, py) {
  return [(px - t.ox) / t.scale, (t.oy - py) / t.scale];
}
