import { describe, it, expect } from 'vitest';
import { formatProblem } from '../../src/scene/format.js';

describe('formatProblem', () => {
  const problem = { path: '[2].position.z', message: 'expected a finite number, got "1m"', severity: 'error', line: 12, column: 7 };
  it('writes file:line:column severity path: message', () => {
    expect(formatProblem(problem, 'scene.json')).toBe('scene.json:12:7 error [2].position.z: expected a finite number, got "1m"');
  });
  it('without a file name says line and column in words', () => {
    expect(formatProblem(problem)).toBe('line 12, column 7 error [2].position.z: expected a finite number, got "1m"');
  });
  it('leaves out what is unknown: no position, or the whole document as path', () => {
    expect(formatProblem({ path: '', message: 'the scene has no room', severity: 'error' }, 'a.json'))
      .toBe('a.json error: the scene has no room');
    expect(formatProblem({ path: '[1].gain', message: 'x', severity: 'warning' })).toBe('warning [1].gain: x');
  });
});
