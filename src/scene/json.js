// A strict JSON reader written for people who edit scene files by hand.
// JSON.parse says "Unexpected token" at a character offset and silently keeps the last of two
// duplicate keys (the paper's Fig. 2 has `"center"` twice). This reader accepts exactly RFC 8259
// JSON, but it (a) explains syntax errors in a sentence with a 1-based line and column, (b) reports
// duplicate keys where they are, (c) remembers where every value and key starts, by JSON path, so the
// validator can point at a bad value, and (d) recovers from the mistakes whose intent is obvious
// (a key wrapped onto the next line, a trailing comma, a comment, a duplicate key, a bad escape,
// a stray non-breaking space) so one run lists them all. Anything it recovers from is still an error:
// another program would reject the file.

import { elementPath, memberPath } from './json-path.js';
import { createPositionLookup } from './text-position.js';
import { describeCharacter } from './describe-character.js';

/** Deeper nesting than any scene needs; the limit keeps hostile input from exhausting the stack. */
export const MAX_JSON_DEPTH = 256;

const STRICT_NUMBER = /^-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?$/;
const NUMBER_TOKEN = /[-+0-9.eE]+/y;
const WORD = /[A-Za-z_$][A-Za-z0-9_$]*/y;
const ODD_SPACE = /[\u00a0\u1680\u2000-\u200b\u2028\u2029\u202f\u205f\u3000\ufeff]/;
const ESCAPES = Object.freeze({ '"': '"', '\\': '\\', '/': '/', b: '\b', f: '\f', n: '\n', r: '\r', t: '\t' });

/** Thrown inside the reader only, at an error it cannot step over; never leaves parseJson. */
class Unrecoverable extends Error {}

/**
 * @typedef {object} JsonParseResult
 * @property {unknown} value      the document, or undefined when the text could not be read to the end
 * @property {boolean} complete   the reader reached the end (possibly after recoverable errors)
 * @property {import('./types.js').Problem[]} problems  syntax problems, all errors, in text order
 * @property {(path:string) => ({line:number, column:number}|undefined)} locate     where the value at `path` starts
 * @property {(path:string) => ({line:number, column:number}|undefined)} locateKey  where the key of the member at `path` starts
 */

/**
 * Read JSON text. Never throws: every problem is returned.
 * @param {string} text
 * @returns {JsonParseResult}
 */
