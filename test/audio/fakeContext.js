// A recording stand-in for an AudioContext: it builds no audio, it remembers every node created,
// every connection, every automation event and every plain `.value` write, so graph structure
// and the engine's rules (ramps only, normalize before buffer) can be checked exactly.

export class FakeParam {
  /** @param {FakeContext} ctx @param {number} value */
  constructor(ctx, value) {
    this.ctx = ctx;
    this._value = value;
    /** @type {{type:string, value:number, time:number}[]} */
    this.events = [];
    this.valueWrites = 0;
  }
  get value() { return this._value; }
  set value(v) { this.valueWrites++; this.ctx.valueWrites.push({ param: this, v }); this._value = v; }
  setValueAtTime(value, time) { this.push('set', value, time); }
  linearRampToValueAtTime(value, time) { this.push('linear', value, time); }
  exponentialRampToValueAtTime(value, time) { this.push('exp', value, time); }
  setTargetAtTime(value, time) { this.push('target', value, time); }
  cancelScheduledValues(time) { this.events = this.events.filter((e) => e.time < time); }
  push(type, value, time) {
    if (!Number.isFinite(value) || !Number.isFinite(time)) this.ctx.nonFinite.push({ type, value, time });
    this.events.push({ type, value, time });
  }
  /** last scheduled value */
  get last() { return this.events.length ? this.events[this.events.length - 1].value : this._value; }
}

export class FakeNode {
  /** @param {FakeContext} ctx @param {string} kind @param {number} [outputs] */
  constructor(ctx, kind, outputs = 1) {
    this.ctx = ctx;
    this.kind = kind;
    this.numberOfOutputs = outputs;
    /** @type {{dest:FakeNode, output:number, input:number}[]} */
    this.connections = [];
    this.disposedByDisconnect = false;
    ctx.nodes.push(this);
  }
  connect(dest, output = 0, input = 0) {
    if (!(dest instanceof FakeNode)) throw new TypeError('connect: not a node');
    if (output >= this.numberOfOutputs) throw new RangeError(`${this.kind}: output ${output} out of range`);
    this.connections.push({ dest, output, input });
    return dest;
  }
  disconnect(dest, output, input) {
    const before = this.connections.length;
    this.connections = this.connections.filter((c) => !(
      (dest === undefined || c.dest === dest)
      && (output === undefined || c.output === output)
      && (input === undefined || c.input === input)));
    if (dest !== undefined && this.connections.length === before) throw new Error(`${this.kind}: disconnect from a node it is not connected to`);
  }
}

export class FakeContext {
  constructor({ sampleRate = 48000 } = {}) {
    this.sampleRate = sampleRate;
    this.currentTime = 0;
    this.state = 'running';
    /** @type {FakeNode[]} */
    this.nodes = [];
    this.valueWrites = [];
    this.nonFinite = [];
    this.destination = new FakeNode(this, 'destination');
    /** @type {{node:any, msg:any}[]} messages posted to worklet ports */
    const messages = (this.messages = []);
    const ctx = this;
    /** a constructor bound to this context, like node-web-audio-api's AudioWorkletNode */
    this.AudioWorkletNode = class extends FakeNode {
      constructor(c, name, options) {
        super(c, 'worklet', options.numberOfOutputs);
        if (c !== ctx) throw new Error('worklet built on another context');
        this.name = name;
        this.options = options;
        this.parameters = new Map([['distance', new FakeParam(c, 1)]]);
        this.port = { postMessage: (msg) => messages.push({ node: this, msg }) };
      }
    };
  }
  /** startRendering marks this as an offline context, so pause() never waits on timers */
  startRendering() { throw new Error('fake context renders nothing'); }
  createGain() { const n = new FakeNode(this, 'gain'); n.gain = new FakeParam(this, 1); return n; }
  createDelay(max = 1) {
    const n = new FakeNode(this, 'delay'); n.maxDelayTime = max; n.delayTime = new FakeParam(this, 0); return n;
  }
  createBiquadFilter() {
    const n = new FakeNode(this, 'biquad'); n.type = 'lowpass';
    n.frequency = new FakeParam(this, 350); n.Q = new FakeParam(this, 1); n.gain = new FakeParam(this, 0); return n;
  }
  createConvolver() {
    const n = new FakeNode(this, 'convolver');
    n.log = [];
    let normalize = true, buffer = null;
    Object.defineProperty(n, 'normalize', { get: () => normalize, set: (v) => { n.log.push(`normalize=${v}`); normalize = v; } });
    Object.defineProperty(n, 'buffer', { get: () => buffer, set: (b) => { n.log.push('buffer'); buffer = b; } });
    return n;
  }
  createBufferSource() {
    const n = new FakeNode(this, 'bufferSource');
    n.buffer = null; n.loop = false; n.startedAt = null; n.stopped = false;
    n.start = (t = 0) => { if (n.startedAt !== null) throw new Error('started twice'); n.startedAt = t; };
    n.stop = () => { n.stopped = true; };
    return n;
  }
  createChannelSplitter(n = 6) { return new FakeNode(this, 'splitter', n); }
  createChannelMerger(n = 6) { const m = new FakeNode(this, 'merger'); m.inputs = n; return m; }
  createBuffer(channels, length, sampleRate) {
    const data = Array.from({ length: channels }, () => new Float32Array(length));
    return { numberOfChannels: channels, length, sampleRate, duration: length / sampleRate, getChannelData: (c) => data[c] };
  }

  /** nodes some live node (or the destination) still connects to, plus all that connect out */
  connectedNodes() {
    const set = new Set();
    for (const n of this.nodes) {
      if (n.connections.length) { set.add(n); for (const c of n.connections) set.add(c.dest); }
    }
    return set;
  }
}
