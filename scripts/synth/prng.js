// Seeded pseudo-random numbers, identical bit for bit on every JavaScript engine: only 32-bit
// integer arithmetic (Math.imul, shifts) until the final scaling, which is exact in a double.
// Generator: xoshiro128** (Blackman & Vigna), seeded through splitmix32 so nearby seeds diverge.

/**
 * @typedef {object} Rng
 * @property {() => number} uint32    next raw 32-bit output
 * @property {() => number} uniform   in [0, 1), 2^-32 resolution
 * @property {(lo:number, hi:number) => number} range  in [lo, hi)
 * @property {() => number} normal    standard normal (Box–Muller)
 */

/**
 * @param {number} seed  any integer; only its low 32 bits matter
 * @returns {Rng}
 */
export function createRng(seed) {
  if (!Number.isFinite(seed)) throw new Error(`createRng: seed must be a finite number, got ${seed}`);
  let sm = seed >>> 0;
  const splitmix = () => {
    sm = (sm + 0x9e3779b9) >>> 0;
    let z = sm;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
    return (z ^ (z >>> 16)) >>> 0;
  };
  let a = splitmix();
  let b = splitmix();
  let c = splitmix();
  let d = splitmix();
  if ((a | b | c | d) === 0) a = 1; // the all-zero state is a fixed point

  const rotl = (x, k) => (x << k) | (x >>> (32 - k));
  const uint32 = () => {
    const result = Math.imul(rotl(Math.imul(b, 5), 7), 9) >>> 0;
    const t = b << 9;
    c ^= a; d ^= b; b ^= c; a ^= d;
    c ^= t;
    d = rotl(d, 11);
    return result;
  };
  const uniform = () => uint32() / 4294967296;
  const normal = () => {
    // 1 - u keeps the logarithm's argument in (0, 1].
    const u = 1 - uniform();
    const v = uniform();
    return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
  };
  return { uint32, uniform, range: (lo, hi) => lo + (hi - lo) * uniform(), normal };
}
