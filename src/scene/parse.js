// Scene text -> normalised Scene: JSON syntax first, then validation, with all problems of both
// in one list in the order they appear in the file.

import { parseJson } from './json.js';
import { validateScene } from './validate.js';

/**
 * @typedef {object} SceneTextResult
 * @property {import('./types.js').ParseResult} result
 * @property {import('./report.js').Locator} locate     where the value at a JSON path starts
 * @property {import('./report.js').Locator} locateKey
 */

/**
 * Like parseScene, and also returns the location lookups so a caller (the CLI) can pin problems
 * it finds itself, such as a missing audio file.
 * @param {string} text
 * @param {{baseUrl?: string}} [options]
 * @returns {SceneTextResult}
 */
export function parseSceneText(text, options = {}) {
  const json = parseJson(text);
  /** @type {import('./types.js').Problem[]} */
  let problems = [...json.problems];
  /** @type {import('./types.js').Scene|null} */
  let scene = null;
  // After a recoverable syntax error the value is what was evidently meant, so checking it too
  // lists the remaining mistakes in the same run.
  if (json.complete) {
    const checked = validateScene(json.value, { baseUrl: options.baseUrl, locate: json.locate, locateKey: json.locateKey });
    problems = problems.concat(checked.problems);
    scene = checked.scene;
  }
  problems = sortByPosition(problems);
  const failed = scene === null || problems.some((p) => p.severity === 'error');
  const result = failed ? { ok: false, scene: null, problems } : { ok: true, scene, problems };
  return { result: /** @type {import('./types.js').ParseResult} */ (result), locate: json.locate, locateKey: json.locateKey };
}

/**
 * Parse and validate the text of a scene file. Never throws.
 * @param {string} text
 * @param {{baseUrl?: string}} [options]
 * @returns {import('./types.js').ParseResult}
 */
export function parseScene(text, options = {}) {
  return parseSceneText(text, options).result;
}

/**
 * Stable: problems at the same place keep the order they were found in.
 * @param {import('./types.js').Problem[]} problems
 */
function sortByPosition(problems) {
  const key = (/** @type {import('./types.js').Problem} */ p) => (p.line ?? 0) * 1e7 + (p.column ?? 0);
  return problems.map((p, i) => ({ p, i })).sort((a, b) => key(a.p) - key(b.p) || a.i - b.i).map((e) => e.p);
}
