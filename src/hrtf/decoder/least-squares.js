// The regularised, weighted least-squares projector of the MagLS fit:
// P = (Y^T W Y + lambda I)^-1 Y^T W, so that c = P h minimises sum_q w_q |Y_q c - h_q|^2 + lambda |c|^2.
// Y is real, so one real K x M matrix serves both real and imaginary parts of every frequency bin.

/**
 * @param {Float64Array} Y  M x K row-major
 * @param {Float64Array} w  M quadrature weights
 * @param {number} K
 * @param {number} relativeLambda  Tikhonov lambda as a fraction of the mean diagonal of Y^T W Y
 * @returns {Float64Array} K x M row-major
 */
export function leastSquaresProjector(Y, w, K, relativeLambda) {
  const M = w.length;
  const A = new Float64Array(K * K);
  for (let q = 0; q < M; q++) {
    const wq = w[q];
    if (wq === 0) continue;
    for (let i = 0; i < K; i++) {
      const yi = wq * Y[q * K + i];
      for (let j = 0; j <= i; j++) A[i * K + j] += yi * Y[q * K + j];
    }
  }
  let trace = 0;
  for (let i = 0; i < K; i++) trace += A[i * K + i];
  const lambda = relativeLambda * (trace > 0 ? trace / K : 1);
  for (let i = 0; i < K; i++) {
    for (let j = 0; j < i; j++) A[j * K + i] = A[i * K + j];
    A[i * K + i] += lambda;
  }
  const Lc = cholesky(A, K);
  const P = new Float64Array(K * M);
  const col = new Float64Array(K);
  for (let q = 0; q < M; q++) {
    for (let i = 0; i < K; i++) col[i] = w[q] * Y[q * K + i];
    choleskySolve(Lc, K, col);
    for (let i = 0; i < K; i++) P[i * M + q] = col[i];
  }
  return P;
}

/**
 * @param {Float64Array} A  K x K symmetric positive definite
 * @param {number} K
 * @returns {Float64Array} lower factor
 */
function cholesky(A, K) {
  const L = new Float64Array(K * K);
  for (let j = 0; j < K; j++) {
    let d = A[j * K + j];
    for (let k = 0; k < j; k++) d -= L[j * K + k] * L[j * K + k];
    if (!(d > 0)) throw new RangeError('least-squares system is singular: increase the regularisation');
    d = Math.sqrt(d);
    L[j * K + j] = d;
    for (let i = j + 1; i < K; i++) {
      let s = A[i * K + j];
      for (let k = 0; k < j; k++) s -= L[i * K + k] * L[j * K + k];
      L[i * K + j] = s / d;
    }
  }
  return L;
}

/**
 * Solves L L^T x = b in place.
 * @param {Float64Array} L
 * @param {number} K
 * @param {Float64Array} b
 */
function choleskySolve(L, K, b) {
  for (let i = 0; i < K; i++) {
    for (let k = 0; k < i; k++) b[i] -= L[i * K + k] * b[k];
    b[i] /= L[i * K + i];
  }
  for (let i = K - 1; i >= 0; i--) {
    for (let k = i + 1; k < K; k++) b[i] -= L[k * K + i] * b[k];
    b[i] /= L[i * K + i];
  }
}
