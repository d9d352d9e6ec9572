// The paper's Fig. 2 made valid: the duplicated "center" key is dropped and the key broken across a
// line ("\n speaker3") is joined. Everything else is as printed, including the fields it leaves to
// the defaults (the noise source's directivity, the array's gain and distance gain). The printed
// "sounds/noise.wav" becomes an OGG like every other demo file.
// The figure does not say what the Oktava array recorded; ours "recorded" a trio standing round it
// (guitar, flute, bass: not themselves objects of the scene), simulated by cardioid-array.js.

/** @returns {import('./scene-def.js').SceneDef} */
export function paperFig2() {
  const oktava = { center: { x: 4, y: 4 }, centerDistance: 0.5, rotation: 0 };
  return {
    name: 'paper-fig2',
    objects: [
      { type: 'room', width: 4.5, length: 5.5, height: 4, listenerStart: { x: 2, y: 1 } },
      {
        type: 'mono', name: 'Noise', position: { x: 1, y: 1, z: 1 }, gain: 0.8, NFC: 1,
        orientation: { azim: 90, elev: -45 }, distGain: { a: 1.4, g0: 1 }, file: 'sounds/noise.ogg',
      },
      {
        type: 'fourChannelArray', name: 'Oktava', center: oktava.center, centerDistance: oktava.centerDistance,
        directivity: 0.5, file: 'sounds/oktava1.ogg',
        channelMapping: { speaker1: 1, speaker2: 2, speaker3: 3, speaker4: 4 },
      },
    ],
    recordings: [{
      file: 'sounds/oktava1.ogg',
      array: oktava,
      channelOrder: [1, 2, 3, 4],
      sources: [
        { loop: 'guitar', position: { x: 3.1, y: 4.9, z: 1.2 }, gain: 1, directivity: 0.7, orientation: { azim: -45, elev: 0 } },
        { loop: 'flute', position: { x: 3.2, y: 3.1, z: 1.6 }, gain: 0.8, directivity: 0.6, orientation: { azim: 45, elev: 0 } },
        { loop: 'bass', position: { x: 4.3, y: 5.1, z: 0.6 }, gain: 1, directivity: 1 },
      ],
    }],
  };
}
