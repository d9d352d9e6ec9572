// Warnings for sound sources outside the room. They still render, but the image sources of
// eqs. (6)–(7) assume every source is inside the box, and the canvas cannot show them.

import { arraySpeakerLayout } from './array-geometry.js';
import { outsideRoom } from './inside-room.js';

/**
 * @param {import('./report.js').Report} report
 * @param {import('./types.js').Room} room
 * @param {import('./types.js').SceneObject[]} objects
 * @param {string[]} paths  where each object is in the file
 */
export function checkPlacement(report, room, objects, paths) {
  objects.forEach((object, i) => {
    if (object.type === 'mono') {
      const outside = outsideRoom(room, object.position);
      if (outside) report.warning(`${paths[i]}.position`, `"${object.name}" is outside the room: ${outside}`);
      return;
    }
    const speakers = arraySpeakerLayout(object.center, object.centerDistance, object.rotation);
    const outside = speakers
      .map((speaker, k) => ({ k: k + 1, issue: outsideRoom(room, speaker.position) }))
      .filter((s) => s.issue !== null);
    if (outside.length > 0) {
      const which = outside.map((s) => `speaker${s.k} (${s.issue})`).join('; ');
      report.warning(`${paths[i]}.center`, `${outside.length} of the 4 speakers of "${object.name}" ` +
        `(${object.centerDistance} m from the center) are outside the room: ${which}`);
    }
  });
}
