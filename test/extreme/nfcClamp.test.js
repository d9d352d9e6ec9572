import { describe, it, expect } from 'vitest';
import { render, mono, sum, clickAt, REF_RADIUS, allFinite } from './helpers/kit.js';

// A point source's near field diverges as r → 0: the degree-n NFC gain at DC is (R/r)^n. The
// filters clamp r so that the top degree gains at most 24 dB. Source 5 cm to the left of the head,
// 3D order 1, R = 1.5 m: unclamped the degree-1 LF gain would be R/r = 30 (29.5 dB); clamped it
// is 10^(24/20). The near-field weight (3t² − 2t³, t = r/0.5 m) applies with and without NFC, so
// the ratio of the Y/W DC levels with and without NFC isolates the NFC gain.
describe('NFC on a source closer than the clamp distance', () => {
  it('limits the degree-1 LF boost to 24 dB and states the clamp', async () => {
    const r = 0.05;
    const run = (nfc) => render({
      objects: [mono({ position: { x: 5 - r, y: 5, z: 1.6 }, NFC: 1 })], settings: { type: '3D', order: 1, nfc },
      poses: [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 90 }], duration: 0.3, hoa: true,
      // node-web-audio-api runs a worklet's first quanta before its parameters apply.
      signal: clickAt(2400),
    });
    const off = await run(false);
    const on = await run(true);
    expect(on.nodeCounts.nfc).toBe(1);
    expect(allFinite(on.left) && allFinite(on.right)).toBe(true);
    const yOverW = (o) => sum(o.hoa[1]) / sum(o.hoa[0]);
    const t = r / 0.5;
    expect(yOverW(off)).toBeCloseTo(3 * t * t - 2 * t ** 3, 4);
    const boostDb = 20 * Math.log10(yOverW(on) / yOverW(off));
    expect(boostDb).toBeCloseTo(24, 1);
    expect(boostDb).toBeLessThan(20 * Math.log10(REF_RADIUS / r));
    expect(on.notes.some((n) => /closer than the NFC limit 0\.09464 m/.test(n))).toBe(true);
  });
});
