// Factory for the encoder AudioWorkletNode ('walkthrough-encoder', src/audio/worklets/): one input
// per ChannelMerger of lanes, one mono output per Ambisonics channel (each goes to its encoder
// bus, the crossfade point, without a splitter). The constructor comes from the caller because
// native, standardized-audio-context and node-web-audio-api contexts each need their own class.

/** @typedef {import('./encoderLayout.js').EncoderLayout} EncoderLayout */

/**
 * @param {BaseAudioContext} ctx  loadWorklets(ctx) must have resolved before a node is made
 * @param {typeof AudioWorkletNode | undefined} WorkletNode
 * @returns {(layout: EncoderLayout) => AudioWorkletNode}
 */
export function encoderFactory(ctx, WorkletNode) {
  return (layout) => {
    if (typeof WorkletNode !== 'function') {
      throw new TypeError("encoder 'worklet' needs the context's AudioWorkletNode class (in Node, pass node-web-audio-api's), or use encoder 'nodes'");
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
        processorOptions: { channels: layout.channels, laneChannels: layout.laneChannels },
      });
    } catch (e) {
      const why = /** @type {Error} */ (e).message || String(e);
      throw new Error(`the encoder worklet could not be created (was await loadWorklets(ctx) called first?): ${why}`);
    }
  };
}
