import { describe, it, expect } from 'vitest';
import { elementPath, memberPath, parentPath } from '../../src/scene/json-path.js';

describe('JSON paths', () => {
  it('identifier keys are dotted, other keys bracketed and quoted', () => {
    expect(memberPath(elementPath('', 2), 'position')).toBe('[2].position');
    expect(memberPath('[2].position', 'z')).toBe('[2].position.z');
    expect(memberPath('[0]', 'odd key')).toBe('[0]["odd key"]');
    expect(memberPath('', 'type')).toBe('type');
  });
  it('parentPath undoes one step, whatever its spelling', () => {
    for (const [child, parent] of [
      ['[2].position.z', '[2].position'], ['[2].position', '[2]'], ['[2]', ''], ['type', ''],
      ['[0]["a.b[1]"]', '[0]'], ['[0]["say \\"hi\\""]', '[0]'], ['[10][3]', '[10]'],
    ]) {
      expect(parentPath(child)).toBe(parent);
    }
    expect(parentPath('')).toBeNull();
  });
});
