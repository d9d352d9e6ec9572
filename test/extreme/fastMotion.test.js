import { describe, it, expect } from 'vitest';
import { render, mono, sineFor, outputBound, outputPeak } from './helpers/kit.js';
import { MAX_DELAY_SLOPE } from '../../src/audio/pathChain.js';

const C = 343;
const RATE = 48000;
const source = [mono({ position: { x: 5, y: 9.5, z: 1.6 } })];

/** Every scheduled delay segment's slope, from the engine's own record of its ramps. */
function delaySlopes() {
  const events = [];
  return {
    onTick: (engine) => { const d = engine.paths.chains[0].delay; events.push([d.lastTime, d.target]); },
    slopes: () => events.slice(1).map(([t, v], i) => (v - events[i][1]) / (t - events[i][0] || Infinity)),
    last: () => events[events.length - 1][1],
  };
}

/** @param {Float32Array[]} xs  peak |second difference| from sample `from` on */
const peakCurvature = (xs, from) => Math.max(...xs.map((x) => {
  let m = 0;
  for (let n = from + 1; n < x.length - 1; n++) m = Math.max(m, Math.abs(x[n + 1] - 2 * x[n] + x[n - 1]));
  return m;
}));

describe('motion at 30 m/s and above', () => {
  it('approaching at 30 m/s: the delay falls at v/c (< 1) and the waveform is only Doppler-steeper than at 3 m/s', async () => {
    // From 8 m to 2 m in front of the source, then standing: the last 20 ms of the approach are compared.
    const walk = (v) => {
      const T = 6 / v;
      const rec = delaySlopes();
      return render({
        objects: source, signal: sineFor(300, RATE), bufferSeconds: T + 0.5, onTick: rec.onTick,
        poses: [{ t: 0, x: 5, y: 1.5, z: 1.6, yaw: 90 }, { t: T, x: 5, y: 7.5, z: 1.6, yaw: 90 }], duration: T,
      }).then((out) => ({ out, rec, T }));
    };
    const fast = await walk(30);
    const slow = await walk(3);
    const inner = fast.rec.slopes().slice(2, -3);
    for (const s of inner) expect(s).toBeCloseTo(-30 / C, 3);
    expect(Math.max(...fast.rec.slopes().map(Math.abs))).toBeLessThan(1);
    const tail = (o) => Math.round((o.T - 0.02) * RATE);
    const dFast = peakCurvature([fast.out.left, fast.out.right], tail(fast));
    const dSlow = peakCurvature([slow.out.left, slow.out.right], tail(slow));
    // A sine's second difference scales with f²; Doppler raises f by 1 + v/c (delay slope −v/c).
    const doppler = ((1 + 30 / C) / (1 + 3 / C)) ** 2;
    expect(dFast / dSlow).toBeGreaterThan(0.95 * doppler);
    expect(dFast / dSlow).toBeLessThan(1.05 * doppler);
    expect(outputPeak(fast.out)).toBeLessThanOrEqual(outputBound(fast.out.plan, fast.out.decoder));
  });

  it('at 600 m/s (faster than sound) the delay slope is held at the limit, the output stays bounded, and it is stated', async () => {
    const rec = delaySlopes();
    const out = await render({
      objects: [mono({ position: { x: 5, y: 39.5, z: 1.6 } })], signal: sineFor(300, RATE), onTick: rec.onTick,
      room: { width: 10, length: 40, height: 4, listenerStart: { x: 5, y: 39, z: 1.6 } },
      poses: [{ t: 0, x: 5, y: 39, z: 1.6, yaw: 90 }, { t: 0.05, x: 5, y: 39, z: 1.6, yaw: 90 }, { t: 0.1, x: 5, y: 9, z: 1.6, yaw: 90 }], duration: 0.4,
    });
    const slopes = rec.slopes();
    expect(Math.max(...slopes.map(Math.abs))).toBeLessThanOrEqual(MAX_DELAY_SLOPE + 1e-9);
    expect(MAX_DELAY_SLOPE).toBeLessThan(1);
    // It catches up: 30.5 m away at the end.
    expect(rec.last()).toBeCloseTo(30.5 / C, 9);
    expect(outputPeak(out)).toBeLessThanOrEqual(outputBound(out.plan, out.decoder));
    expect(out.notes.some((n) => /faster than the Doppler limit/.test(n))).toBe(true);
  });

  it('a teleport of 20 m in one tick is finite and bounded, and the delay lands on 20.5 m / c', async () => {
    const rec = delaySlopes();
    const out = await render({
      objects: [mono({ position: { x: 5, y: 5, z: 1.6 } })], signal: sineFor(300, RATE), onTick: rec.onTick,
      room: { width: 10, length: 30, height: 4, listenerStart: { x: 5, y: 5.5, z: 1.6 } },
      poses: [{ t: 0, x: 5, y: 5.5, z: 1.6, yaw: 90 }, { t: 0.1, x: 5, y: 5.5, z: 1.6, yaw: 90 }, { t: 0.11, x: 5, y: 25.5, z: 1.6, yaw: 90 }], duration: 0.4,
    });
    expect(Math.max(...rec.slopes().map(Math.abs))).toBeLessThanOrEqual(MAX_DELAY_SLOPE + 1e-9);
    expect(rec.last()).toBeCloseTo(20.5 / C, 9);
    const p = outputPeak(out);
    expect(p).toBeGreaterThan(0);
    expect(p).toBeLessThanOrEqual(outputBound(out.plan, out.decoder));
  });
});
