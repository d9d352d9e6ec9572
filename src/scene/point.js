// Positions in the file: {x, y} with an optional z. A missing z means ear height, because the
// paper's scenes are drawn on a floor plan and sound sources are mostly heard at head height.

import { SCENE_DEFAULTS } from './defaults.js';
import { memberPath } from './json-path.js';
import { readNumber, readObject, warnUnknownFields } from './fields.js';

const POINT_FIELDS = Object.freeze(['x', 'y', 'z']);

/**
 * @param {import('./report.js').Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} key
 * @param {string} objPath
 * @param {string} [missingHint]  appended when the field is absent, e.g. a pointer to the right name
 * @returns {import('./types.js').Vec3|undefined}
 */
export function readPoint(report, obj, key, objPath, missingHint = '') {
  const shape = '{"x": …, "y": …, "z": …} (z optional)';
  const before = report.errorCount();
  const found = readObject(report, obj, key, objPath, { required: true, shape, missingHint });
  if (!found) return undefined;
  const path = memberPath(objPath, key);
  const x = readNumber(report, found, 'x', path, { required: true });
  const y = readNumber(report, found, 'y', path, { required: true });
  const z = readNumber(report, found, 'z', path, { fallback: SCENE_DEFAULTS.earHeight });
  warnUnknownFields(report, found, path, POINT_FIELDS, 'a position');
  if (report.errorCount() > before) return undefined;
  return { x, y, z };
}
