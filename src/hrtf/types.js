// Shapes shared by the SOFA reader, the decoder design and the engine.

/**
 * A validated set of head-related impulse responses, at the file's rate, Data.Delay already applied.
 * Directions are in the head frame (x front, y left, z up), radians.
 * @typedef {object} HrirSet
 * @property {number} sampleRate
 * @property {number} length        taps per IR
 * @property {number} count         directions M
 * @property {Float64Array} azimuth   M, rad, counter-clockwise from the front
 * @property {Float64Array} elevation M, rad
 * @property {number} radius        m (the measurement distance: NFC reference radius)
 * @property {Float32Array} left    M*length, direction-major
 * @property {Float32Array} right   M*length
 * @property {{title:string, license:string, source:string, convention:string, [k:string]:string}} meta
 */

/**
 * SH-domain binaural filters: convolve Ambisonics channel i with left[i] / right[i] and sum per ear.
 * @typedef {object} DecoderFilters
 * @property {import('../acoustics/types.js').AmbiType} type
 * @property {number} order
 * @property {number} channels
 * @property {number} sampleRate
 * @property {number} length
 * @property {Float32Array[]} left   channels x length
 * @property {Float32Array[]} right
 * @property {'vls'|'magls'} method
 * @property {boolean} maxRE
 */

export {};
