// One looping AudioBufferSourceNode per distinct file, all started at the same instant so the
// channels of a scene stay sample-aligned; multi-channel files get a splitter so each array
// capsule can feed its own paths.

export class SourceBank {
  /**
   * @param {BaseAudioContext} ctx
   * @param {import('./nodeRegistry.js').NodeRegistry} registry
   * @param {{url:string, channels:number}[]} planBuffers  RenderPlan.buffers
   * @param {AudioBuffer[]} audioBuffers  decoded files, parallel to planBuffers
   */
  constructor(ctx, registry, planBuffers, audioBuffers) {
    if (!Array.isArray(audioBuffers) || audioBuffers.length !== planBuffers.length) {
      throw new TypeError(`SourceBank: the plan names ${planBuffers.length} audio file(s) but `
        + `${Array.isArray(audioBuffers) ? audioBuffers.length : 'no array of'} buffer(s) were given`);
    }
    this.registry = registry;
    this.urls = planBuffers.map((b) => b.url);
    /** @type {AudioBufferSourceNode[]} */
    this.sources = [];
    /** @type {(AudioNode|null)[]} */
    this.splitters = [];
    planBuffers.forEach((planned, i) => {
      const buffer = audioBuffers[i];
      if (!buffer || buffer.numberOfChannels < planned.channels) {
        throw new RangeError(`SourceBank: ${planned.url} should have ${planned.channels} channel(s), `
          + `the decoded buffer has ${buffer ? buffer.numberOfChannels : 'none'}`);
      }
      const source = registry.add('bufferSources', ctx.createBufferSource());
      source.buffer = buffer;
      source.loop = true;
      this.sources.push(source);
      if (planned.channels > 1) {
        const splitter = registry.add('splitters', ctx.createChannelSplitter(buffer.numberOfChannels));
        source.connect(splitter);
        this.splitters.push(splitter);
      } else {
        this.splitters.push(null);
      }
    });
    this.started = false;
  }

  /**
   * Whether this bank can serve a plan: same files in the same order.
   * @param {{url:string}[]} planBuffers
   */
  serves(planBuffers) {
    return planBuffers.length === this.urls.length && planBuffers.every((b, i) => b.url === this.urls[i]);
  }

  /**
   * @param {number} bufferIndex
   * @param {number} channel
   * @param {AudioNode} target
   */
  connect(bufferIndex, channel, target) {
    const splitter = this.splitters[bufferIndex];
    if (splitter) splitter.connect(target, channel, 0);
    else this.sources[bufferIndex].connect(target);
  }

  /**
   * Undo one connect(): the bank outlives the paths it feeds.
   * @param {number} bufferIndex
   * @param {number} channel
   * @param {AudioNode} target
   */
  disconnect(bufferIndex, channel, target) {
    const splitter = this.splitters[bufferIndex];
    if (splitter) splitter.disconnect(target, channel, 0);
    else this.sources[bufferIndex].disconnect(target);
  }

  /** @param {number} when  context time */
  start(when) {
    if (this.started) return;
    this.started = true;
    for (const source of this.sources) source.start(when);
  }

  dispose() {
    if (this.started) for (const source of this.sources) source.stop();
    this.registry.releaseAll(this.sources);
    this.registry.releaseAll(/** @type {AudioNode[]} */ (this.splitters.filter(Boolean)));
    this.sources = [];
    this.splitters = [];
  }
}
