// Shapes shared by the acoustics core, the render plan and the audio engine.

/** @typedef {import('../scene/types.js').Vec3} Vec3 */

/**
 * Listener pose. Angles in radians (degrees exist only in files and the UI).
 * yaw = world azimuth of the view direction (pi/2 faces +y); pitch positive = nose DOWN
 * (right-handed head frame, y left); R_head = Rz(yaw) Ry(pitch) Rx(roll).
 * @typedef {{x:number, y:number, z:number, yaw:number, pitch:number, roll:number}} Pose
 */

/**
 * @typedef {'3D'|'2D'|'mixed'} AmbiType
 */

/**
 * @typedef {object} RenderSettings
 * @property {AmbiType} type
 * @property {number} order         3D 0..4, 2D 0..15, mixed 1..10
 * @property {0|1|2} imageOrder
 * @property {boolean} nfc          global switch; NFC runs only on objects that ask for it
 * @property {'worklet'|'nodes'} [encoder]  Ambisonics encoder: one AudioWorklet per path set, or a
 *   GainNode per path and channel; default 'worklet' where the realm has AudioWorkletNode
 *   (src/plan/settings.js defaultEncoder)
 */

/**
 * One virtual loudspeaker: a mono object, or one capsule of a four-channel array.
 * @typedef {object} VirtualSpeaker
 * @property {string} id            `${objectId}` for mono, `${objectId}.s${k}` for array speaker k (1..4)
 * @property {string} objectId
 * @property {string} name
 * @property {number} bufferIndex   index into RenderPlan.buffers
 * @property {number} channel       0-based channel of that buffer
 * @property {Vec3} position
 * @property {Vec3} facing          unit vector, world frame
 * @property {number} gain          object gain x array intensity normalisation
 * @property {number} directivity   gamma
 * @property {{a:number, g0:number}} distGain
 * @property {boolean} nfc          object asks for NFC (the plan ANDs it with settings.nfc)
 */

/**
 * One propagation path: the direct sound of a speaker or one of its image sources.
 * @typedef {object} PathPlan
 * @property {string} id
 * @property {number} speakerIndex
 * @property {0|1|2} order          reflection order (0 = direct)
 * @property {string[]} walls       walls hit, in order: 'x0','x1','y0','y1','z0','z1' (x0 is the plane x = 0)
 * @property {Vec3} position        image-source position (= speaker position for order 0)
 * @property {Vec3} facing          mirrored facing direction
 * @property {number|null} lowpassHz  reflection low-pass cut-off; null on direct paths
 * @property {boolean} nfc          NFC filters are built for this path
 */

/**
 * @typedef {object} RenderPlan
 * @property {RenderSettings} settings
 * @property {number} channels      Ambisonics channels of the type/order
 * @property {import('../scene/types.js').Room} room
 * @property {{url:string, channels:number}[]} buffers  one per distinct file
 * @property {VirtualSpeaker[]} speakers
 * @property {PathPlan[]} paths
 * @property {number} maxDelay      seconds: the DelayNodes' maxDelayTime
 * @property {Record<string, number>} counts  nodes the graph will build, by kind (see src/plan/)
 * @property {string[]} notes       what the plan clamped or simplified, for users (src/plan/planNotes.js)
 */

/**
 * Per-frame numbers for every path, parallel typed arrays of length plan.paths.length.
 * @typedef {object} FrameParams
 * @property {Float64Array} distance      m (finite, >= 0)
 * @property {Float64Array} delay         s = distance / 343
 * @property {Float64Array} distGain      eq. (6)
 * @property {Float64Array} dirGain       eq. (5)
 * @property {Float64Array} gain          speaker gain x distGain x dirGain (what the path GainNode gets)
 * @property {Float64Array} azimuth       direction listener->path in WORLD axes (encoder input), rad
 * @property {Float64Array} elevation     rad
 * @property {Float64Array} headAzimuth   head-relative direction, rad (for display and tests)
 * @property {Float64Array} headElevation rad
 * @property {Float64Array} nearField     weight in [0, 1] of the non-omnidirectional channels
 * @property {Float64Array} nfcDistance   distance the NFC filters use (clamped), m
 */

export {};
