// Where the four speakers of a fourChannelArray sit (docs/conventions.md): speaker k (1..4) at
// center + centerDistance·u_k, u_k the horizontal unit vector at world azimuth rotation + 90°·(k−1),
// facing along u_k, away from the centre.

/**
 * @param {number} degrees
 * @returns {{x:number, y:number}}
 */
function horizontalUnit(degrees) {
  // Quarter turns are exact so a capsule meant to sit on a wall is not reported outside it.
  const quarter = degrees / 90;
  if (Number.isInteger(quarter)) {
    const k = ((quarter % 4) + 4) % 4;
    return [{ x: 1, y: 0 }, { x: 0, y: 1 }, { x: -1, y: 0 }, { x: 0, y: -1 }][k];
  }
  const rad = (degrees * Math.PI) / 180;
  return { x: Math.cos(rad), y: Math.sin(rad) };
}

/**
 * @param {import('./types.js').Vec3} center
 * @param {number} centerDistance  m
 * @param {number} rotation        world degrees
 * @returns {{position: import('./types.js').Vec3, facing: import('./types.js').Vec3}[]} speakers 1..4 in order
 */
export function arraySpeakerLayout(center, centerDistance, rotation) {
  return [0, 1, 2, 3].map((k) => {
    const u = horizontalUnit(rotation + 90 * k);
    return {
      position: { x: center.x + centerDistance * u.x, y: center.y + centerDistance * u.y, z: center.z },
      facing: { x: u.x, y: u.y, z: 0 },
    };
  });
}
