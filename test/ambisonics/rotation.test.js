import { describe, it, expect } from 'vitest';
import { rotationBlocks, applyRotation } from '../../src/ambisonics/rotation.js';
import { shBasis } from '../../src/ambisonics/sh.js';
import { channelCount } from '../../src/ambisonics/channels.js';
import { rng, randomRotation, randomDirection, toVec, toAzEl, apply3, mul3, ypr, Rz } from './support/math.js';

const rand = rng(11);
const deg = Math.PI / 180;

/** Rotated coefficients versus the basis at R v. */
function worstMismatch(type, order, R, trials) {
  const blocks = rotationBlocks(type, order, R);
  let worst = 0;
  for (let k = 0; k < trials; k++) {
    const [az, el] = randomDirection(rand);
    const [az2, el2] = toAzEl(apply3(R, toVec(az, el)));
    const got = applyRotation(blocks, shBasis(type, order, az, el));
    const want = shBasis(type, order, az2, el2);
    for (let i = 0; i < want.length; i++) worst = Math.max(worst, Math.abs(got[i] - want[i]));
  }
  return worst;
}

/** Dense K x K matrix of all blocks (identity elsewhere). */
function dense(type, order, R) {
  const K = channelCount(type, order);
  const D = Array.from({ length: K }, (_, i) => Array.from({ length: K }, (_, j) => (i === j ? 1 : 0)));
  for (const { channels, matrix } of rotationBlocks(type, order, R)) {
    const k = channels.length;
    for (let i = 0; i < k; i++) for (let j = 0; j < k; j++) D[channels[i]][channels[j]] = matrix[i * k + j];
  }
  return D;
}

describe('3D SH rotation', () => {
  it('maps the SH of v to the SH of R v for random rotations, orders 1-4', () => {
    for (let order = 1; order <= 4; order++) {
      for (let r = 0; r < 10; r++) expect(worstMismatch('3D', order, randomRotation(rand), 10)).toBeLessThan(1e-12);
    }
  });

  it('stays exact at pitch +-90 degrees (gimbal lock)', () => {
    for (const pitch of [90 * deg, -90 * deg]) {
      for (const [yaw, roll] of [[0, 0], [30 * deg, 0], [0, 45 * deg], [-70 * deg, 120 * deg]]) {
        expect(worstMismatch('3D', 4, ypr(yaw, pitch, roll), 10)).toBeLessThan(1e-12);
      }
    }
  });

  it('is orthogonal per block and omits degree 0', () => {
    const blocks = rotationBlocks('3D', 4, randomRotation(rand));
    expect(blocks.map((b) => b.degree)).toEqual([1, 2, 3, 4]);
    for (const { degree, channels, matrix } of blocks) {
      const k = 2 * degree + 1;
      expect(channels).toEqual(Array.from({ length: k }, (_, i) => degree * degree + i));
      for (let i = 0; i < k; i++) for (let j = 0; j < k; j++) {
        let s = 0;
        for (let l = 0; l < k; l++) s += matrix[i * k + l] * matrix[j * k + l];
        expect(s).toBeCloseTo(i === j ? 1 : 0, 13);
      }
    }
  });

  it('composes: blocks(A B) = blocks(A) blocks(B)', () => {
    const A = randomRotation(rand), B = randomRotation(rand);
    const DA = dense('3D', 4, A), DB = dense('3D', 4, B), DAB = dense('3D', 4, mul3(A, B));
    for (let i = 0; i < 25; i++) for (let j = 0; j < 25; j++) {
      let s = 0;
      for (let l = 0; l < 25; l++) s += DA[i][l] * DB[l][j];
      expect(DAB[i][j]).toBeCloseTo(s, 12);
    }
  });

  it('moves a frontal source to +90 degrees under a yaw of +90 degrees', () => {
    const out = applyRotation(rotationBlocks('3D', 1, Rz(90 * deg)), shBasis('3D', 1, 0, 0));
    expect(out[1]).toBeCloseTo(Math.sqrt(3), 12); // Y channel: sqrt3 sin(az)
    expect(out[3]).toBeCloseTo(0, 12);
  });
});

describe('2D and mixed rotation (yaw only)', () => {
  it('2D: rotating by Rz(psi) adds psi to the azimuth, orders up to 15', () => {
    for (let order = 1; order <= 15; order++) {
      expect(worstMismatch('2D', order, Rz(2 * Math.PI * rand()), 5)).toBeLessThan(1e-12);
    }
  });

  it('2D and mixed take psi = atan2(R[3], R[0]) from a general rotation', () => {
    for (let r = 0; r < 10; r++) {
      const R = ypr(2 * Math.PI * rand(), (rand() - 0.5) * 2, (rand() - 0.5) * 2);
      const psi = Math.atan2(R[3], R[0]);
      const [az, el] = randomDirection(rand);
      for (const [type, order] of [['2D', 15], ['mixed', 10]]) {
        const got = applyRotation(rotationBlocks(type, order, R), shBasis(type, order, az, el));
        const want = shBasis(type, order, az + psi, el);
        for (let i = 0; i < want.length; i++) expect(got[i]).toBeCloseTo(want[i], 12);
      }
    }
  });

  it('mixed: equals the 3D rotation restricted to its channels for yaw rotations', () => {
    const R = Rz(1.234);
    const D = dense('3D', 4, R), Dm = dense('mixed', 4, R);
    const map = [0, 1, 2, 3, 4, 8, 9, 15, 16, 24]; // mixed channel -> ACN
    for (let i = 0; i < 10; i++) for (let j = 0; j < 10; j++) expect(Dm[i][j]).toBeCloseTo(D[map[i]][map[j]], 12);
  });

  it('leave W and Z alone and pair the horizontal channels', () => {
    expect(rotationBlocks('2D', 2, Rz(1)).map((b) => b.channels)).toEqual([[1, 2], [3, 4]]);
    expect(rotationBlocks('mixed', 3, Rz(1)).map((b) => b.channels)).toEqual([[1, 3], [4, 5], [6, 7]]);
  });
});

describe('bad rotations', () => {
  it('rejects wrong shapes, non-finite entries, non-orthonormal matrices and reflections', () => {
    expect(() => rotationBlocks('3D', 2, [1, 0, 0])).toThrow(/9 numbers/);
    expect(() => rotationBlocks('3D', 2, /** @type {any} */ (null))).toThrow(/9 numbers/);
    expect(() => rotationBlocks('3D', 2, [NaN, 0, 0, 0, 1, 0, 0, 0, 1])).toThrow(/not finite/);
    expect(() => rotationBlocks('3D', 2, [2, 0, 0, 0, 1, 0, 0, 0, 1])).toThrow(/orthonormal/);
    expect(() => rotationBlocks('3D', 2, [1, 0, 0, 0, 1, 0, 0, 0, -1])).toThrow(/reflection/);
    expect(() => rotationBlocks('3D', 5, Rz(0))).toThrow(/0 to 4/);
  });
});
