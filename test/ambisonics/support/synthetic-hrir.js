// A spherical-head-like HRIR model for decoder tests: each ear hears a smooth pulse whose delay and
// gain depend on the angle to that ear's axis, plus a weaker "pinna" echo whose lag depends on
// elevation. The two ears have different axes, delays and gains, so nothing is left/right symmetric.

const EARS = {
  left: { axis: norm([0.08, 1, 0.03]), t0: 20, dt: 12, g: 0.45 },
  right: { axis: norm([0.04, -1, -0.02]), t0: 20.6, dt: 11.3, g: 0.4 },
};

/** @param {number[]} v */
function norm(v) {
  const n = Math.hypot(...v);
  return v.map((x) => x / n);
}

/**
 * Gaussian pulse of width sigma samples centred at `at`.
 * @param {number} t @param {number} at
 */
function pulse(t, at) {
  const x = (t - at) / 1.1;
  return Math.exp(-0.5 * x * x);
}

/**
 * The model's IR for one ear at a direction.
 * @param {'left'|'right'} ear
 * @param {number} az rad
 * @param {number} el rad
 * @param {number} length taps
 * @returns {Float64Array}
 */
export function modelHrir(ear, az, el, length) {
  const e = EARS[ear];
  const u = [Math.cos(az) * Math.cos(el), Math.sin(az) * Math.cos(el), Math.sin(el)];
  const c = u[0] * e.axis[0] + u[1] * e.axis[1] + u[2] * e.axis[2];
  const delay = e.t0 - e.dt * c;
  const gain = 1 + e.g * c;
  const echo = delay + 4 + 3 * Math.sin(el);
  const h = new Float64Array(length);
  for (let t = 0; t < length; t++) h[t] = gain * pulse(t, delay) + 0.35 * gain * pulse(t, echo);
  return h;
}

/**
 * Near-uniform Fibonacci grid, optionally without directions below minElevation.
 * @param {number} count
 * @param {number} [minElevation] rad
 */
export function fibonacciGrid(count, minElevation = -Math.PI / 2) {
  const az = [], el = [];
  const golden = Math.PI * (3 - Math.sqrt(5));
  for (let i = 0; i < count; i++) {
    const z = 1 - (2 * i + 1) / count;
    const e = Math.asin(z);
    if (e < minElevation) continue;
    az.push(Math.atan2(Math.sin(golden * i), Math.cos(golden * i)));
    el.push(e);
  }
  return { azimuth: Float64Array.from(az), elevation: Float64Array.from(el) };
}

/**
 * HrirSet of the model on a grid.
 * @param {{azimuth: Float64Array, elevation: Float64Array}} grid
 * @param {number} length
 * @param {number} [sampleRate]
 * @returns {import('../../../src/hrtf/types.js').HrirSet}
 */
export function modelSet(grid, length, sampleRate = 48000) {
  const M = grid.azimuth.length;
  const left = new Float32Array(M * length), right = new Float32Array(M * length);
  for (let q = 0; q < M; q++) {
    left.set(modelHrir('left', grid.azimuth[q], grid.elevation[q], length), q * length);
    right.set(modelHrir('right', grid.azimuth[q], grid.elevation[q], length), q * length);
  }
  return {
    sampleRate, length, count: M, azimuth: grid.azimuth, elevation: grid.elevation, radius: 1.4,
    left, right, meta: { title: 'synthetic', license: 'CC0', source: 'test', convention: 'SimpleFreeFieldHRIR' },
  };
}
