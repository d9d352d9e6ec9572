import { describe, it, expect } from 'vitest';
import { capsuleGeometry, capsulePickup, recordArray } from '../../scripts/synth/cardioid-array.js';
import { arraySpeakerLayout } from '../../src/scene/array-geometry.js';

const C = 343;
const dist = (a, b) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);

// Amplitude and phase of the f-Hz component of one period (f an integer number of cycles per period).
function tone(x, f, fs) {
  let s = 0;
  let c = 0;
  for (let i = 0; i < x.length; i++) {
    s += x[i] * Math.sin(2 * Math.PI * f * i / fs);
    c += x[i] * Math.cos(2 * Math.PI * f * i / fs);
  }
  return { amp: 2 * Math.hypot(s, c) / x.length, phase: Math.atan2(c, s) };
}

function sineLoop(n, f, fs) {
  return Float64Array.from({ length: n }, (_, i) => Math.sin(2 * Math.PI * f * i / fs));
}

describe('capsule geometry follows docs/conventions.md', () => {
  it('capsule k sits at center + d·u_k with u_k at rotation + 90°(k-1), facing outward', () => {
    const caps = capsuleGeometry({ x: 4, y: 4 }, 0.5, 30);
    caps.forEach((cap, k) => {
      const az = (30 + 90 * k) * Math.PI / 180;
      expect(cap.position.x).toBeCloseTo(4 + 0.5 * Math.cos(az), 12);
      expect(cap.position.y).toBeCloseTo(4 + 0.5 * Math.sin(az), 12);
      expect(cap.position.z).toBe(1.6); // ear height when the file gives no z
      expect(cap.axis.x).toBeCloseTo(Math.cos(az), 12);
      expect(cap.axis.y).toBeCloseTo(Math.sin(az), 12);
      expect(cap.axis.z).toBe(0);
    });
  });

  it('agrees with the scene parser\'s speaker layout, so the capsules are where the speakers play', () => {
    const center = { x: 10, y: 14, z: 4 };
    const ours = capsuleGeometry(center, 1, 45);
    const theirs = arraySpeakerLayout(center, 1, 45);
    ours.forEach((cap, k) => {
      expect(dist(cap.position, theirs[k].position)).toBeLessThan(1e-12);
      expect(dist(cap.axis, theirs[k].facing)).toBeLessThan(1e-12);
    });
  });
});

describe('capsule pickup: 1/r and the cardioid 0.5 + 0.5 cos θ', () => {
  const caps = capsuleGeometry({ x: 0, y: 0, z: 0 }, 0.5, 0);

  it('on capsule 1\'s axis: full cardioid gain 1/r; capsule 3 faces away from it: 0', () => {
    const source = { position: { x: 2.5, y: 0, z: 0 } };
    const p1 = capsulePickup(caps[0], source);
    expect(p1.gain).toBeCloseTo(1 / 2, 12);
    expect(p1.delay).toBeCloseTo(2 / C, 15);
    const p3 = capsulePickup(caps[2], source);
    expect(p3.gain).toBeCloseTo(0, 12); // θ = 180°
    expect(p3.delay).toBeCloseTo(3 / C, 15);
  });

  it('at an arbitrary 3-D direction the gain is (0.5 + 0.5 cos θ)/r', () => {
    const source = { position: { x: -1.2, y: 2.1, z: 0.7 }, gain: 0.8 };
    caps.forEach((cap) => {
      const v = { x: source.position.x - cap.position.x, y: source.position.y - cap.position.y, z: source.position.z - cap.position.z };
      const r = Math.hypot(v.x, v.y, v.z);
      const cos = (v.x * cap.axis.x + v.y * cap.axis.y) / r;
      expect(capsulePickup(cap, source).gain).toBeCloseTo(0.8 * (0.5 + 0.5 * cos) / r, 12);
    });
  });

  it('the source\'s own directivity (eq. 5) counts: a cardioid source facing away is silent', () => {
    const towards = { position: { x: 3, y: 0, z: 0 }, directivity: 0.5, orientation: { azim: 180, elev: 0 } };
    const away = { ...towards, orientation: { azim: 0, elev: 0 } };
    const side = { ...towards, orientation: { azim: 90, elev: 0 }, directivity: 0.25 };
    expect(capsulePickup(caps[0], towards).gain).toBeCloseTo(1 / 2.5, 12);
    expect(capsulePickup(caps[0], away).gain).toBeCloseTo(0, 12);
    expect(capsulePickup(caps[0], side).gain).toBeCloseTo(0.25 / 2.5, 12); // cos φ = 0 leaves γ
  });
});

