// SOFA position variables (SourcePosition, ListenerView, …) → Cartesian metres. Real files spell
// their attributes loosely ("degree, degree, meter", "metre", "deg"), so parsing is lenient, but an
// attribute we cannot understand is an error: guessing a unit silently would misplace every direction.

import { HrtfError } from './HrtfError.js';

const ANGLE_UNITS = { degree: Math.PI / 180, degrees: Math.PI / 180, deg: Math.PI / 180, radian: 1, radians: 1, rad: 1 };
const LENGTH_UNITS = { metre: 1, meter: 1, metres: 1, meters: 1, m: 1, centimetre: 0.01, centimeter: 0.01, cm: 0.01, millimetre: 0.001, millimeter: 0.001, mm: 0.001 };

/**
 * @typedef {object} CoordinateSystem
 * @property {'cartesian'|'spherical'} type
 * @property {[number, number, number]} scale  factors turning each stored component into m or rad
 */

/**
 * @param {string|null} typeAttr   the variable's Type attribute (null: absent)
 * @param {string|null} unitsAttr  the variable's Units attribute
 * @param {string} variable        for messages
 * @returns {CoordinateSystem}
 */
export function parseCoordinateSystem(typeAttr, unitsAttr, variable) {
  const type = (typeAttr ?? 'cartesian').trim().toLowerCase();
  if (type !== 'cartesian' && type !== 'spherical') {
    throw new HrtfError(`${variable}: coordinate type "${typeAttr}" is not supported (cartesian or spherical)`);
  }
  const given = (unitsAttr ?? '').split(/[,\s]+/).map((u) => u.trim().toLowerCase()).filter(Boolean);
  const defaults = type === 'spherical' ? ['degree', 'degree', 'metre'] : ['metre', 'metre', 'metre'];
  // One unit for all three components ("metre") is common for cartesian data.
  const units = given.length === 0 ? defaults : given.length === 1 && type === 'cartesian' ? [given[0], given[0], given[0]] : given;
  if (units.length !== 3) throw new HrtfError(`${variable}: Units "${unitsAttr}" should name three units`);
  const table = (i) => (type === 'spherical' && i < 2 ? ANGLE_UNITS : LENGTH_UNITS);
  const scale = /** @type {[number, number, number]} */ (units.map((u, i) => {
    const f = table(i)[u];
    if (f === undefined) {
      throw new HrtfError(`${variable}: unit "${u}" is not understood for ${type === 'spherical' && i < 2 ? 'an angle' : 'a length'} (Units "${unitsAttr}")`);
    }
    return f;
  }));
  return { type, scale };
}

/**
 * Converts rows of three stored components into Cartesian metres (x front, y left, z up).
 * @param {Float64Array} data  rows of 3
 * @param {CoordinateSystem} cs
 * @returns {Float64Array}  rows of 3
 */
export function toCartesian(data, cs) {
  const out = new Float64Array(data.length);
  const [s0, s1, s2] = cs.scale;
  for (let i = 0; i + 2 < data.length; i += 3) {
    const a = data[i] * s0;
    const b = data[i + 1] * s1;
    const c = data[i + 2] * s2;
    if (cs.type === 'cartesian') {
      out[i] = a; out[i + 1] = b; out[i + 2] = c;
    } else {
      const ce = Math.cos(b);
      out[i] = c * ce * Math.cos(a);
      out[i + 1] = c * ce * Math.sin(a);
      out[i + 2] = c * Math.sin(b);
    }
  }
  return out;
}
