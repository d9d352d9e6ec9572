// Readers for single fields of a scene object. Each one reports what is wrong with the value it
// was asked for and returns the normalised value, the default when the field is absent, or
// undefined when the value is unusable (then an error has been reported and no Scene is built).

import { describeValue } from './describe-value.js';
import { memberPath } from './json-path.js';
import { closestName } from './suggest.js';

/** @typedef {import('./report.js').Report} Report */

/**
 * @param {object} obj
 * @param {string} key
 * @returns {boolean}
 */
export function hasField(obj, key) {
  return Object.prototype.hasOwnProperty.call(obj, key);
}

/**
 * @param {unknown} value
 * @returns {value is Record<string, unknown>}
 */
export function isPlainObject(value) {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/**
 * Why a non-number was written: the quotes or units people add to numbers deserve a specific hint.
 * @param {unknown} value
 */
function numberHint(value) {
  if (typeof value !== 'string') return '';
  if (/^\s*-?[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?\s*$/.test(value)) return ' (a string: remove the quotes)';
  if (/^\s*-?[0-9.]+\s*[A-Za-z°%]+\s*$/.test(value)) return ' (numbers are written without quotes or units)';
  return '';
}

/**
 * @typedef {object} NumberSpec
 * @property {boolean} [required]
 * @property {number} [fallback]      used when the field is absent (ignored when required)
 * @property {number} [greaterThan]
 * @property {number} [atLeast]
 * @property {number} [atMost]
 * @property {string} [what]          noun for the missing-field message, e.g. 'room width'
 */

/**
 * @param {NumberSpec} spec
 * @returns {string} e.g. `a number > 0`, `a number in [0, 1]`
 */
function expectation(spec) {
  if (spec.atLeast !== undefined && spec.atMost !== undefined) return `a number in [${spec.atLeast}, ${spec.atMost}]`;
  if (spec.greaterThan !== undefined) return `a number > ${spec.greaterThan}`;
  if (spec.atLeast !== undefined) return `a number >= ${spec.atLeast}`;
  if (spec.atMost !== undefined) return `a number <= ${spec.atMost}`;
  return 'a finite number';
}

/**
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} key
 * @param {string} objPath
 * @param {NumberSpec} spec
 * @returns {number|undefined}
 */
export function readNumber(report, obj, key, objPath, spec) {
  const path = memberPath(objPath, key);
  if (!hasField(obj, key)) {
    if (spec.required) {
      report.error(path, `missing required field "${key}"${spec.what ? ` (${spec.what})` : ''}: expected ${expectation(spec)}`);
      return undefined;
    }
    return spec.fallback;
  }
  const value = obj[key];
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    const useDefault = !spec.required && value === null ? ` (leave the field out to use the default ${spec.fallback})` : '';
    report.error(path, `expected a finite number, got ${describeValue(value)}${numberHint(value)}${useDefault}`);
    return undefined;
  }
  const tooLow = (spec.greaterThan !== undefined && !(value > spec.greaterThan)) ||
    (spec.atLeast !== undefined && value < spec.atLeast);
  const tooHigh = spec.atMost !== undefined && value > spec.atMost;
  if (tooLow || tooHigh) {
    report.error(path, `expected ${expectation(spec)}, got ${describeValue(value)}`);
    return undefined;
  }
  // -0 would print as 0 but behave differently under division and atan2; it means 0.
  return value === 0 ? 0 : value;
}

/**
 * `NFC` is written 0/1 in the paper's figure; true/false mean the same.
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} key
 * @param {string} objPath
 * @param {boolean} fallback
 * @returns {boolean|undefined}
 */
export function readSwitch(report, obj, key, objPath, fallback) {
  if (!hasField(obj, key)) return fallback;
  const value = obj[key];
  if (value === true || value === 1) return true;
  if (value === false || value === 0) return false;
  report.error(memberPath(objPath, key), `expected 0, 1, true or false, got ${describeValue(value)}`);
  return undefined;
}

/**
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} key
 * @param {string} objPath
 * @param {{required?:boolean, nonEmpty?:boolean, fallback?:string, what?:string}} spec
 * @returns {string|undefined}
 */
export function readString(report, obj, key, objPath, spec) {
  const path = memberPath(objPath, key);
  const expected = spec.nonEmpty ? 'a non-empty string' : 'a string';
  const about = spec.what ? ` (${spec.what})` : '';
  if (!hasField(obj, key)) {
    if (spec.required) report.error(path, `missing required field "${key}": expected ${expected}${about}`);
    return spec.required ? undefined : spec.fallback;
  }
  const value = obj[key];
  if (typeof value !== 'string' || (spec.nonEmpty && value.trim() === '')) {
    report.error(path, `expected ${expected}${about}, got ${describeValue(value)}`);
    return undefined;
  }
  return value;
}

/**
 * An object-valued field; absent gives `null` (the caller fills defaults), unusable gives undefined.
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} key
 * @param {string} objPath
 * @param {{required?:boolean, shape:string, missingHint?:string}} spec  shape is shown in messages,
 *   e.g. '{"x": …, "y": …}'; missingHint is added when the field is absent
 * @returns {Record<string, unknown>|null|undefined}
 */
export function readObject(report, obj, key, objPath, spec) {
  const path = memberPath(objPath, key);
  if (!hasField(obj, key)) {
    if (spec.required) {
      report.error(path, `missing required field "${key}": expected an object ${spec.shape}${spec.missingHint ?? ''}`);
    }
    return spec.required ? undefined : null;
  }
  const value = obj[key];
  if (!isPlainObject(value)) {
    report.error(path, `expected an object ${spec.shape}, got ${describeValue(value)}`);
    return undefined;
  }
  return value;
}

/**
 * Warn about every member `known` does not list; a misspelt optional field would otherwise be
 * silently replaced by its default.
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} objPath
 * @param {readonly string[]} known
 * @param {string} what              e.g. 'a mono object'
 * @param {Record<string, string>} [aliases]  wrong names people use -> the field meant
 */
export function warnUnknownFields(report, obj, objPath, known, what, aliases = {}) {
  for (const key of Object.keys(obj)) {
    if (known.includes(key)) continue;
    const meant = hasField(aliases, key) ? aliases[key] : closestName(key, known);
    const hint = meant ? ` did you mean "${meant}"?` : '';
    report.warningAtKey(memberPath(objPath, key),
      `unknown field "${key}" ignored;${hint} known fields of ${what}: ${known.join(', ')}`);
  }
}
