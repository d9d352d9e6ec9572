// Collects validation problems and pins each to a line and column when the text is known. A field
// that is missing has no place of its own, so it is pinned to the object that lacks it.

import { parentPath } from './json-path.js';

/**
 * @typedef {(path:string) => ({line:number, column:number}|undefined)} Locator
 */

/**
 * @typedef {object} Report
 * @property {(path:string, message:string) => void} error
 * @property {(path:string, message:string) => void} warning
 * @property {(path:string, message:string) => void} warningAtKey  pinned to the key, not its value
 * @property {() => number} errorCount
 * @property {import('./types.js').Problem[]} problems
 */

/**
 * @param {{locate?: Locator, locateKey?: Locator}} [locators]
 * @returns {Report}
 */
export function createReport(locators = {}) {
  const { locate, locateKey } = locators;
  /** @type {import('./types.js').Problem[]} */
  const problems = [];
  let errors = 0;

  /** @param {string} path @param {boolean} atKey */
  function positionOf(path, atKey) {
    if (atKey && locateKey) {
      const at = locateKey(path);
      if (at) return at;
    }
    if (!locate) return undefined;
    for (let p = path; p !== null; p = parentPath(p)) {
      const at = locate(p);
      if (at) return at;
    }
    return undefined;
  }

  /**
   * @param {'error'|'warning'} severity
   * @param {string} path
   * @param {string} message
   * @param {boolean} atKey
   */
  function add(severity, path, message, atKey) {
    /** @type {import('./types.js').Problem} */
    const problem = { path, message, severity };
    const at = positionOf(path, atKey);
    if (at) {
      problem.line = at.line;
      problem.column = at.column;
    }
    if (severity === 'error') errors++;
    problems.push(problem);
  }

  return {
    error: (path, message) => add('error', path, message, false),
    warning: (path, message) => add('warning', path, message, false),
    warningAtKey: (path, message) => add('warning', path, message, true),
    errorCount: () => errors,
    problems,
  };
}
