// Shared shape of a validated, normalised scene. Every default is filled in by src/scene/defaults.js,
// so nothing downstream ever checks for a missing field.

/** @typedef {{x:number, y:number, z:number}} Vec3 metres, world frame (docs/conventions.md) */

/**
 * @typedef {object} Room
 * @property {number} width   extent along x (m)
 * @property {number} length  extent along y (m)
 * @property {number} height  extent along z (m)
 * @property {Vec3} listenerStart  z defaults to the ear height 1.6 m
 * @property {number} listenerYaw  world degrees, default 90 (facing +y)
 */

/** @typedef {{a:number, g0:number}} DistGain eq. (6): alpha > 0, g0 >= 0 */

/**
 * @typedef {object} MonoObject
 * @property {'mono'} type
 * @property {string} id        unique, stable: `obj<index in the file>`
 * @property {string} name
 * @property {Vec3} position
 * @property {number} gain      linear, >= 0
 * @property {boolean} nfc
 * @property {{azim:number, elev:number}} orientation  facing direction, world degrees
 * @property {number} directivity  gamma of eq. (5), [0, 1]
 * @property {DistGain} distGain
 * @property {string} file      as written in the scene
 * @property {string} url       `file` resolved against the scene's base URL
 */

/**
 * @typedef {object} ArrayObject
 * @property {'fourChannelArray'} type
 * @property {string} id
 * @property {string} name
 * @property {Vec3} center
 * @property {number} centerDistance  m, > 0
 * @property {number} rotation  world degrees: speaker k (1..4) faces azimuth rotation + 90*(k-1)
 * @property {number} directivity
 * @property {number} gain
 * @property {boolean} nfc
 * @property {DistGain} distGain
 * @property {string} file
 * @property {string} url
 * @property {[number, number, number, number]} channelMapping  0-based file channel feeding speaker1..speaker4
 */

/** @typedef {MonoObject | ArrayObject} SceneObject */

/**
 * @typedef {object} Scene
 * @property {Room} room
 * @property {SceneObject[]} objects
 */

/**
 * @typedef {object} Problem
 * @property {string} path     JSON path such as `[2].position.z` ('' for the whole document)
 * @property {string} message  what was expected and what was found
 * @property {'error'|'warning'} severity
 * @property {number} [line]   1-based, for JSON syntax errors
 * @property {number} [column] 1-based
 */

/**
 * @typedef {{ok:true, scene:Scene, problems:Problem[]} | {ok:false, scene:null, problems:Problem[]}} ParseResult
 */

export {};
