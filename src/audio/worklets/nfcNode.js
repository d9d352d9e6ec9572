// Builds the AudioWorkletNode for 'walkthrough-nfc' with the channel layout the processor needs.

/**
 * @param {BaseAudioContext} ctx   loadWorklets(ctx) must have resolved
 * @param {{maxDegree:number, refRadius:number, distance?:number, maxBoostDb?:number}} opts
 * @param {typeof AudioWorkletNode} [NodeClass]  node-web-audio-api's AudioWorkletNode in Node,
 *   where there is no global one
 * @returns {AudioWorkletNode}  outputs 0..maxDegree; param 'distance' (m)
 */
export function createNfcNode(ctx, { maxDegree, refRadius, distance, maxBoostDb }, NodeClass = globalThis.AudioWorkletNode) {
  if (typeof NodeClass !== 'function') {
    throw new TypeError('createNfcNode: no AudioWorkletNode class (in Node, pass the one from node-web-audio-api)');
  }
  if (!Number.isInteger(maxDegree) || maxDegree < 0 || maxDegree > 30) {
    throw new RangeError(`createNfcNode: maxDegree must be an integer 0..30, got ${maxDegree}`);
  }
  if (typeof refRadius !== 'number' || !Number.isFinite(refRadius) || refRadius <= 0) {
    throw new RangeError(`createNfcNode: refRadius must be a distance > 0 m, got ${refRadius}`);
  }
  const d = typeof distance === 'number' && Number.isFinite(distance) && distance >= 0 ? distance : refRadius;
  return new NodeClass(ctx, 'walkthrough-nfc', {
    numberOfInputs: 1,
    numberOfOutputs: maxDegree + 1,
    outputChannelCount: new Array(maxDegree + 1).fill(1),
    channelCount: 1,
    channelCountMode: 'explicit',
    channelInterpretation: 'speakers',
    parameterData: { distance: d },
    processorOptions: { maxDegree, refRadius, maxBoostDb },
  });
}