export function parseJson(text) {
  if (typeof text !== 'string') {
    const got = text === null ? 'null' : typeof text;
    return {
      value: undefined,
      complete: false,
      problems: [{ path: '', severity: 'error', message: `expected the text of a JSON file (a string), got ${got}` }],
      locate: () => undefined,
      locateKey: () => undefined,
    };
  }

  const s = text;
  const positionOf = createPositionLookup(s);
  /** @type {import('./types.js').Problem[]} */
  const problems = [];
  /** @type {Map<string, number>} */
  const valueAt = new Map();
  /** @type {Map<string, number>} */
  const keyAt = new Map();
  // A byte-order mark is what some Windows editors write; it carries no meaning.
  let i = s.charCodeAt(0) === 0xfeff ? 1 : 0;

  /** @param {number} offset @param {string} path @param {string} message */
  function recoverable(offset, path, message) {
    const { line, column } = positionOf(offset);
    problems.push({ path, message, severity: 'error', line, column });
  }

  /** @param {number} offset @param {string} path @param {string} message @returns {never} */
  function fatal(offset, path, message) {
    recoverable(offset, path, message);
    throw new Unrecoverable(message);
  }

  /** @param {number} offset */
  function where(offset) {
    const { line, column } = positionOf(offset);
    return `line ${line}, column ${column}`;
  }

  const here = () => describeCharacter(s, i);

  /** @param {string} path */
  function skipSpace(path) {
    for (;;) {
      const c = s[i];
      if (c === ' ' || c === '\t' || c === '\n' || c === '\r') {
        i++;
      } else if (c === '/' && (s[i + 1] === '/' || s[i + 1] === '*')) {
        skipComment(path);
      } else if (c !== undefined && ODD_SPACE.test(c)) {
        recoverable(i, path, `${describeCharacter(s, i)} between values: JSON allows only spaces, tabs and ` +
          'line breaks there (text pasted from a PDF or a word processor often brings these)');
        while (i < s.length && ODD_SPACE.test(s[i])) i++;
      } else {
        return;
      }
    }
  }

  /** @param {string} path */
  function skipComment(path) {
    const start = i;
    recoverable(start, path, 'a comment: JSON has no comments (remove it, or put notes in a "name" field)');
    if (s[i + 1] === '/') {
      while (i < s.length && s[i] !== '\n' && s[i] !== '\r') i++;
      return;
    }
    const end = s.indexOf('*/', i + 2);
    if (end < 0) fatal(start, path, 'the file ends inside the comment that starts here (no closing */)');
    i = end + 2;
  }

  /**
   * @param {string} path
   * @param {boolean} isKey
   * @returns {string}
   */
  function parseString(path, isKey) {
    const open = i;
    const what = isKey ? 'key' : 'string';
    i++;
    let out = '';
    let chunk = i;
    let reportedBreak = false;
    for (;;) {
      if (i >= s.length) {
        fatal(open, path, `the file ends inside the ${what} that starts here: its closing " is missing`);
      }
      const c = s.charCodeAt(i);
      if (c === 34) {
        out += s.slice(chunk, i);
        i++;
        return out;
      }
      if (c === 92) {
        out += s.slice(chunk, i);
        out += readEscape(path, isKey);
        chunk = i;
      } else if (c === 10 || c === 13) {
        out += s.slice(chunk, i);
        if (!reportedBreak) {
          recoverable(i, path, 'a line break inside a string (strings must be on one line; did a key wrap?)');
          reportedBreak = true;
        }
        // Reading on past the break and the next line's indentation turns a wrapped key back into
        // the key that was meant, so the rest of the file can still be checked.
        i += c === 13 && s.charCodeAt(i + 1) === 10 ? 2 : 1;
        while (s[i] === ' ' || s[i] === '\t') i++;
        chunk = i;
      } else if (c < 0x20) {
        recoverable(i, path, `${describeCharacter(s, i)} inside a ${what}: control characters must be ` +
          `escaped (${c === 9 ? 'write \\t' : 'write \\u' + c.toString(16).padStart(4, '0')})`);
        i++;
      } else {
        i++;
      }
    }
  }

  /**
   * @param {string} path
   * @param {boolean} isKey
   * @returns {string} the character(s) the escape stands for
   */
  function readEscape(path, isKey) {
    const e = s[i + 1];
    if (e === undefined) {
      i++;
      return '';
    }
    if (Object.prototype.hasOwnProperty.call(ESCAPES, e)) {
      i += 2;
      return ESCAPES[e];
    }
    if (e === 'u') {
      const hex = s.slice(i + 2, i + 6);
      if (/^[0-9a-fA-F]{4}$/.test(hex)) {
        i += 6;
        return String.fromCharCode(parseInt(hex, 16));
      }
      recoverable(i, path, '\\u must be followed by four hexadecimal digits, as in \\u00e9');
      i += 2;
      return '\\u';
    }
    const hint = !isKey && /[A-Za-z0-9]/.test(e) ? '; in file paths use forward slashes (sounds/a.wav)' : '';
    recoverable(i, path, `"\\${e}" is not a JSON escape (valid: \\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)${hint}`);
    i += 2;
    return '\\' + e;
  }

  /** @param {string} path @returns {number} */
  function parseNumber(path) {
    const start = i;
    NUMBER_TOKEN.lastIndex = i;
    const token = NUMBER_TOKEN.exec(s)?.[0] ?? '';
    if (token === '-' && /[A-Za-z]/.test(s[i + 1] ?? '')) {
      i++;
      const word = readWord();
      fatal(start, path, `-${word} is not a JSON number: numbers must be finite and written in digits`);
    }
    if (!STRICT_NUMBER.test(token)) fatal(start, path, explainBadNumber(token));
    i += token.length;
    if (/[A-Za-z_%°"']/.test(s[i] ?? '')) {
      const unit = /[A-Za-z_]/.test(s[i]) ? readWord() : s[i];
      fatal(start, path, `the number ${token} is followed by "${unit}": JSON numbers carry no units ` +
        '(metres, degrees and linear gains are implied)');
    }
    return Number(token);
  }

  function readWord() {
    WORD.lastIndex = i;
    const word = WORD.exec(s)?.[0] ?? '';
    i += word.length;
    return word;
  }

  /** @param {string} path */
  function parseWord(path) {
    const start = i;
    const word = readWord();
    if (word === 'true') return true;
    if (word === 'false') return false;
    if (word === 'null') return null;
    const lower = word.toLowerCase();
    let message;
    if (word === 'NaN' || word === 'Infinity') {
      message = `${word} is not a JSON number: numbers must be finite and written in digits`;
    } else if (lower === 'true' || lower === 'false' || lower === 'null') {
      message = `${word} is not JSON: write ${lower} in lower case`;
    } else if (word === 'None' || word === 'undefined' || word === 'nil') {
      message = `${word} is not JSON: leave the field out to use its default`;
    } else {
      message = `unexpected word ${word}: text values need double quotes ("${word}")`;
    }
    fatal(start, path, message);
  }

  /**
   * @param {string} path
   * @param {number} depth
   * @returns {unknown}
   */
  function parseValue(path, depth) {
    skipSpace(path);
    valueAt.set(path, i);
    const c = s[i];
    if (c === '{') return parseObject(path, depth);
    if (c === '[') return parseArray(path, depth);
    if (c === '"') return parseString(path, false);
    if (c !== undefined && /[-+0-9.]/.test(c)) return parseNumber(path);
    if (c !== undefined && /[A-Za-z_$]/.test(c)) return parseWord(path);
    if (c === undefined) fatal(i, path, 'the file ends where a value was expected');
    if (c === "'") fatal(i, path, 'strings need double quotes ("), not single quotes (\')');
    if (c === '\u201c' || c === '\u201d' || c === '\u2018' || c === '\u2019') {
      fatal(i, path, `${here()}: strings need straight double quotes (") — a word processor replaced them`);
    }
    fatal(i, path, `expected a value (an object, array, string, number, true, false or null), found ${here()}`);
  }

  /**
   * @param {'object'|'array'} kind
   * @param {number} open
   */
  function unclosed(kind, open) {
    const bracket = kind === 'object' ? '}' : ']';
    return `the file ends before the ${kind} opened at ${where(open)} is closed with '${bracket}'`;
  }

  /** @param {number} depth @param {string} path */
  function checkDepth(depth, path) {
    if (depth >= MAX_JSON_DEPTH) fatal(i, path, `nesting deeper than ${MAX_JSON_DEPTH} levels: this is not a scene file`);
  }

  /**
   * @param {string} path
   * @param {number} depth
   * @returns {Record<string, unknown>}
   */
  function parseObject(path, depth) {
    checkDepth(depth, path);
    const open = i;
    i++;
    /** @type {Record<string, unknown>} */
    const obj = {};
    /** @type {Map<string, number>} */
    const seen = new Map();
    let comma = -1;
    skipSpace(path);
    if (s[i] === '}') {
      i++;
      return obj;
    }
    for (;;) {
      skipSpace(path);
      const c = s[i];
      if (c === '}') {
        recoverable(comma, path, "a trailing comma before '}': JSON allows no comma after the last member");
        i++;
        return obj;
      }
      if (c === undefined) fatal(i, path, unclosed('object', open));
      if (c !== '"') {
        if (/[A-Za-z_$]/.test(c)) {
          const start = i;
          const word = readWord();
          fatal(start, path, `a key must be a string in double quotes: write "${word}"`);
        }
        if (c === "'") fatal(i, path, 'keys need double quotes ("), not single quotes (\')');
        fatal(i, path, `expected a key in double quotes, found ${here()}`);
      }
      const keyStart = i;
      const key = parseString(path, true);
      const member = memberPath(path, key);
      if (seen.has(key)) {
        recoverable(keyStart, member, `duplicate key "${key}" (first at ${where(seen.get(key))}): JSON readers ` +
          'silently keep only the last one, so remove one of them');
      } else {
        seen.set(key, keyStart);
      }
      keyAt.set(member, keyStart);
      skipSpace(member);
      if (s[i] !== ':') fatal(i, member, `expected ':' after the key "${key}", found ${here()}`);
      i++;
      const value = parseValue(member, depth + 1);
      // defineProperty, not assignment: a key "__proto__" must stay an ordinary member.
      Object.defineProperty(obj, key, { value, writable: true, enumerable: true, configurable: true });
      skipSpace(member);
      const d = s[i];
      if (d === ',') {
        comma = i;
        i++;
        continue;
      }
      if (d === '}') {
        i++;
        return obj;
      }
      if (d === undefined) fatal(i, path, unclosed('object', open));
      if (d === '"') fatal(i, member, `a comma is missing after the value of "${key}" (before the next key)`);
      if (d === ']') {
        fatal(i, member, `found ']' but the object opened at ${where(open)} is not closed yet: expected ',' or '}'`);
      }
      fatal(i, member, `expected ',' or '}' after the value of "${key}", found ${here()}`);
    }
  }

  /**
   * @param {string} path
   * @param {number} depth
   * @returns {unknown[]}
   */
  function parseArray(path, depth) {
    checkDepth(depth, path);
    const open = i;
    i++;
    /** @type {unknown[]} */
    const arr = [];
    let comma = -1;
    skipSpace(path);
    if (s[i] === ']') {
      i++;
      return arr;
    }
    for (;;) {
      skipSpace(path);
      if (s[i] === ']') {
        recoverable(comma, path, "a trailing comma before ']': JSON allows no comma after the last element");
        i++;
        return arr;
      }
      if (s[i] === undefined) fatal(i, path, unclosed('array', open));
      const element = elementPath(path, arr.length);
      arr.push(parseValue(element, depth + 1));
      skipSpace(element);
      const d = s[i];
      if (d === ',') {
        comma = i;
        i++;
        continue;
      }
      if (d === ']') {
        i++;
        return arr;
      }
      if (d === undefined) fatal(i, path, unclosed('array', open));
      if (/[{["0-9tfn-]/.test(d)) fatal(i, element, 'a comma is missing between two elements');
      if (d === '}') {
        fatal(i, element, `found '}' but the array opened at ${where(open)} is not closed yet: expected ',' or ']'`);
      }
      fatal(i, element, `expected ',' or ']' after an element, found ${here()}`);
    }
  }

  let value;
  let complete = false;
  try {
    skipSpace('');
    if (i >= s.length) {
      fatal(i, '', 'the file is empty; a scene is a JSON array: [{"type": "room", ...}, ...]');
    }
    const start = i;
    value = parseValue('', 0);
    skipSpace('');
    if (i < s.length) {
      fatal(i, '', `${here()} after the end of the JSON value that starts at ${where(start)}: a file holds ` +
        'one value (are the brackets balanced, and is every object inside the [ ]?)');
    }
    complete = true;
  } catch (err) {
    if (!(err instanceof Unrecoverable)) throw err;
    value = undefined;
  }

  /** @param {Map<string, number>} table */
  const lookupIn = (table) => (/** @type {string} */ path) => {
    const offset = table.get(path);
    return offset === undefined ? undefined : positionOf(offset);
  };

  return { value, complete, problems, locate: lookupIn(valueAt), locateKey: lookupIn(keyAt) };
}

/**
 * @param {string} token
 * @returns {string}
 */
function explainBadNumber(token) {
  if (token.startsWith('+')) return `a number cannot start with '+' (write ${token.slice(1) || '1'}, not ${token})`;
  if (/^-?\./.test(token)) return `JSON needs a digit before the decimal point (write 0.5, not .5), found ${token}`;
  if (/^-?0[0-9]/.test(token)) return `a number cannot have leading zeros, found ${token}`;
  if (/\.($|[eE])/.test(token)) return `a digit must follow the decimal point (write 1.0 or 1, not 1.), found ${token}`;
  if (/[eE][+-]?$/.test(token)) return `an exponent needs digits (as in 1e3), found ${token}`;
  if (token === '-') return "'-' must be followed by digits";
  return `${token} is not a valid JSON number`;
}
