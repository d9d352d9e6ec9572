// The room object: the box the listener walks in and where the walk starts.

import { SCENE_DEFAULTS } from './defaults.js';
import { SCENE_LIMITS } from './limits.js';
import { memberPath } from './json-path.js';
import { readNumber, warnUnknownFields } from './fields.js';
import { readPoint } from './point.js';
import { outsideRoom } from './inside-room.js';

export const ROOM_FIELDS = Object.freeze(['type', 'width', 'length', 'height', 'listenerStart', 'listenerYaw']);

/**
 * @param {import('./report.js').Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @returns {import('./types.js').Room|undefined}
 */
export function readRoom(report, obj, path) {
  const before = report.errorCount();
  /** @param {string} key @param {string} axis */
  const dimension = (key, axis) => {
    const value = readNumber(report, obj, key, path, { required: true, greaterThan: 0, what: `room extent along ${axis}, m` });
    if (value !== undefined && value > SCENE_LIMITS.maxRoomSize) {
      report.warning(memberPath(path, key), `a room ${value} m ${key === 'height' ? 'high' : key === 'width' ? 'wide' : 'long'} ` +
        `is over ${SCENE_LIMITS.maxRoomSize} m: lengths are in metres (were millimetres meant?)`);
    }
    return value;
  };
  const width = dimension('width', 'x');
  const length = dimension('length', 'y');
  const height = dimension('height', 'z');
  const listenerStart = readPoint(report, obj, 'listenerStart', path);
  const listenerYaw = readNumber(report, obj, 'listenerYaw', path, { fallback: SCENE_DEFAULTS.room.listenerYaw });
  warnUnknownFields(report, obj, path, ROOM_FIELDS, 'the room', { listenerstart: 'listenerStart', depth: 'length' });
  if (report.errorCount() > before) return undefined;

  const room = { width, length, height, listenerStart, listenerYaw };
  const outside = outsideRoom(room, listenerStart);
  if (outside) {
    report.warning(memberPath(path, 'listenerStart'), `the listener starts outside the room: ${outside}`);
  }
  return room;
}
