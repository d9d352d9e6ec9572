// JSON paths in the one spelling every scene message uses: `[2].position.z`, `[0]["odd key"]`.
// Keys that are not identifiers are bracketed and quoted so a path always names one place.

const IDENTIFIER = /^[A-Za-z_$][A-Za-z0-9_$]*$/;
const LAST_SEGMENT = /(\.[A-Za-z_$][A-Za-z0-9_$]*|\[\d+\]|\["(?:[^"\\]|\\.)*"\]|^[A-Za-z_$][A-Za-z0-9_$]*)$/;

/**
 * Path of a member of the object at `parent`.
 * @param {string} parent
 * @param {string} key
 * @returns {string}
 */
export function memberPath(parent, key) {
  if (!IDENTIFIER.test(key)) return `${parent}[${JSON.stringify(key)}]`;
  return parent === '' ? key : `${parent}.${key}`;
}

/**
 * Path of an element of the array at `parent`.
 * @param {string} parent
 * @param {number} index
 * @returns {string}
 */
export function elementPath(parent, index) {
  return `${parent}[${index}]`;
}

/**
 * The enclosing path ('' has none: returns null), so a problem about a missing field can point
 * at the object that lacks it.
 * @param {string} path
 * @returns {string|null}
 */
export function parentPath(path) {
  if (path === '') return null;
  const m = LAST_SEGMENT.exec(path);
  if (!m) return '';
  return path.slice(0, path.length - m[0].length);
}
