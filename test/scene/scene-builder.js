// A small valid scene to mutate in tests: room 6 x 8 x 3 m, one mono object, one array, each with
// every field written out so a test can delete or break exactly one of them.

export function validSceneValue() {
  return [
    { type: 'room', width: 6, length: 8, height: 3, listenerStart: { x: 3, y: 1, z: 1.7 } },
    {
      type: 'mono', name: 'Violin', position: { x: 2, y: 5, z: 1.2 }, gain: 0.5, NFC: 0,
      orientation: { azim: -90, elev: 10 }, directivity: 0.7, distGain: { a: 1.2, g0: 0.8 }, file: 'sounds/violin.wav',
    },
    {
      type: 'fourChannelArray', name: 'Main', center: { x: 3, y: 4, z: 2 }, centerDistance: 0.3,
      orientation: { azim: 45 }, directivity: 0.4, gain: 0.9, NFC: true, distGain: { a: 2, g0: 0.1 },
      file: 'sounds/main.wav', channelMapping: { speaker1: 2, speaker2: 1, speaker3: 4, speaker4: 3 },
    },
  ];
}

/** @param {unknown} value */
export function toText(value) {
  return JSON.stringify(value, null, 2);
}
