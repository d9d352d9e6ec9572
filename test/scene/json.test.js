import { describe, it, expect } from 'vitest';
import { parseJson, MAX_JSON_DEPTH } from '../../src/scene/json.js';

/** 1-based line and column of the first occurrence of `needle`, counted by hand from the text. */
function positionOfText(text, needle, occurrence = 0) {
  let at = -1;
  for (let k = 0; k <= occurrence; k++) at = text.indexOf(needle, at + 1);
  const before = text.slice(0, at).split('\n');
  return { line: before.length, column: before[before.length - 1].length + 1 };
}

describe('parseJson on valid JSON', () => {
  const documents = [
    '[]', '{}', '0', '-0.5e-3', '"a\\"b\\\\c\\/\\b\\f\\n\\r\\t\\u00e9"', 'true', 'null',
    '[{"a": [1, 2, {"b": null}], "c": "ü"}, 1e308, -12.5E+2]',
    ' \n\t[ 1 ,\r\n 2 ]\n',
  ];
  for (const text of documents) {
    it(`reads ${JSON.stringify(text)} as JSON.parse does, without problems`, () => {
      const r = parseJson(text);
      expect(r.problems).toEqual([]);
      expect(r.complete).toBe(true);
      expect(r.value).toEqual(JSON.parse(text));
    });
  }

  it('keeps "__proto__" as an ordinary member, as JSON.parse does', () => {
    const r = parseJson('{"__proto__": {"polluted": 1}}');
    expect(Object.keys(r.value)).toEqual(['__proto__']);
    expect(/** @type {any} */ ({}).polluted).toBeUndefined();
    expect(Object.getPrototypeOf(r.value)).toBe(Object.prototype);
  });

  it('skips a byte-order mark silently', () => {
    const r = parseJson('\ufeff[1]');
    expect(r.problems).toEqual([]);
    expect(r.value).toEqual([1]);
  });
});

describe('parseJson records where values and keys are', () => {
  const text = '[\n  {"type": "room",\n   "size": {"x": 10,  "y": [5, 6]}}\n]';
  it('locates values by path', () => {
    const r = parseJson(text);
    expect(r.locate('')).toEqual({ line: 1, column: 1 });
    expect(r.locate('[0]')).toEqual(positionOfText(text, '{"type"'));
    expect(r.locate('[0].type')).toEqual(positionOfText(text, '"room"'));
    expect(r.locate('[0].size.x')).toEqual(positionOfText(text, '10'));
    expect(r.locate('[0].size.y[1]')).toEqual(positionOfText(text, '6'));
    expect(r.locate('[0].nothing')).toBeUndefined();
  });
  it('locates keys by path', () => {
    const r = parseJson(text);
    expect(r.locateKey('[0].size')).toEqual(positionOfText(text, '"size"'));
  });
  it('brackets and quotes keys that are not identifiers', () => {
    const odd = '{"odd key": {"1x": 2}}';
    const r = parseJson(odd);
    expect(r.locate('["odd key"]["1x"]')).toEqual(positionOfText(odd, '2}'));
  });
  it('counts CRLF and lone CR as one line break each', () => {
    const r = parseJson('[\r\n1,\r2]');
    expect(r.locate('[0]')).toEqual({ line: 2, column: 1 });
    expect(r.locate('[1]')).toEqual({ line: 3, column: 1 });
  });
  it('counts an emoji as one column', () => {
    const r = parseJson('["🎻", 7]');
    // [ " 🎻 " , space 7  -> 7 is the 7th character
    expect(r.locate('[1]')).toEqual({ line: 1, column: 7 });
  });
});

