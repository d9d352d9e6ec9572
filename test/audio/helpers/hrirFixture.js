// A synthetic HRIR set with known physics, written for the tests: each ear is a single tap whose
// delay follows the spherical-head path difference (Woodworth-like, a = 8.75 cm) and whose gain
// is larger on the ipsilateral side. Real decoder design (src/hrtf/design.js) runs on it, and the
// tests only rely on the physics: a source on the left is louder and earlier in the left ear.
// Azimuths stay off +-180 deg: pi rounded to float32 is just above pi, which the packer rejects.

const A = 0.0875;
const C = 343;

/**
 * @param {number} [sampleRate]
 * @returns {import('../../../src/hrtf/types.js').HrirSet}
 */
export function sphericalHeadHrirs(sampleRate = 48000) {
  const az = [];
  const el = [];
  for (let e = -80; e <= 80; e += 10) {
    const step = e === 0 ? 5 : 10;
    for (let a = -180 + step / 2; a < 180; a += step) { az.push((a * Math.PI) / 180); el.push((e * Math.PI) / 180); }
  }
  // Poles a hair inside +-90 deg for the same float32 reason.
  az.push(0, 0); el.push(Math.PI / 2 - 1e-6, -Math.PI / 2 + 1e-6);
  const count = az.length;
  const length = 64;
  const left = new Float32Array(count * length);
  const right = new Float32Array(count * length);
  for (let d = 0; d < count; d++) {
    const uy = Math.sin(az[d]) * Math.cos(el[d]);
    for (const [ear, sign] of [[left, 1], [right, -1]]) {
      const cosToEar = sign * uy;
      const gain = 0.55 + 0.45 * cosToEar;
      const extra = (A / C) * (1 - cosToEar) * sampleRate;
      const tap = 8 + Math.round(extra);
      ear[d * length + tap] = gain;
    }
  }
  return {
    sampleRate, length, count, azimuth: Float64Array.from(az), elevation: Float64Array.from(el),
    radius: 1.5, left, right,
    meta: { title: 'test spherical head', license: 'CC0', source: 'test', convention: 'synthetic' },
  };
}