describe('recordArray signals', () => {
  const fs = 48000;

  it('an impulse arrives at r/c exactly when that is a whole number of samples', () => {
    const n = 4800;
    const impulse = new Float64Array(n);
    impulse[0] = 1;
    const r = 70 * C / fs; // 70 samples
    const center = { x: 0, y: 0, z: 0 };
    const [ch1] = recordArray({ center, centerDistance: 0.5 }, [{ signal: impulse, position: { x: 0.5 + r, y: 0, z: 0 } }], fs);
    expect(ch1[70]).toBeCloseTo(1 / r, 9);
    let rest = 0;
    ch1.forEach((v, i) => { if (i !== 70) rest = Math.max(rest, Math.abs(v)); });
    expect(rest).toBeLessThan(1e-9);
  });

  it('inter-capsule delays equal path differences / 343, amplitudes the cardioid law', () => {
    const n = fs; // 1 s: 125 Hz has a whole number of cycles, and its 8 ms period exceeds any path difference here
    const f = 125;
    const source = { signal: sineLoop(n, f, fs), position: { x: 1.7, y: 2.9, z: 1.1 } };
    const array = { center: { x: 0.4, y: 0.3, z: 1.6 }, centerDistance: 0.5, rotation: 20 };
    const chans = recordArray(array, [source], fs);
    const caps = capsuleGeometry(array.center, array.centerDistance, array.rotation);
    const ref = tone(chans[0], f, fs);
    const r0 = dist(caps[0].position, source.position);
    caps.forEach((cap, k) => {
      const r = dist(cap.position, source.position);
      const cos = ((source.position.x - cap.position.x) * cap.axis.x + (source.position.y - cap.position.y) * cap.axis.y) / r;
      const got = tone(chans[k], f, fs);
      expect(got.amp).toBeCloseTo((0.5 + 0.5 * cos) / r, 6);
      let dphi = ref.phase - got.phase;
      dphi = Math.atan2(Math.sin(dphi), Math.cos(dphi));
      const measuredDelay = dphi / (2 * Math.PI * f);
      expect(measuredDelay).toBeCloseTo((r - r0) / C, 8);
    });
    // Absolute delay of capsule 1 too: a sine delayed by r0/c.
    const expectedPhase = -2 * Math.PI * f * r0 / C;
    expect(Math.cos(ref.phase - expectedPhase)).toBeCloseTo(1, 8);
  });

  it('sources add linearly', () => {
    const n = 2400;
    const a = { signal: sineLoop(n, 1000, fs), position: { x: 3, y: 1, z: 1.6 } };
    const b = { signal: sineLoop(n, 500, fs), position: { x: -2, y: 2, z: 1 }, gain: 0.5 };
    const array = { center: { x: 0, y: 0 }, centerDistance: 0.3 };
    const both = recordArray(array, [a, b], fs);
    const onlyA = recordArray(array, [a], fs);
    const onlyB = recordArray(array, [b], fs);
    for (let k = 0; k < 4; k++) {
      let m = 0;
      for (let i = 0; i < n; i++) m = Math.max(m, Math.abs(both[k][i] - onlyA[k][i] - onlyB[k][i]));
      expect(m).toBeLessThan(1e-12);
    }
  });

  it('rejects bad arrays and mismatched sources clearly', () => {
    const s = { signal: new Float64Array(10), position: { x: 1, y: 1, z: 1 } };
    expect(() => recordArray({ center: { x: 0, y: 0 }, centerDistance: 0 }, [s], fs)).toThrow(/centerDistance must be > 0/);
    expect(() => recordArray({ center: { x: 0, y: 0 }, centerDistance: 1 }, [], fs)).toThrow(/no sources/);
    expect(() => recordArray({ center: { x: 0, y: 0 }, centerDistance: 1 }, [s, { ...s, signal: new Float64Array(11) }], fs)).toThrow(/differ in length/);
  });
});
