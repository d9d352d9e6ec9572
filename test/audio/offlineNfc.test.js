import { describe, it, expect } from 'vitest';
import { mono } from './helpers/scenes.js';
import { renderScene, sum, clickAt } from './helpers/offlineKit.js';

// Near-field compensation (Daniel 2003): a source at r, reproduced over HRIRs measured at R,
// needs degree-n filters F_n(r)/F_n(R), whose low-frequency limit is (R/r)^n and which tend to 1 at
// high frequency. The DC sum of a click response is the low-frequency gain.
const R = 1.5; // the test HRIR set's radius

describe('offline rendering: NFC worklet in the graph', () => {
  it('raises the degree-1 channels by R/r at low frequency and leaves W alone', async () => {
    const r = 0.9;
    const render = (NFC, nfc) => renderScene({
      objects: [mono({ position: { x: 5 - r, y: 5, z: 1.6 }, NFC })], settings: { type: '3D', order: 1, nfc },
      poses: [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 90 }], duration: 0.5, hoa: true,
      // node-web-audio-api runs a worklet's first render quanta before its parameters apply.
      signal: clickAt(2400),
    });
    const off = await render(1, false);
    const on = await render(1, true);
    expect(off.nodeCounts.nfc ?? 0).toBe(0);
    expect(on.nodeCounts.nfc).toBe(1);
    const w = (o) => sum(o.hoa[0]);
    const y = (o) => sum(o.hoa[1]);
    expect(w(on) / w(off)).toBeCloseTo(1, 3);
    // Source on the left: Y/W is 1 without NFC (SN3D) and R/r with it.
    expect(y(off) / w(off)).toBeCloseTo(1, 3);
    expect(y(on) / w(on)).toBeCloseTo(R / r, 2);
    expect(on.left.every(Number.isFinite)).toBe(true);
  });
});
