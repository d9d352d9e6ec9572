// Independent reference for the NFC tests: Daniel's near-field term evaluated as the finite sum
//   F_n(w, r) = sum_{k=0..n} (n+k)! / ((n-k)! k!) * (-j c / (2 w r))^k
// with complex arithmetic and factorials taken directly (no roots, no factoring).

const C = 343;

function factorial(m) {
  let f = 1;
  for (let i = 2; i <= m; i++) f *= i;
  return f;
}

/** @returns {[number, number]} F_n at angular frequency w */
export function nearFieldTerm(n, r, w) {
  // x = -j c / (2 w r) is purely imaginary: x^k = (-j)^k * m^k.
  const m = C / (2 * w * r);
  let re = 0, im = 0;
  for (let k = 0; k <= n; k++) {
    const a = factorial(n + k) / (factorial(n - k) * factorial(k)) * Math.pow(m, k);
    // (-j)^k cycles 1, -j, -1, j
    const phase = k % 4;
    if (phase === 0) re += a;
    else if (phase === 1) im -= a;
    else if (phase === 2) re -= a;
    else im += a;
  }
  return [re, im];
}

/** F_n(r) / F_n(R) at frequency f (Hz). @returns {[number, number]} */
export function nfcClosedForm(n, r, R, f) {
  const w = 2 * Math.PI * f;
  const [a, b] = nearFieldTerm(n, r, w);
  const [c, d] = nearFieldTerm(n, R, w);
  const dd = c * c + d * d;
  return [(a * c + b * d) / dd, (b * c - a * d) / dd];
}

/** Frequency response of a biquad cascade at f. @returns {[number, number]} */
export function cascadeResponse(sections, f, fs) {
  const w = 2 * Math.PI * f / fs;
  // z^-1 = e^{-jw}
  const c1 = Math.cos(w), s1 = -Math.sin(w), c2 = Math.cos(2 * w), s2 = -Math.sin(2 * w);
  let hr = 1, hi = 0;
  for (const s of sections) {
    const nr = s.b0 + s.b1 * c1 + s.b2 * c2, ni = s.b1 * s1 + s.b2 * s2;
    const dr = 1 + s.a1 * c1 + s.a2 * c2, di = s.a1 * s1 + s.a2 * s2;
    const dd = dr * dr + di * di;
    const tr = (nr * dr + ni * di) / dd, ti = (ni * dr - nr * di) / dd;
    const h = hr * tr - hi * ti;
    hi = hr * ti + hi * tr;
    hr = h;
  }
  return [hr, hi];
}
