// A 20 × 30 × 10 m hall with a six-piece band on a stage at the far end, and two arrays that
// "recorded" exactly those six sources (cardioid-array.js): a main array at the stage edge and a
// wider room array in the audience, turned 45° and with its channels stored out of order to
// exercise channelMapping.

const STAGE = [
  { name: 'Drums', loop: 'drums', position: { x: 10, y: 26.5, z: 1.0 }, gain: 0.8, NFC: 0, orientation: { azim: -90, elev: 0 }, directivity: 0.8, distGain: { a: 1.4, g0: 1 } },
  { name: 'Bass', loop: 'bass', position: { x: 6.5, y: 25.5, z: 0.8 }, gain: 0.9, NFC: 0, orientation: { azim: -70, elev: 0 }, directivity: 0.9, distGain: { a: 1.2, g0: 1 } },
  { name: 'Guitar', loop: 'guitar', position: { x: 13.5, y: 24.5, z: 1.2 }, gain: 0.9, NFC: 1, orientation: { azim: -120, elev: 0 }, directivity: 0.5, distGain: { a: 1.4, g0: 1 } },
  { name: 'Organ', loop: 'organ', position: { x: 4, y: 27.5, z: 2.0 }, gain: 0.6, NFC: 0, orientation: { azim: -45, elev: 10 }, directivity: 0.7, distGain: { a: 1.0, g0: 1 } },
  { name: 'Flute', loop: 'flute', position: { x: 8, y: 23.5, z: 1.6 }, gain: 0.7, NFC: 1, orientation: { azim: -80, elev: -10 }, directivity: 0.6, distGain: { a: 1.4, g0: 1 } },
  { name: 'Voice', loop: 'voice', position: { x: 11.5, y: 22.5, z: 1.7 }, gain: 1, NFC: 1, orientation: { azim: -100, elev: 0 }, directivity: 0.5, distGain: { a: 1.6, g0: 0.8 } },
];

const MAIN = { center: { x: 10, y: 21, z: 3 }, centerDistance: 0.5, rotation: 0 };
const ROOM = { center: { x: 10, y: 14, z: 4 }, centerDistance: 1, rotation: 45 };
// File channel c+1 holds speaker ROOM_ORDER[c]; channelMapping is its inverse.
const ROOM_ORDER = [3, 4, 1, 2];

/** @returns {import('./scene-def.js').SceneDef} */
export function ensembleHall() {
  const recorded = STAGE.map(({ loop, position, gain, directivity, orientation }) => ({ loop, position, gain, directivity, orientation }));
  return {
    name: 'ensemble-hall',
    objects: [
      { type: 'room', width: 20, length: 30, height: 10, listenerStart: { x: 10, y: 10 } },
      ...STAGE.map((s) => ({
        type: 'mono', name: s.name, position: s.position, gain: s.gain, NFC: s.NFC, orientation: s.orientation,
        directivity: s.directivity, distGain: s.distGain, file: `sounds/${s.loop}.ogg`,
      })),
      {
        type: 'fourChannelArray', name: 'Main array', center: MAIN.center, centerDistance: MAIN.centerDistance,
        directivity: 0.5, gain: 0.6, distGain: { a: 1.4, g0: 0.2 }, file: 'sounds/hall-main-array.ogg',
        channelMapping: { speaker1: 1, speaker2: 2, speaker3: 3, speaker4: 4 },
      },
      {
        type: 'fourChannelArray', name: 'Room array', center: ROOM.center, centerDistance: ROOM.centerDistance,
        orientation: { azim: ROOM.rotation }, directivity: 0.5, gain: 0.5, distGain: { a: 1.4, g0: 0.2 },
        file: 'sounds/hall-room-array.ogg', channelMapping: inverseMapping(ROOM_ORDER),
      },
    ],
    recordings: [
      { file: 'sounds/hall-main-array.ogg', array: MAIN, channelOrder: [1, 2, 3, 4], sources: recorded },
      { file: 'sounds/hall-room-array.ogg', array: ROOM, channelOrder: ROOM_ORDER, sources: recorded },
    ],
  };
}

function inverseMapping(order) {
  /** @type {Record<string, number>} */
  const mapping = {};
  for (let k = 1; k <= 4; k++) mapping[`speaker${k}`] = order.indexOf(k) + 1;
  return mapping;
}
