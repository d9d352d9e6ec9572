import { describe, it, expect } from 'vitest';
import { createDecoder } from '../../src/headtracker/decoder.js';
import { createPipeline } from '../../src/headtracker/pipeline.js';

// A quaternion tracker turning its yaw sends, per frame, w then z (x, y stay 0), each as an
// LSB/MSB pair that commits on the MSB, within the same millisecond. The encoding is written here
// from design.md §4: v = round((q + 1) * 8191), LSB on CC 48+i, MSB on CC 16+i.
const enc = (q) => Math.round((q + 1) * 8191);
const send = (dec, pipe, i, q, t) => {
  const v = enc(q);
  dec.feed(1, 48 + i, v % 128);
  const R = dec.feed(1, 16 + i, Math.floor(v / 128));
  return R ? pipe.process(R, t) : null;
};
const yawOf = (R) => Math.atan2(R[3], R[0]) * 180 / Math.PI;

describe('one tracker frame sent as several commits', () => {
  it('a 90° yaw ramp in quaternions ends within 1° of 90° once the tracker stops', () => {
    const dec = createDecoder({ scheme: 'quaternion' });
    const pipe = createPipeline({});
    let out = null;
    // Start-up frame: the identity (w = 1, x = y = z = 0).
    [1, 0, 0, 0].forEach((q, i) => { out = send(dec, pipe, i, q, 0) ?? out; });
    for (let k = 1; k <= 20; k++) {
      const half = (k / 20) * (Math.PI / 4); // yaw/2, up to 45°
      const t = 10 * k;
      out = send(dec, pipe, 0, Math.cos(half), t) ?? out;
      out = send(dec, pipe, 3, Math.sin(half), t + 0.05) ?? out;
    }
    expect(Math.abs(yawOf(out) - 90)).toBeLessThan(1);
  });
});
