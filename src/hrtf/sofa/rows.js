// SOFA stores a per-measurement quantity either once (I×C, "same for all") or per measurement (M×C).
// This expands both into M rows so the code that uses them never branches on the shape again.

import { HrtfError } from './HrtfError.js';

/**
 * @param {{shape:number[], data:Float64Array}} ds
 * @param {number} M   measurements
 * @param {number} C   columns per row
 * @param {string} variable  for messages
 * @returns {Float64Array}  M*C, row-major
 */
export function expandRows(ds, M, C, variable) {
  const { shape, data } = ds;
  const rows = shape.length === 1 ? (shape[0] === C ? 1 : -1) : shape.length === 2 && shape[1] === C ? shape[0] : -1;
  if (rows !== 1 && rows !== M) {
    throw new HrtfError(`${variable} has shape ${shape.join('×')}; expected 1×${C} or ${M}×${C}`);
  }
  if (rows === M) return data;
  const out = new Float64Array(M * C);
  for (let m = 0; m < M; m++) out.set(data.subarray(0, C), m * C);
  return out;
}