describe('parseJson reports syntax errors with line, column and a sentence', () => {
  /** @param {string} text */
  const only = (text) => {
    const r = parseJson(text);
    expect(r.problems.length).toBe(1);
    expect(r.problems[0].severity).toBe('error');
    return r.problems[0];
  };

  it('a line break inside a key, and reads on as if the key were on one line', () => {
    const text = '{"speaker2": 2, "\n    speaker3": 3}';
    const r = parseJson(text);
    expect(r.problems).toHaveLength(1);
    expect(r.problems[0]).toMatchObject({ line: 1, column: 18 });
    expect(r.problems[0].message).toBe('a line break inside a string (strings must be on one line; did a key wrap?)');
    expect(r.value).toEqual({ speaker2: 2, speaker3: 3 });
  });

  it('a duplicate key, naming both places, keeping the last value as JSON.parse does', () => {
    const text = '{\n "center": 1,\n "center": 2\n}';
    const r = parseJson(text);
    expect(r.problems).toHaveLength(1);
    expect(r.problems[0]).toMatchObject({ path: 'center', line: 3, column: 2, severity: 'error' });
    expect(r.problems[0].message).toContain('duplicate key "center"');
    expect(r.problems[0].message).toContain('line 2, column 2');
    expect(r.value).toEqual(JSON.parse(text));
  });

  it('a missing comma between members', () => {
    const p = only('{"a": 1\n "b": 2}');
    expect(p).toMatchObject({ line: 2, column: 2, path: 'a' });
    expect(p.message).toContain('comma is missing');
  });

  it('a trailing comma, recovered', () => {
    const r = parseJson('[1, 2, ]');
    expect(r.problems).toHaveLength(1);
    expect(r.problems[0]).toMatchObject({ line: 1, column: 6 });
    expect(r.problems[0].message).toContain('trailing comma');
    expect(r.value).toEqual([1, 2]);
  });

  it('a unit after a number', () => {
    const p = only('{"z": 1m}');
    expect(p).toMatchObject({ line: 1, column: 7, path: 'z' });
    expect(p.message).toContain('no units');
  });

  it('unquoted keys, single quotes, typographic quotes, NaN, Python literals', () => {
    expect(only('{x: 1}').message).toContain('write "x"');
    expect(only("['a']").message).toContain('double quotes');
    expect(only('[“a”]').message).toContain('typographic quote');
    expect(only('[NaN]').message).toContain('finite');
    expect(only('[-Infinity]').message).toContain('finite');
    expect(only('[True]').message).toContain('write true in lower case');
    expect(only('[None]').message).toContain('leave the field out');
  });

  it('malformed numbers each get their reason', () => {
    expect(only('[+1]').message).toContain("cannot start with '+'");
    expect(only('[.5]').message).toContain('0.5');
    expect(only('[007]').message).toContain('leading zeros');
    expect(only('[1.]').message).toContain('decimal point');
    expect(only('[1e]').message).toContain('exponent');
  });

  it('an unclosed bracket names where it was opened', () => {
    const p = only('[\n  {"a": 1}\n');
    expect(p.message).toContain('array opened at line 1, column 1');
    expect(only('[{"a": 1]').message).toContain('object opened at line 1, column 2');
  });

  it('an unterminated string names where it starts', () => {
    const r = parseJson('["abc');
    expect(r.complete).toBe(false);
    expect(r.problems.at(-1)).toMatchObject({ line: 1, column: 2 });
    expect(r.problems.at(-1).message).toContain('closing " is missing');
  });

  it('text after the value, an empty file, comments, odd spaces, bad escapes, raw tabs', () => {
    expect(only('[1]]').message).toContain('after the end');
    expect(only('   ').message).toContain('empty');
    expect(only('[1, // note\n 2]').message).toContain('comment');
    expect(only('[1,\u00a02]').message).toContain('non-breaking space (U+00A0)');
    expect(only('["sounds\\oktava.ogg"]').message).toContain('forward slashes');
    expect(only('["a\tb"]').message).toContain('write \\t');
  });

  it('input that is not a string gives a problem, not a throw', () => {
    for (const input of [undefined, null, 42, {}, Buffer.from('[]')]) {
      const r = parseJson(/** @type {any} */ (input));
      expect(r.complete).toBe(false);
      expect(r.problems[0].message).toContain('expected the text');
    }
  });

  it('nesting past the depth limit is an error, not a stack overflow', () => {
    const deep = '['.repeat(100000) + ']'.repeat(100000);
    const r = parseJson(deep);
    expect(r.complete).toBe(false);
    expect(r.problems[0].message).toContain(`deeper than ${MAX_JSON_DEPTH}`);
    const fine = '['.repeat(MAX_JSON_DEPTH) + ']'.repeat(MAX_JSON_DEPTH);
    expect(parseJson(fine).problems).toEqual([]);
  });
});
