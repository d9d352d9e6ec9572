// Factory for the encoder AudioWorkletNode ('walkthrough-encoder', src/audio/worklets/): one input
// per ChannelMerger of lanes, one mono output per Ambisonics channel (each goes to its encoder
// bus, the crossfade point, without a splitter). The constructor comes from the caller because
// native, standardized-audio-context and node-web-audio-api contexts each need their own class.
import { NFC_START_DISTANCE } from './encoderLayout.js';

/** @typedef {import('./encoderLayout.js').EncoderLayout} EncoderLayout */

/**
 * @param {BaseAudioContext} ctx  loadWorklets(ctx) must have resolved before a node is made
 * @param {typeof AudioWorkletNode | undefined} WorkletNode
 * @param {{refRadius:number, maxBoostDb?:number}|null} [nfc]  NFC reference radius (m) and boost
 *   limit (dB, default 24) for the NFC lanes the worklet filters; needed once a layout has NFC lanes
 * @returns {(layout: EncoderLayout) => AudioWorkletNode}
 */
export function encoderFactory(ctx, WorkletNode, nfc = null) {
  return (layout) => {
    if (typeof WorkletNode !== 'function') {
      throw new TypeError("encoder 'worklet' needs the context's AudioWorkletNode class (in Node, pass node-web-audio-api's), or use encoder 'nodes'");
    }
    /** @type {Record<string, any>} */
    const processorOptions = { channels: layout.channels, laneChannels: layout.laneChannels };
    if (layout.nfcLanes && layout.nfcLanes.length > 0) {
      const refRadius = nfc ? nfc.refRadius : undefined;
      if (typeof refRadius !== 'number' || !Number.isFinite(refRadius) || refRadius <= 0) {
        throw new RangeError(`encoder 'worklet' with NFC paths needs the NFC reference radius: encoderFactory(ctx, AudioWorkletNode, {refRadius}) with a distance > 0 m, got ${refRadius}`);
      }
      processorOptions.nfc = {
        lanes: layout.nfcLanes, degrees: layout.degrees, refRadius,
        maxBoostDb: nfc && nfc.maxBoostDb !== undefined ? nfc.maxBoostDb : 24, start: NFC_START_DISTANCE,
      };
    }
    const inputs = layout.mergerSizes.length;
    try {
      return new WorkletNode(ctx, 'walkthrough-encoder', {
        numberOfInputs: inputs,
        numberOfOutputs: layout.channels,
        outputChannelCount: new Array(layout.channels).fill(1),
        // One count for every input: the widest merger; a narrower last one is padded with silence.
        channelCount: Math.max(...layout.mergerSizes),
        channelCountMode: 'explicit',
        channelInterpretation: 'discrete',
        processorOptions,
      });
    } catch (e) {
      const why = /** @type {Error} */ (e).message || String(e);
      throw new Error(`the encoder worklet could not be created (was await loadWorklets(ctx) called first?): ${why}`);
    }
  };
}
