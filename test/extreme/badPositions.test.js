import { describe, it, expect } from 'vitest';
import { parseScene } from '../../src/scene/parse.js';
import { render, mono, energy, outputBound, outputPeak } from './helpers/kit.js';

const room = { type: 'room', width: 10, length: 10, height: 4, listenerStart: { x: 5, y: 5 } };

describe('NaN, Infinity and strings in scene positions: validator errors', () => {
  for (const [raw, message] of [
    ['NaN', /NaN is not a JSON number/],
    ['Infinity', /Infinity is not a JSON number/],
    ['-Infinity', /Infinity is not a JSON number/],
    ['1e999', /too large to represent/],
    ['"3"', /a string: remove the quotes/],
    ['"left"', /expected a finite number, got "left"/],
    ['null', /expected a finite number, got null/],
  ]) {
    it(`position.x = ${raw}`, () => {
      const text = `[${JSON.stringify(room)}, {"type": "mono", "file": "a.wav", "position": {"x": ${raw}, "y": 1}}]`;
      const r = parseScene(text, { baseUrl: 'file:///s/x.json' });
      expect(r.ok).toBe(false);
      const errors = r.problems.filter((p) => p.severity === 'error');
      expect(errors.length).toBeGreaterThan(0);
      expect(errors.some((p) => p.path === '[1].position.x' && message.test(p.message))).toBe(true);
    });
  }
});

// The engine holds the last finite value of each pose component: a tracker sending NaN for one
// tick must not move (or silence) the listener. The render with the bad poses must equal the
// render of the still listener, sample for sample, and the engine must say what it ignored.
describe('NaN, Infinity and strings in the pose: the engine keeps the last finite pose', () => {
  const objects = [mono({ position: { x: 3, y: 5, z: 1.6 } })];
  const still = [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 90 }];
  const sine = (n) => Float32Array.from({ length: n }, (_, i) => Math.sin(i / 9));
  const bad = [NaN, Infinity, -Infinity, '7', undefined, null];

  it('renders the same as a still listener, finite, and notes each ignored component', async () => {
    const ref = await render({ objects, poses: still, duration: 0.1, signal: sine });
    let k = 0;
    const out = await render({
      objects, poses: still, duration: 0.1, signal: sine,
      onTick: (engine) => {
        const v = bad[k++ % bad.length];
        engine.setPose({ x: v, y: v, z: v, yaw: v, pitch: v, roll: v });
      },
    });
    expect(outputPeak(out)).toBeLessThanOrEqual(outputBound(out.plan, out.decoder));
    expect(energy(out.left)).toBeGreaterThan(0);
    for (let i = 0; i < ref.left.length; i++) {
      expect(out.left[i]).toBe(ref.left[i]);
      expect(out.right[i]).toBe(ref.right[i]);
    }
    for (const key of ['x', 'y', 'z', 'yaw', 'pitch', 'roll']) {
      expect(out.notes.some((n) => n.includes(`pose ${key} = NaN ignored, kept the last finite value`))).toBe(true);
    }
  });
});
