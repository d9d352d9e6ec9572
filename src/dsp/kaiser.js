// Kaiser window and the Kaiser design formulas (Kaiser 1974, as given by Oppenheim & Schafer,
// "Discrete-Time Signal Processing", §7.5.3).

/**
 * Zeroth-order modified Bessel function of the first kind, I0(x), by its power series.
 * The terms ((x/2)^k / k!)^2 decrease monotonically once k > x/2 and the series converges for all x;
 * for the beta values a window uses (< 20) fifty terms are far more than double precision needs.
 * @param {number} x
 * @returns {number}
 */
export function besselI0(x) {
  const q = (x * x) / 4;
  let term = 1;
  let sum = 1;
  for (let k = 1; k < 200; k++) {
    term *= q / (k * k);
    sum += term;
    if (term < sum * 1e-17) break;
  }
  return sum;
}

/**
 * Kaiser window evaluated at a continuous position u in [-1, 1] (0 outside), u = 0 at the centre.
 * @param {number} u
 * @param {number} beta
 * @returns {number}
 */
export function kaiserWindow(u, beta) {
  if (u <= -1 || u >= 1) return 0;
  return besselI0(beta * Math.sqrt(1 - u * u)) / besselI0(beta);
}

/**
 * Shape parameter beta for a stop-band attenuation of `attenuationDb` dB.
 * @param {number} attenuationDb
 * @returns {number}
 */
export function kaiserBeta(attenuationDb) {
  const a = attenuationDb;
  if (a > 50) return 0.1102 * (a - 8.7);
  if (a >= 21) return 0.5842 * Math.pow(a - 21, 0.4) + 0.07886 * (a - 21);
  return 0;
}

/**
 * Length in seconds of a Kaiser-windowed low-pass with transition width `transitionHz`
 * (N/fs = (A - 7.95) / (2.285 * 2*pi * df)).
 * @param {number} attenuationDb
 * @param {number} transitionHz
 * @returns {number}
 */
export function kaiserDurationSeconds(attenuationDb, transitionHz) {
  return (attenuationDb - 7.95) / (2.285 * 2 * Math.PI * transitionHz);
}
