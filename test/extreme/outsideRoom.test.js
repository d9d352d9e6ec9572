import { describe, it, expect } from 'vitest';
import { render, mono, sceneOf, planOf, outputBound, outputPeak } from './helpers/kit.js';
import { parseScene } from '../../src/scene/parse.js';

// The delay lines are sized for a listener inside the room (src/plan/maxDelay.js): farther out,
// the delay is capped at plan.maxDelay, the level still follows eq. (6). Both must be stated.
describe('listener outside the room', () => {
  const room = { width: 10, length: 10, height: 4, listenerStart: { x: 5, y: 5, z: 1.6 } };
  const objects = [mono({ position: { x: 5, y: 5, z: 1.6 } })];

  it('the validator warns about a start outside the room', () => {
    const text = JSON.stringify([{ type: 'room', width: 10, length: 10, height: 4, listenerStart: { x: 30, y: 5 } }, { ...objects[0], file: 'a.wav' }]);
    const parsed = parseScene(text, { baseUrl: 'file:///s/x.json' });
    expect(parsed.ok).toBe(true);
    expect(parsed.problems.some((p) => p.severity === 'warning' && /outside the room/.test(p.message) && /x = 30 > width 10/.test(p.message))).toBe(true);
  });

  it('walking out to 40 m away renders finite and bounded, the level follows r^-1.4, and the delay cap is stated', async () => {
    const plan = planOf(sceneOf(objects, room));
    // Independent: the room's diagonal bounds the delay line.
    const capMetres = ((Math.hypot(10, 10, 4) / 343) * 1.1 + 0.01) * 343;
    expect(capMetres).toBeLessThan(40);
    const out = await render({
      plan, signal: (n) => Float32Array.from({ length: n }, (_, i) => Math.sin(i / 5)),
      poses: [{ t: 0, x: 5, y: 15, z: 1.6, yaw: 90 }, { t: 0.1, x: 5, y: 15, z: 1.6, yaw: 90 }, { t: 0.3, x: 5, y: 45, z: 1.6, yaw: 90 }], duration: 0.4,
    });
    const p = outputPeak(out);
    expect(p).toBeGreaterThan(0);
    expect(p).toBeLessThanOrEqual(outputBound(plan, out.decoder));
    // Standing at 40 m for the last 50 ms, at 10 m from 40 to 90 ms (eq. 6, α = 1.4).
    const rms = (x, a, b) => Math.sqrt(x.slice(a, b).reduce((s, v) => s + v * v, 0) / (b - a));
    const near = rms(out.left, 0.04 * 48000, 0.09 * 48000);
    const far = rms(out.left, 0.35 * 48000, 0.4 * 48000);
    expect(20 * Math.log10(far / near)).toBeCloseTo(20 * Math.log10((40 / 10) ** -1.4), 0);
    expect(out.notes.some((n) => /delay is capped/.test(n) && /outside the room/.test(n))).toBe(true);
  });

  it('a listener beyond ±100 km is clamped there, finite, and the clamp is stated', async () => {
    const out = await render({
      objects, room, poses: [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 90 }, { t: 0.05, x: 5e6, y: 5, z: 1.6, yaw: 90 }], duration: 0.1,
    });
    expect(outputPeak(out)).toBeLessThanOrEqual(outputBound(out.plan, out.decoder));
    expect(out.notes.some((n) => /listener x = [0-9.e+]+ m clamped to 100000 m/.test(n))).toBe(true);
  });
});
