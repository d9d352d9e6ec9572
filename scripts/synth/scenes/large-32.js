// 32 mono objects in a 16 × 24 × 6 m atrium, reusing the six musical loops: a load test for the
// renderer and above all for image sources (32 × 7 paths at image order 1, × 25 at order 2).
// A third of the objects stand within 0.6 m of a wall or the ceiling, where the direct sound and
// its first image almost coincide. Positions, facings and gains are drawn from a fixed seed.

import { createRng } from '../prng.js';

const LOOPS = ['guitar', 'organ', 'bass', 'drums', 'flute', 'voice'];
const ROOM = { width: 16, length: 24, height: 6 };
const COUNT = 32;
const round2 = (v) => Math.round(v * 100) / 100;

/** @returns {import('./scene-def.js').SceneDef} */
export function large32() {
  const rng = createRng(32);
  const objects = [];
  for (let i = 0; i < COUNT; i++) {
    const loop = LOOPS[i % LOOPS.length];
    const nearWall = i % 3 === 0;
    const position = nearWall ? nearWallPoint(rng, i) : {
      x: rng.range(1, ROOM.width - 1), y: rng.range(6, ROOM.length - 1), z: rng.range(0.8, 3),
    };
    objects.push({
      type: 'mono',
      name: `${loop[0].toUpperCase()}${loop.slice(1)} ${Math.floor(i / LOOPS.length) + 1}`,
      position: { x: round2(position.x), y: round2(position.y), z: round2(position.z) },
      gain: round2(rng.range(0.2, 0.5)),
      NFC: i % 2,
      orientation: { azim: Math.round(rng.range(-180, 180)), elev: Math.round(rng.range(-20, 20)) },
      directivity: [1, 0.8, 0.5, 0.3][i % 4],
      distGain: { a: [1.4, 1.2, 1.0][i % 3], g0: 1 },
      file: `sounds/${loop}.ogg`,
    });
  }
  return {
    name: 'large-32',
    objects: [{ type: 'room', ...ROOM, listenerStart: { x: 8, y: 4, z: 1.7 } }, ...objects],
    recordings: [],
  };
}

// Cycles through the six boundaries; the near coordinate is 0.3–0.6 m from the surface.
function nearWallPoint(rng, i) {
  const gap = rng.range(0.3, 0.6);
  const p = { x: rng.range(1, ROOM.width - 1), y: rng.range(6, ROOM.length - 1), z: rng.range(0.8, 3) };
  const wall = Math.floor(i / 3) % 6;
  if (wall === 0) p.x = gap;
  else if (wall === 1) p.x = ROOM.width - gap;
  else if (wall === 2) p.y = ROOM.length - gap;
  else if (wall === 3) p.z = ROOM.height - gap;
  else if (wall === 4) p.z = gap;
  else p.y = gap; // behind the listener's start
  return p;
}
