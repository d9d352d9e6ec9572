// Rate ratios as reduced fractions: the polyphase resampler needs exact integer arithmetic on
// output positions, which floating-point ratios (44100/48000) cannot give.

/**
 * Greatest common divisor of two non-negative integers (Euclid).
 * @param {number} a
 * @param {number} b
 * @returns {number}
 */
export function gcd(a, b) {
  let x = Math.abs(a);
  let y = Math.abs(b);
  while (y !== 0) {
    const t = x % y;
    x = y;
    y = t;
  }
  return x;
}

/**
 * to/from reduced: output sample k sits at input position k*down/up.
 * @param {number} fromRate  positive integer
 * @param {number} toRate    positive integer
 * @returns {{up:number, down:number}}
 */
export function reducedRatio(fromRate, toRate) {
  const g = gcd(fromRate, toRate);
  return { up: toRate / g, down: fromRate / g };
}
