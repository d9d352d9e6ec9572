// Fields mono objects and four-channel arrays share: name, gain, NFC, directivity, distance law
// and the audio file.

import { SCENE_LIMITS } from './limits.js';
import { memberPath } from './json-path.js';
import { readNumber, readObject, readString, readSwitch, warnUnknownFields } from './fields.js';

/** @typedef {import('./report.js').Report} Report */

/**
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @param {{type:string, index:number}} where
 * @returns {string|undefined}
 */
export function readName(report, obj, path, where) {
  const fallback = `${where.type} ${where.index}`;
  const name = readString(report, obj, 'name', path, { fallback });
  // A blank name would leave the object unnamed on the canvas and in messages.
  return typeof name === 'string' && name.trim() === '' ? fallback : name;
}

/**
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @param {number} fallback
 */
export function readGain(report, obj, path, fallback) {
  const gain = readNumber(report, obj, 'gain', path, { fallback, atLeast: 0 });
  if (gain !== undefined && gain > SCENE_LIMITS.maxGain) {
    const dB = (20 * Math.log10(gain)).toFixed(1);
    report.warning(memberPath(path, 'gain'), `gain ${gain} is +${dB} dB: gains are linear factors (1 = unchanged), not dB`);
  }
  return gain;
}

/**
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @param {boolean} fallback
 */
export function readNfc(report, obj, path, fallback) {
  return readSwitch(report, obj, 'NFC', path, fallback);
}

/**
 * γ of eq. (5): 1 omni, 0.5 cardioid, 0 figure of eight.
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @param {number} fallback
 */
export function readDirectivity(report, obj, path, fallback) {
  return readNumber(report, obj, 'directivity', path, { fallback, atLeast: 0, atMost: 1 });
}

const DIST_GAIN_FIELDS = Object.freeze(['a', 'g0']);

/**
 * Eq. (6). Either member may be left out and takes the object type's default.
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @param {{a:number, g0:number}} fallback
 * @returns {{a:number, g0:number}|undefined}
 */
export function readDistGain(report, obj, path, fallback) {
  const found = readObject(report, obj, 'distGain', path, { shape: '{"a": …, "g0": …}' });
  if (found === null) return { a: fallback.a, g0: fallback.g0 };
  if (found === undefined) return undefined;
  const at = memberPath(path, 'distGain');
  const a = readNumber(report, found, 'a', at, { fallback: fallback.a, greaterThan: 0 });
  const g0 = readNumber(report, found, 'g0', at, { fallback: fallback.g0, atLeast: 0 });
  warnUnknownFields(report, found, at, DIST_GAIN_FIELDS, 'distGain', { alpha: 'a', g: 'g0' });
  if (a !== undefined && a > SCENE_LIMITS.maxDistanceExponent) {
    report.warning(memberPath(at, 'a'), `distance exponent a = ${a} is steep: the level falls by ` +
      `${(20 * a * Math.log10(2)).toFixed(1)} dB per doubling of distance (a = 1 is the inverse distance law)`);
  }
  if (g0 !== undefined && g0 > SCENE_LIMITS.maxNearGain) {
    report.warning(memberPath(at, 'g0'), `g0 = ${g0} > 1 makes the source louder close up than at 1 m`);
  }
  if (a === undefined || g0 === undefined) return undefined;
  return { a, g0 };
}

/**
 * @param {Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @param {string|undefined} baseUrl
 * @returns {{file:string, url:string}|undefined}
 */
export function readFile(report, obj, path, baseUrl) {
  const file = readString(report, obj, 'file', path, { required: true, nonEmpty: true, what: "the audio file's path or URL" });
  if (file === undefined) return undefined;
  if (baseUrl === undefined || baseUrl === null || baseUrl === '') return { file, url: file };
  try {
    return { file, url: new URL(file, baseUrl).href };
  } catch {
    report.error(memberPath(path, 'file'), `cannot resolve ${JSON.stringify(file)} against the base URL ${JSON.stringify(String(baseUrl))}`);
    return undefined;
  }
}
