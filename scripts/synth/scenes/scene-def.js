// What a scene builder returns: the scene file's objects, and the simulated array recordings that
// make-scenes.js has to produce for it.

/**
 * @typedef {object} RecordingDef
 * @property {string} file  scene-relative path of the 4-channel file
 * @property {{center: {x:number, y:number, z?:number}, centerDistance: number, rotation?: number}} array
 * @property {number[]} channelOrder  channelOrder[c] = the speaker (1..4) whose capsule goes to file channel c+1
 * @property {PlacedSource[]} sources
 */

/**
 * A source the array hears: a SOURCES loop, placed (cardioid-array.js RecordedSource minus the signal).
 * @typedef {object} PlacedSource
 * @property {string} loop  a key of SOURCES (sources.js)
 * @property {{x:number, y:number, z:number}} position
 * @property {number} [gain]
 * @property {number} [directivity]
 * @property {{azim:number, elev:number}} [orientation]
 */

/**
 * @typedef {object} SceneDef
 * @property {string} name  file stem: scenes/<name>.json
 * @property {object[]} objects  the scene file, in order
 * @property {RecordingDef[]} recordings
 */

export {};
