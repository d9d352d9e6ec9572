// Every value a scene file may leave out, in one place. The validator copies these into the
// normalised Scene, so nothing downstream ever checks for a missing field; docs/scene-format.md
// lists the same numbers for users.

/**
 * @template T
 * @param {T} value
 * @returns {Readonly<T>}
 */
function deepFreeze(value) {
  if (value && typeof value === 'object') {
    for (const child of Object.values(value)) deepFreeze(child);
    Object.freeze(value);
  }
  return value;
}

/**
 * Scene defaults. Angles in world degrees (azimuth counter-clockwise from +x), lengths in metres,
 * gains linear.
 * - `earHeight`: listener z and the z of every object that gives none (docs/conventions.md).
 * - `room.listenerYaw` 90°: the listener starts facing +y, "up" on the canvas.
 * - `mono`: omnidirectional (γ = 1, eq. 5) with the paper's default distance law α = 1.4 and
 *   g0 = 1, i.e. the gain stays 1 close up (§V-B, Fig. 3).
 * - `fourChannelArray`: cardioid capsules (γ = 0.5); g0 = 0 makes a speaker fade out as the
 *   listener walks into it, because an array samples the sound field rather than being a source
 *   (Fig. 3, dashed). Speaker k is fed by file channel k (0-based k−1 here).
 */
export const SCENE_DEFAULTS = deepFreeze({
  earHeight: 1.6,
  room: {
    listenerYaw: 90,
  },
  mono: {
    gain: 1,
    nfc: false,
    orientation: { azim: 0, elev: 0 },
    directivity: 1,
    distGain: { a: 1.4, g0: 1 },
  },
  fourChannelArray: {
    gain: 1,
    nfc: false,
    rotation: 0,
    directivity: 0.5,
    distGain: { a: 1.4, g0: 0 },
    centerDistance: 0.5,
    channelMapping: /** @type {[number, number, number, number]} */ ([0, 1, 2, 3]),
  },
});
