// Factory for the engine's near-field-compensation nodes (src/audio/worklets/: one input, one
// mono output per degree 0..N, output 0 dry, AudioParam `distance`). The constructor comes from
// the caller because native, standardized-audio-context and node-web-audio-api contexts each need
// their own AudioWorkletNode class.
import { createNfcNode } from './worklets/nfcNode.js';

/**
 * @param {BaseAudioContext} ctx  with the worklet module loaded (loadWorklets) before a node is made
 * @param {typeof AudioWorkletNode | undefined} WorkletNode
 * @param {number} refRadius  m: radius the HRIRs were measured at
 * @returns {(maxDegree:number) => AudioWorkletNode}
 */
export function nfcFactory(ctx, WorkletNode, refRadius) {
  if (!(refRadius > 0) || !Number.isFinite(refRadius)) {
    throw new RangeError(`NFC reference radius must be a positive number of metres, got ${refRadius}`);
  }
  return (maxDegree) => {
    if (typeof WorkletNode !== 'function') {
      throw new TypeError('NFC is on but no AudioWorkletNode constructor was given for this context');
    }
    return createNfcNode(ctx, { maxDegree, refRadius }, WorkletNode);
  };
}
