import { describe, it, expect } from 'vitest';
import { parseScene } from '../../src/scene/parse.js';
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { render, mono, sceneOf, outputBound, outputPeak } from './helpers/kit.js';

// Out-of-range eq. (5)/(6) parameters: the validator rejects γ ∉ [0, 1] and α ≤ 0 (errors, nothing
// loads) and accepts g0 > 1 with a warning (it renders: a source louder close up is a choice).
// The plan never clamps them; a hand-built scene that skips the validator is refused by name.
const room = { type: 'room', width: 10, length: 10, height: 4, listenerStart: { x: 5, y: 5 } };
const monoAt = (fields) => ({ type: 'mono', position: { x: 1, y: 1 }, file: 'a.wav', ...fields });
const problemsOf = (fields) => parseScene(JSON.stringify([room, monoAt(fields)]), { baseUrl: 'file:///s/x.json' });

describe('eq. (5) and (6) parameters out of range', () => {
  for (const [field, value, message] of [
    ['directivity', -0.1, 'expected a number in [0, 1], got -0.1'],
    ['directivity', 1.5, 'expected a number in [0, 1], got 1.5'],
  ]) {
    it(`γ = ${value}: validator error at [1].${field}`, () => {
      const r = problemsOf({ [field]: value });
      expect(r.ok).toBe(false);
      expect(r.problems).toContainEqual(expect.objectContaining({ severity: 'error', path: `[1].${field}`, message }));
    });
  }

  for (const a of [0, -1]) {
    it(`α = ${a}: validator error at [1].distGain.a`, () => {
      const r = problemsOf({ distGain: { a } });
      expect(r.ok).toBe(false);
      expect(r.problems).toContainEqual(expect.objectContaining({ severity: 'error', path: '[1].distGain.a', message: `expected a number > 0, got ${a}` }));
    });
  }

  it('g0 = 4: a warning, and standing on the source plays the W filter 4 times louder', async () => {
    const r = problemsOf({ distGain: { g0: 4 } });
    expect(r.ok).toBe(true);
    expect(r.problems).toContainEqual(expect.objectContaining({ severity: 'warning', path: '[1].distGain.g0' }));
    const P = { x: 5, y: 5, z: 1.6 };
    const out = await render({ objects: [mono({ position: P, distGain: { a: 1.4, g0: 4 } })], poses: [{ t: 0, ...P }], duration: 0.02 });
    const h = out.decoder.left[0];
    for (let k = 0; k < h.length; k++) expect(out.left[k]).toBeCloseTo(4 * h[k], 5);
    expect(outputPeak(out)).toBeLessThanOrEqual(outputBound(out.plan, out.decoder));
  });

  it('a hand-built scene with γ = 2 is refused by the plan, naming the object', () => {
    const scene = sceneOf([mono({ position: { x: 1, y: 1, z: 1.6 } })]);
    const bad = { ...scene, objects: [{ ...scene.objects[0], directivity: 2 }] };
    expect(() => makeRenderPlan(bad, { type: '3D', order: 1, imageOrder: 0, nfc: false })).toThrow(/object 0 \(obj1\): directivity must be in \[0, 1\], got 2/);
  });
});
