// Rendering settings the user can pick (paper §V-D) and the channel count each implies. The order
// limits come from Web Audio's 32-channel cap on splitters/mergers (3D (4+1)² = 25, 2D 2·15+1 = 31)
// and, for mixed, from the t-designs available up to degree 21 (docs/conventions.md).

/** @typedef {import('../acoustics/types.js').RenderSettings} RenderSettings */
/** @typedef {import('../acoustics/types.js').AmbiType} AmbiType */

/** Allowed Ambisonics orders per type, inclusive. */
export const ORDER_LIMITS = Object.freeze({
  '3D': Object.freeze({ min: 0, max: 4 }),
  '2D': Object.freeze({ min: 0, max: 15 }),
  mixed: Object.freeze({ min: 1, max: 10 }),
});

/**
 * Ambisonics channels: 3D (N+1)², 2D 2N+1, mixed 2N+2.
 * @param {AmbiType} type
 * @param {number} order
 * @returns {number}
 */
export function channelCount(type, order) {
  if (type === '3D') return (order + 1) * (order + 1);
  if (type === '2D') return 2 * order + 1;
  if (type === 'mixed') return 2 * order + 2;
  throw new RangeError(`channelCount: type must be '3D', '2D' or 'mixed', got ${JSON.stringify(type)}`);
}

/**
 * The encoder a plan gets when the settings name none. A plan is built before (and without) an
 * audio context, so "the context has AudioWorklet" is judged by the realm: browsers expose
 * AudioWorkletNode only where they run worklets (secure pages); Node has no global one, so Node
 * callers (tests, the render CLI) get 'nodes' unless they ask for 'worklet' and load it.
 * @returns {'worklet'|'nodes'}
 */
export function defaultEncoder() {
  return typeof globalThis.AudioWorkletNode === 'function' ? 'worklet' : 'nodes';
}

/**
 * Checks settings and returns a frozen copy; throws a RangeError/TypeError naming the bad field.
 * `encoder` may be left out: it stays undefined here and makeRenderPlan fills in defaultEncoder().
 * @param {RenderSettings} settings
 * @returns {Readonly<RenderSettings>}
 */
export function validateSettings(settings) {
  if (!settings || typeof settings !== 'object') throw new TypeError('render settings must be an object {type, order, imageOrder, nfc}');
  const { type, order, imageOrder, nfc, encoder } = settings;
  const limits = ORDER_LIMITS[type];
  if (!limits || !Object.hasOwn(ORDER_LIMITS, type)) {
    throw new RangeError(`settings.type must be '3D', '2D' or 'mixed', got ${JSON.stringify(type)}`);
  }
  if (!Number.isInteger(order) || order < limits.min || order > limits.max) {
    throw new RangeError(`settings.order: ${type} Ambisonics needs an integer order ${limits.min}..${limits.max}, got ${JSON.stringify(order)}`);
  }
  if (imageOrder !== 0 && imageOrder !== 1 && imageOrder !== 2) {
    throw new RangeError(`settings.imageOrder must be 0, 1 or 2, got ${JSON.stringify(imageOrder)}`);
  }
  if (typeof nfc !== 'boolean') throw new TypeError(`settings.nfc must be true or false, got ${JSON.stringify(nfc)}`);
  if (encoder !== undefined && encoder !== 'worklet' && encoder !== 'nodes') {
    throw new RangeError(`settings.encoder must be 'worklet' or 'nodes', got ${JSON.stringify(encoder)}`);
  }
  return Object.freeze({ type, order, imageOrder, nfc, encoder });
}
