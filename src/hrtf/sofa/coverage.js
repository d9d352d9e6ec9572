// How much of the sphere a set covers. Sets without a bottom cap (MIT KEMAR stops at −40°) make a
// 3D decoder guess below the head; the CLI and UI say so instead of letting users find out by ear.

/** A set whose lowest direction is above this has no bottom cap. */
export const BOTTOM_CAP_ELEVATION_DEG = -60;

/**
 * @param {import('../types.js').HrirSet} set
 * @returns {{minElevationDeg:number, maxElevationDeg:number, bottomCapMissing:boolean, topCapMissing:boolean}}
 */
export function elevationCoverage(set) {
  let min = Infinity;
  let max = -Infinity;
  for (const e of set.elevation) {
    if (e < min) min = e;
    if (e > max) max = e;
  }
  const minDeg = (min * 180) / Math.PI;
  const maxDeg = (max * 180) / Math.PI;
  return {
    minElevationDeg: minDeg,
    maxElevationDeg: maxDeg,
    bottomCapMissing: minDeg > BOTTOM_CAP_ELEVATION_DEG,
    topCapMissing: maxDeg < -BOTTOM_CAP_ELEVATION_DEG,
  };
}
