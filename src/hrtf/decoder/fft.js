// A small iterative radix-2 FFT (decimation in time) on split real/imaginary arrays. The decoder
// design transforms a few thousand short HRIRs once, so clarity beats a tuned real-input FFT.

/** @type {Map<number, {cos: Float64Array, sin: Float64Array, rev: Uint32Array}>} */
const tables = new Map();

/**
 * @param {number} n
 */
function tablesFor(n) {
  let t = tables.get(n);
  if (t) return t;
  const cos = new Float64Array(n / 2);
  const sin = new Float64Array(n / 2);
  for (let k = 0; k < n / 2; k++) {
    cos[k] = Math.cos((2 * Math.PI * k) / n);
    sin[k] = Math.sin((2 * Math.PI * k) / n);
  }
  const rev = new Uint32Array(n);
  const bits = Math.log2(n);
  for (let i = 0; i < n; i++) {
    let r = 0;
    for (let b = 0; b < bits; b++) r |= ((i >> b) & 1) << (bits - 1 - b);
    rev[i] = r;
  }
  t = { cos, sin, rev };
  tables.set(n, t);
  return t;
}

/**
 * @param {number} n
 * @returns {boolean}
 */
export function isPowerOfTwo(n) {
  return Number.isInteger(n) && n >= 1 && (n & (n - 1)) === 0;
}

/**
 * Smallest power of two >= n.
 * @param {number} n
 * @returns {number}
 */
export function nextPowerOfTwo(n) {
  let p = 1;
  while (p < n) p *= 2;
  return p;
}

/**
 * In-place complex FFT, X[k] = sum_t x[t] e^{-2 pi i k t / n}; inverse = true gives the inverse
 * including the 1/n.
 * @param {Float64Array} re
 * @param {Float64Array} im
 * @param {boolean} [inverse]
 */
export function fft(re, im, inverse = false) {
  const n = re.length;
  if (!isPowerOfTwo(n) || im.length !== n) {
    throw new RangeError(`FFT needs two arrays of the same power-of-two length, got ${re.length} and ${im.length}`);
  }
  const { cos, sin, rev } = tablesFor(n);
  for (let i = 0; i < n; i++) {
    const j = rev[i];
    if (j > i) {
      let t = re[i]; re[i] = re[j]; re[j] = t;
      t = im[i]; im[i] = im[j]; im[j] = t;
    }
  }
  const sign = inverse ? 1 : -1;
  for (let size = 2; size <= n; size *= 2) {
    const half = size / 2;
    const stride = n / size;
    for (let start = 0; start < n; start += size) {
      for (let k = 0; k < half; k++) {
        const wr = cos[k * stride];
        const wi = sign * sin[k * stride];
        const a = start + k;
        const b = a + half;
        const tr = wr * re[b] - wi * im[b];
        const ti = wr * im[b] + wi * re[b];
        re[b] = re[a] - tr; im[b] = im[a] - ti;
        re[a] += tr; im[a] += ti;
      }
    }
  }
  if (inverse) {
    for (let i = 0; i < n; i++) { re[i] /= n; im[i] /= n; }
  }
}

/**
 * Spectrum bins 0..n/2 of a real signal zero-padded (or truncated) to n.
 * @param {ArrayLike<number>} x
 * @param {number} n  power of two
 * @returns {{re: Float64Array, im: Float64Array}}  length n/2 + 1
 */
export function realSpectrum(x, n) {
  const re = new Float64Array(n);
  const im = new Float64Array(n);
  const len = Math.min(n, x.length);
  for (let i = 0; i < len; i++) re[i] = x[i];
  fft(re, im);
  return { re: re.slice(0, n / 2 + 1), im: im.slice(0, n / 2 + 1) };
}

/**
 * Real signal of length n from its bins 0..n/2 (Hermitian symmetry supplies the rest; the
 * imaginary parts of DC and Nyquist are ignored, as a real signal has none).
 * @param {ArrayLike<number>} re  length n/2 + 1
 * @param {ArrayLike<number>} im
 * @param {number} n
 * @returns {Float64Array}
 */
export function realSignal(re, im, n) {
  const half = n / 2;
  if (re.length !== half + 1 || im.length !== half + 1) {
    throw new RangeError(`need ${half + 1} bins for n = ${n}, got ${re.length} and ${im.length}`);
  }
  const fr = new Float64Array(n);
  const fi = new Float64Array(n);
  fr[0] = re[0];
  fr[half] = re[half];
  for (let k = 1; k < half; k++) {
    fr[k] = re[k]; fi[k] = im[k];
    fr[n - k] = re[k]; fi[n - k] = -im[k];
  }
  fft(fr, fi, true);
  return fr;
}
