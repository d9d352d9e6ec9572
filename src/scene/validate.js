// Checks a parsed scene value (an array of plain objects) and builds the normalised Scene, with
// every default filled in. Every problem is reported in one pass; nothing here throws.

import { createReport } from './report.js';
import { describeValue } from './describe-value.js';
import { hasField, isPlainObject } from './fields.js';
import { closestName } from './suggest.js';
import { readRoom } from './room.js';
import { readMono } from './mono.js';
import { readFourChannelArray } from './four-channel-array.js';
import { checkPlacement } from './placement.js';

export const OBJECT_TYPES = Object.freeze(['room', 'mono', 'fourChannelArray']);

/**
 * @typedef {object} ValidateOptions
 * @property {string} [baseUrl]  the scene file's URL: relative `file`s resolve against it
 * @property {import('./report.js').Locator} [locate]     from parseJson, to give problems a line and column
 * @property {import('./report.js').Locator} [locateKey]
 */

/**
 * @param {unknown} value  what JSON.parse or parseJson returned
 * @param {ValidateOptions} [options]
 * @returns {import('./types.js').ParseResult}
 */
export function validateScene(value, options = {}) {
  const report = createReport({ locate: options.locate, locateKey: options.locateKey });
  const scene = readScene(report, value, options.baseUrl);
  if (report.errorCount() > 0 || scene === null) return { ok: false, scene: null, problems: report.problems };
  return { ok: true, scene, problems: report.problems };
}

/**
 * @param {import('./report.js').Report} report
 * @param {unknown} value
 * @param {string|undefined} baseUrl
 * @returns {import('./types.js').Scene|null}
 */
function readScene(report, value, baseUrl) {
  if (!Array.isArray(value)) {
    report.error('', topLevelMessage(value));
    return null;
  }
  /** @type {import('./types.js').Room|undefined} */
  let room;
  /** @type {string|null} */
  let roomPath = null;
  /** @type {import('./types.js').SceneObject[]} */
  const objects = [];
  /** @type {{path:string, index:number}[]} */
  const objectPaths = [];
  let audioObjects = 0;

  /** @param {unknown} item @param {number} index */
  function readItem(item, index) {
    const path = `[${index}]`;
    if (!isPlainObject(item)) {
      report.error(path, `expected an object with a "type" (${OBJECT_TYPES.join(', ')}), got ${describeValue(item)}`);
      return;
    }
    if (!hasField(item, 'type')) {
      report.error(`${path}.type`, `missing required field "type": expected ${OBJECT_TYPES.map((t) => `"${t}"`).join(', ')}`);
      return;
    }
    const type = item.type;
    if (type === 'room') {
      if (roomPath !== null) {
        report.error(path, `a second room (the first is ${roomPath}): a scene has exactly one room`);
        return;
      }
      roomPath = path;
      room = readRoom(report, item, path);
    } else if (type === 'mono' || type === 'fourChannelArray') {
      audioObjects++;
      const object = type === 'mono'
        ? readMono(report, item, path, index, baseUrl)
        : readFourChannelArray(report, item, path, index, baseUrl);
      if (object) {
        objects.push(object);
        objectPaths.push({ path, index });
      }
    } else if (typeof type !== 'string') {
      report.error(`${path}.type`, `expected a string (${OBJECT_TYPES.join(', ')}), got ${describeValue(type)}`);
    } else {
      const meant = closestName(type, OBJECT_TYPES);
      report.warning(`${path}.type`, `unknown type ${describeValue(type)}: object skipped;` +
        `${meant ? ` did you mean "${meant}"?` : ''} known types: ${OBJECT_TYPES.join(', ')}`);
    }
  }

  // A plain loop, not forEach: forEach skips the holes of a sparse array built in code.
  for (let index = 0; index < value.length; index++) {
    readItem(value[index], index);
  }

  if (roomPath === null) {
    report.error('', 'the scene has no room: add {"type": "room", "width": …, "length": …, "height": …, ' +
      '"listenerStart": {"x": …, "y": …}} to the array');
  }
  if (audioObjects === 0 && value.length > 0) {
    report.warning('', 'the scene has no audio objects (type "mono" or "fourChannelArray"): it is silent');
  }
  if (room) checkPlacement(report, room, objects, objectPaths.map((o) => o.path));
  warnDuplicateNames(report, value, objects, objectPaths);
  if (!room) return null;
  return { room, objects };
}

/**
 * @param {import('./report.js').Report} report
 * @param {unknown[]} value
 * @param {import('./types.js').SceneObject[]} objects
 * @param {{path:string, index:number}[]} where
 */
function warnDuplicateNames(report, value, objects, where) {
  /** @type {Map<string, string>} */
  const firstPath = new Map();
  objects.forEach((object, i) => {
    const written = /** @type {Record<string, unknown>} */ (value[where[i].index]);
    if (!hasField(written, 'name')) return;
    const earlier = firstPath.get(object.name);
    if (earlier !== undefined) {
      report.warning(`${where[i].path}.name`, `name ${describeValue(object.name)} is also used by ${earlier}: ` +
        'the two cannot be told apart in the user interface');
    } else {
      firstPath.set(object.name, where[i].path);
    }
  });
}

/**
 * @param {unknown} value
 * @returns {string}
 */
function topLevelMessage(value) {
  if (isPlainObject(value)) {
    const keys = Object.keys(value);
    if (keys.length > 0 && keys.every((k) => /^[0-9]+$/.test(k))) {
      return 'the top level must be an array [ … ], got an object with numeric keys ("0", "1", …): ' +
        'such objects are not accepted as lists; write the objects inside [ ] instead';
    }
    if (hasField(value, 'type')) {
      return 'the top level must be an array [ … ], got a single object: put the room and the audio objects ' +
        'in one list, [{"type": "room", …}, {"type": "mono", …}]';
    }
  }
  return `the top level must be an array of objects, [{"type": "room", …}, …], got ${describeValue(value)}`;
}
