// Test-side references written from first principles, independent of src/headtracker/rotation.js:
// Hamilton products, q v q*, Rodrigues' formula, and MrHeadTracker's encoding as its firmware
// states it (design.md §4). Expected values in the tests come from here, never from the program.

export const DEG = Math.PI / 180;

/** Hamilton product of [w, x, y, z] quaternions. */
export function qmul(a, b) {
  return [
    a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
    a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
  ];
}

/** v' = q v q* for a unit quaternion q. */
export function rotateByQuaternion(q, v) {
  const p = qmul(qmul(q, [0, v[0], v[1], v[2]]), [q[0], -q[1], -q[2], -q[3]]);
  return [p[1], p[2], p[3]];
}

/** Unit quaternion of a right-handed rotation by angle (rad) about a unit axis. */
export function axisAngleQuaternion(axis, angle) {
  const n = Math.hypot(...axis);
  const s = Math.sin(angle / 2) / n;
  return [Math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s];
}

/** Rodrigues: v rotated right-handedly by angle about the unit axis k. */
export function rodrigues(k, angle, v) {
  const c = Math.cos(angle), s = Math.sin(angle);
  const kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  const cross = [k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]];
  return [0, 1, 2].map((i) => v[i] * c + cross[i] * s + k[i] * kv * (1 - c));
}

/** Row-major matrix times vector. */
export function mv(m, v) {
  return [0, 1, 2].map((i) => m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2]);
}

/** Transposed (row-major) matrix times vector: Rᵀv. */
export function mtv(m, v) {
  return [0, 1, 2].map((i) => m[i] * v[0] + m[3 + i] * v[1] + m[6 + i] * v[2]);
}

/**
 * Images of the head axes under the intrinsic yaw-pitch-roll rotation, built by rotating the
 * frame step by step (yaw about z, pitch about the new y, roll about the newest x).
 * @returns {{front:number[], left:number[], up:number[]}}
 */
export function yprAxes(yaw, pitch, roll) {
  let x = [1, 0, 0], y = [0, 1, 0], z = [0, 0, 1];
  const step = (axis, a) => { x = rodrigues(axis, a, x); y = rodrigues(axis, a, y); z = rodrigues(axis, a, z); };
  step([0, 0, 1], yaw);
  step(y, pitch);
  step(x, roll);
  return { front: x, left: y, up: z };
}

/** Row-major matrix whose columns are the given axes. */
export function fromColumns(a, b, c) {
  return [a[0], b[0], c[0], a[1], b[1], c[1], a[2], b[2], c[2]];
}

/** Angle (rad) between two rotation matrices: acos((tr(AᵀB) − 1)/2). */
export function rotationDistance(A, B) {
  let tr = 0;
  for (let k = 0; k < 9; k++) tr += A[k] * B[k];
  return Math.acos(Math.max(-1, Math.min(1, (tr - 1) / 2)));
}

export function azimuthDeg(v) { return Math.atan2(v[1], v[0]) / DEG; }
export function elevationDeg(v) { return Math.atan2(v[2], Math.hypot(v[0], v[1])) / DEG; }

/** MrHeadTracker's 14-bit YPR value of an angle in degrees (firmware: (rad + π)·16384/2π, truncated). */
export function yprValue(deg) { return Math.floor(((deg + 180) * 16384) / 360); }
/** Its 14-bit quaternion component value (firmware: 8191·(q + 1), truncated). */
export function quatValue(q) { return Math.floor(8191 * (q + 1)); }

/** The two Control Changes of component i, in the firmware's order: LSB (CC 48+i) then MSB (CC 16+i). */
export function pair(i, v) {
  return [[48 + i, v % 128], [16 + i, Math.floor(v / 128)]];
}

/** Deterministic uniform [0, 1) (Park–Miller), so failures reproduce. */
export function seeded(seed = 12345) {
  let s = seed;
  return () => { s = (s * 16807) % 2147483647; return (s - 1) / 2147483646; };
}

/** Standard normal from a uniform source (Box–Muller). */
export function gaussian(rand) {
  return Math.sqrt(-2 * Math.log(1 - rand())) * Math.cos(2 * Math.PI * rand());
}
