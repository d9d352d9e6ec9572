// Hand-built normalised scenes (every field filled, as src/scene/defaults.js would leave them).

/** @returns {import('../../src/scene/types.js').Room} */
export function room(over = {}) {
  return {
    width: 10, length: 8, height: 3,
    listenerStart: { x: 2, y: 2, z: 1.6 }, listenerYaw: 90,
    ...over,
  };
}

/** @returns {import('../../src/scene/types.js').MonoObject} */
export function mono(id, over = {}) {
  return {
    type: 'mono', id, name: `mono ${id}`,
    position: { x: 5, y: 6, z: 1.6 }, gain: 1, nfc: false,
    orientation: { azim: 0, elev: 0 }, directivity: 1, distGain: { a: 1.4, g0: 1 },
    file: `${id}.wav`, url: `https://x.test/${id}.wav`,
    ...over,
  };
}

/** @returns {import('../../src/scene/types.js').ArrayObject} */
export function array4(id, over = {}) {
  return {
    type: 'fourChannelArray', id, name: `array ${id}`,
    center: { x: 7, y: 3, z: 1.6 }, centerDistance: 0.5, rotation: 0,
    directivity: 0.5, gain: 1, nfc: false, distGain: { a: 1.4, g0: 0.1 },
    file: `${id}.ogg`, url: `https://x.test/${id}.ogg`, channelMapping: [0, 1, 2, 3],
    ...over,
  };
}

/** @returns {import('../../src/scene/types.js').Scene} */
export function scene(objects, roomOver = {}) {
  return { room: room(roomOver), objects };
}

export const settings = (over = {}) => ({ type: '3D', order: 3, imageOrder: 2, nfc: true, ...over });
