import { describe, it, expect } from 'vitest';
import { parseScene } from '../../src/scene/parse.js';
import { validateScene } from '../../src/scene/validate.js';
import { validSceneValue, toText } from './scene-builder.js';
import { rng as random } from '../support/rng.js';


/** every number anywhere in a value */
function numbersIn(value, out = []) {
  if (typeof value === 'number') out.push(value);
  else if (value && typeof value === 'object') for (const v of Object.values(value)) numbersIn(v, out);
  return out;
}

/** A result is acceptable if it failed with at least one error, or is a scene of finite numbers. */
function expectSane(r) {
  expect(Array.isArray(r.problems)).toBe(true);
  if (!r.ok) {
    expect(r.scene).toBeNull();
    expect(r.problems.some((p) => p.severity === 'error')).toBe(true);
  } else {
    expect(r.problems.every((p) => p.severity === 'warning')).toBe(true);
    expect(numbersIn(r.scene).every(Number.isFinite)).toBe(true);
  }
  for (const p of r.problems) {
    expect(typeof p.message).toBe('string');
    expect(p.message).not.toMatch(/NaN|undefined|\[object/);
  }
}

const REPLACEMENTS = [null, true, false, 0, -1, 1e308, -0, 0.5, 7, '', '1m', 'x', [], [1, 2], {}, { x: 1 }, '\u00a0'];
const SNIPPETS = ['{', '}', '[', ']', ',', ':', '"', '\n', '\\', 'e', '-', '.', '0', 'true', ' ', '\u00a0', '//', '\t'];

describe('random mutations of a valid scene', () => {
  it('text mutations (insert, delete, replace characters) never throw', () => {
    const next = random(12345);
    const base = toText(validSceneValue());
    for (let trial = 0; trial < 1500; trial++) {
      let text = base;
      const edits = 1 + Math.floor(next() * 4);
      for (let e = 0; e < edits; e++) {
        const at = Math.floor(next() * text.length);
        const op = next();
        const snippet = SNIPPETS[Math.floor(next() * SNIPPETS.length)];
        if (op < 0.33) text = text.slice(0, at) + snippet + text.slice(at);
        else if (op < 0.66) text = text.slice(0, at) + text.slice(at + 1 + Math.floor(next() * 5));
        else text = text.slice(0, at) + snippet + text.slice(at + 1);
      }
      let r;
      expect(() => { r = parseScene(text, { baseUrl: 'https://h.example/s/scene.json' }); }).not.toThrow();
      expectSane(r);
      for (const p of r.problems) {
        expect(Number.isInteger(p.line) && p.line >= 1).toBe(true);
        expect(Number.isInteger(p.column) && p.column >= 1).toBe(true);
      }
    }
  });

  it('value mutations (replace or delete any member) never throw', () => {
    const next = random(777);
    for (let trial = 0; trial < 1500; trial++) {
      const value = validSceneValue();
      const edits = 1 + Math.floor(next() * 3);
      for (let e = 0; e < edits; e++) {
        // walk down to a random container, then replace or delete one of its members
        /** @type {any} */
        let node = value;
        while (true) {
          const keys = Object.keys(node);
          if (keys.length === 0) break;
          const key = keys[Math.floor(next() * keys.length)];
          const child = node[key];
          if (child && typeof child === 'object' && next() < 0.6) {
            node = child;
            continue;
          }
          if (next() < 0.3) delete node[key];
          else node[key] = structuredClone(REPLACEMENTS[Math.floor(next() * REPLACEMENTS.length)]);
          break;
        }
      }
      let r;
      expect(() => { r = validateScene(value); }).not.toThrow();
      expectSane(r);
    }
  });
});
