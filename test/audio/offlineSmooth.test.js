import { describe, it, expect } from 'vitest';
import { mono, sceneOf, planOf } from './helpers/scenes.js';
import { renderScene, sine, RATE } from './helpers/offlineKit.js';
import { decoderFor } from './helpers/engineKit.js';

// A click is a jump in the waveform: it shows as a spike in the second difference. A smooth
// sine has |second difference| <= (2 pi f / fs)^2 times its amplitude, whatever the walk speed,
// so the same walk rendered fast and slowly must have about the same peak second difference.
const SKIP = Math.round(0.03 * RATE); // the sources' start is the same in both renders

/** @param {Float32Array[]} channels */
function peakSecondDifference(channels) {
  let m = 0;
  for (const x of channels) for (let n = SKIP; n < x.length - 1; n++) m = Math.max(m, Math.abs(x[n + 1] - 2 * x[n] + x[n - 1]));
  return m;
}
/** @param {Float32Array[]} channels */
const peak = (channels) => Math.max(...channels.map((x) => x.slice(SKIP).reduce((a, v) => Math.max(a, Math.abs(v)), 0)));

const source = mono({ position: { x: 5, y: 5, z: 1.6 } });

describe('offline rendering: no discontinuities', () => {
  it('walking at 5 m/s straight through a source is as smooth as walking at 0.5 m/s', async () => {
    const walk = (seconds) => renderScene({
      objects: [source], settings: { type: '3D', order: 3 }, signal: sine(300), bufferSeconds: 12,
      poses: [{ t: 0, x: 5, y: 2.5, z: 1.6, yaw: 90 }, { t: seconds, x: 5, y: 7.5, z: 1.6, yaw: 90 }],
    });
    const fast = await walk(1);
    const slow = await walk(10);
    const dFast = peakSecondDifference([fast.left, fast.right]);
    const dSlow = peakSecondDifference([slow.left, slow.right]);
    expect(peak([fast.left, fast.right]) / peak([slow.left, slow.right])).toBeCloseTo(1, 1);
    // Doppler at 5 m/s raises the frequency by 1.5 %, the second difference by 3 %.
    expect(dFast).toBeLessThan(1.15 * dSlow);
    expect(dFast).toBeGreaterThan(0);
  });

  it('a 360 deg head turn in one second is as smooth as one in ten seconds', async () => {
    const turn = (seconds) => renderScene({
      objects: [mono({ position: { x: 5, y: 7, z: 2.2 } })], settings: { type: '3D', order: 4 }, signal: sine(300), bufferSeconds: 12,
      poses: [0, 0.25, 0.5, 0.75, 1].map((f) => ({ t: f * seconds, x: 5, y: 5, z: 1.6, yaw: 90 + 360 * f, pitch: 10 })),
    });
    const fast = await turn(1);
    const slow = await turn(10);
    expect(peakSecondDifference([fast.left, fast.right])).toBeLessThan(1.15 * peakSecondDifference([slow.left, slow.right]));
  });

  // Reflections interfere with the direct sine, so the level comparison (no gap) is made only
  // where the switches keep the direct sound alone.
  const switchPlans = {
    'order, type and HRTF': {
      checkLevel: true,
      make: (scene) => [planOf(scene, { type: '3D', order: 1 }), planOf(scene, { type: '3D', order: 3 }), planOf(scene, { type: '2D', order: 5 })],
    },
    'image order and order': {
      checkLevel: false,
      make: (scene) => [planOf(scene, { type: '3D', order: 1 }), planOf(scene, { type: '3D', order: 1, imageOrder: 2 }), planOf(scene, { type: '3D', order: 2, imageOrder: 1 })],
    },
  };
  for (const [what, { checkLevel, make: makePlans }] of Object.entries(switchPlans)) it(`switching ${what} while walking has no ${checkLevel ? 'gap and no ' : ''}click`, async () => {
    const scene = sceneOf([source]);
    const plans = makePlans(scene);
    const common = {
      objects: [source], settings: { type: '3D', order: 1 }, signal: sine(300), duration: 1.2,
      poses: [{ t: 0, x: 6, y: 3, z: 1.6, yaw: 90 }, { t: 1.2, x: 6.5, y: 4, z: 1.6, yaw: 120 }],
    };
    const quiet = await renderScene(common);
    let k = 0;
    const switched = await renderScene({
      ...common,
      onTick: (engine, t) => {
        if (Math.abs(t - 0.1 * Math.round(t / 0.1)) > 1e-9 || t < 0.15) return;
        const plan = plans[++k % plans.length];
        if (k % 4 === 3) engine.setDecoder(decoderFor(engine.plan.settings.type, engine.plan.settings.order, 'magls'));
        else engine.setPlan(plan, { decoder: decoderFor(plan.settings.type, plan.settings.order) });
      },
    });
    expect(k).toBeGreaterThan(8);
    // Decoders differ in level (magLS vs VLS), so compare second differences relative to the peak.
    const rel = (o) => peakSecondDifference([o.left, o.right]) / peak([o.left, o.right]);
    expect(rel(switched)).toBeLessThan(1.3 * rel(quiet));
    // No gap: the short-time level (10 ms windows) never drops below a third of the steady one.
    const rms = (x, a) => Math.sqrt(x.slice(a, a + 480).reduce((s, v) => s + v * v, 0) / 480);
    const windows = [];
    for (let a = SKIP; a + 480 <= switched.left.length; a += 240) windows.push(a);
    const dips = windows.filter((a) => rms(switched.left, a) + rms(switched.right, a) < (rms(quiet.left, a) + rms(quiet.right, a)) / 3);
    if (checkLevel) expect(dips).toEqual([]);
  });

  it('NaN and infinite poses from the control side leave the output finite and sounding', async () => {
    const out = await renderScene({
      objects: [source], settings: { type: '3D', order: 2, imageOrder: 1 }, signal: sine(300), duration: 0.5,
      poses: [{ t: 0, x: 4, y: 3, z: 1.6, yaw: 90 }, { t: 0.5, x: 4.5, y: 4, z: 1.6, yaw: 90 }],
      onTick: (engine, t) => {
        if (Math.round(t * 100) % 3 === 0) engine.setPose({ x: NaN, y: Infinity, z: -Infinity, yaw: NaN, pitch: Infinity, roll: NaN });
      },
    });
    expect(out.left.every(Number.isFinite) && out.right.every(Number.isFinite)).toBe(true);
    expect(peak([out.left, out.right])).toBeGreaterThan(0.01);
  });
});
