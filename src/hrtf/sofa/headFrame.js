// SOFA gives source positions in the file's global frame and says where the head looks
// (ListenerView) and which way is up (ListenerUp). Our HrirSet is in the head frame (x front,
// y left, z up), so each source vector is projected on the head's axes. For the usual
// view +x / up +z this is the identity and the data pass through untouched.

import { HrtfError } from './HrtfError.js';

const EPS = 1e-9;

/**
 * @param {Float64Array} rel   M*3 source vectors relative to the listener, global frame
 * @param {Float64Array} view  M*3 ListenerView vectors (Cartesian)
 * @param {Float64Array} up    M*3 ListenerUp vectors (Cartesian)
 * @returns {{vectors: Float64Array, rotated: boolean}}  head-frame vectors, and whether any row needed a rotation
 */
export function toHeadFrame(rel, view, up) {
  const out = new Float64Array(rel.length);
  let rotated = false;
  for (let i = 0; i < rel.length; i += 3) {
    const fx = view.subarray(i, i + 3);
    const fu = up.subarray(i, i + 3);
    const nf = Math.hypot(fx[0], fx[1], fx[2]);
    if (!(nf > EPS) || !Number.isFinite(nf)) throw new HrtfError(`ListenerView of measurement ${i / 3} is not a usable direction`);
    const x = [fx[0] / nf, fx[1] / nf, fx[2] / nf];
    // Up is re-orthogonalised against view: files round their vectors, and only its tilt matters.
    const d = fu[0] * x[0] + fu[1] * x[1] + fu[2] * x[2];
    const zr = [fu[0] - d * x[0], fu[1] - d * x[1], fu[2] - d * x[2]];
    const nz = Math.hypot(zr[0], zr[1], zr[2]);
    if (!(nz > EPS) || !Number.isFinite(nz)) throw new HrtfError(`ListenerUp of measurement ${i / 3} is parallel to ListenerView (or zero)`);
    const z = [zr[0] / nz, zr[1] / nz, zr[2] / nz];
    const y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]];
    if (Math.abs(x[0] - 1) > EPS || Math.abs(z[2] - 1) > EPS) rotated = true;
    const [px, py, pz] = [rel[i], rel[i + 1], rel[i + 2]];
    out[i] = px * x[0] + py * x[1] + pz * x[2];
    out[i + 1] = px * y[0] + py * y[1] + pz * y[2];
    out[i + 2] = px * z[0] + py * z[1] + pz * z[2];
  }
  return { vectors: rotated ? out : rel, rotated };
}
