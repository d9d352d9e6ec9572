// A stand-in for the Web MIDI API, enough for WEBMIDI.js: MIDIAccess with inputs/outputs maps
// and onstatechange; MIDIInput with open/close, onmidimessage and onstatechange. Port state
// changes follow the spec as Chromium implements it: opening fires statechange on the port and
// the access; unplugging an open port leaves it "disconnected"/"pending"; plugging it back in
// reopens it. State changes are dispatched asynchronously (as browser tasks would be); MIDI
// messages synchronously, so a benchmark measures our code and not the event loop.

class FakePort {
  /**
   * @param {FakeAccess} access
   * @param {string} name
   * @param {'input'|'output'} type
   * @param {string} id
   */
  constructor(access, name, type, id) {
    this.access = access;
    this.name = name;
    this.type = type;
    this.id = id;
    this.manufacturer = 'Fake';
    this.version = '1.0';
    this.state = 'connected';
    this.connection = 'closed';
    /** @type {((e: any) => void) | null} */
    this.onstatechange = null;
  }

  async open() {
    if (this.state === 'disconnected') {
      const err = new Error(`${this.name} is disconnected`);
      err.name = 'InvalidAccessError';
      throw err;
    }
    if (this.connection !== 'open') {
      this.connection = 'open';
      this.access.stateChanged(this);
    }
    return this;
  }

  async close() {
    if (this.connection !== 'closed') {
      this.connection = 'closed';
      this.access.stateChanged(this);
    }
    return this;
  }
}

class FakeInput extends FakePort {
  constructor(access, name, id) {
    super(access, name, 'input', id);
    /** @type {((e: any) => void) | null} */
    this.onmidimessage = null;
  }

  /** @param {number[]} bytes */
  receive(bytes) {
    // A port without a listener, or closed, hears nothing (the browser drops the message).
    if (this.connection !== 'open' || this.state !== 'connected' || !this.onmidimessage) return false;
    this.onmidimessage({ data: Uint8Array.from(bytes), timeStamp: performance.now(), type: 'midimessage' });
    return true;
  }
}

class FakeOutput extends FakePort {
  constructor(access, name, id) {
    super(access, name, 'output', id);
    this.sent = [];
  }

  send(data) { this.sent.push(Array.from(data)); }
  clear() {}
}

class FakeAccess {
  constructor() {
    /** @type {Map<string, FakeInput>} */
    this.inputs = new Map();
    /** @type {Map<string, FakeOutput>} */
    this.outputs = new Map();
    /** @type {((e: any) => void) | null} */
    this.onstatechange = null;
    this.sysexEnabled = false;
  }

  /** @param {FakePort} port */
  stateChanged(port) {
    queueMicrotask(() => {
      const e = { port, type: 'statechange', timeStamp: performance.now() };
      port.onstatechange?.(e);
      this.onstatechange?.(e);
    });
  }
}

/**
 * @param {{inputs?: string[], outputs?: string[], failWith?: string|Error}} [setup]
 *   failWith: a DOMException name (or an Error) requestMIDIAccess rejects with
 */
export function createFakeMidi(setup = {}) {
  const access = new FakeAccess();
  let next = 1;
  /** @type {Map<string, FakeInput>} every input ever created, by name, plugged or not */
  const known = new Map();
  let requests = 0;

  function addInput(name) {
    const port = new FakeInput(access, name, `in-${next++}`);
    known.set(name, port);
    access.inputs.set(port.id, port);
    return port;
  }
  for (const n of setup.inputs ?? []) addInput(n);
  for (const n of setup.outputs ?? []) {
    const port = new FakeOutput(access, n, `out-${next++}`);
    access.outputs.set(port.id, port);
  }

  /** @param {string} name */
  function input(name) {
    const port = known.get(name);
    if (!port) throw new Error(`fake MIDI has no input "${name}"`);
    return port;
  }

  return {
    access,
    get requests() { return requests; },
    /** What WebMidi.enable({requestMIDIAccessFunction}) calls. */
    requestMIDIAccessFunction: async () => {
      requests++;
      if (setup.failWith) {
        if (setup.failWith instanceof Error) throw setup.failWith;
        const err = new Error(`fake ${setup.failWith}`);
        err.name = setup.failWith;
        throw err;
      }
      return access;
    },
    input,
    /** Unplug: the port leaves the map; an open one goes "pending", as in Chromium. */
    unplug(name) {
      const port = input(name);
      access.inputs.delete(port.id);
      port.state = 'disconnected';
      if (port.connection === 'open') port.connection = 'pending';
      access.stateChanged(port);
    },
    /** Plug in (again, or a new device): a pending port reopens by itself. */
    plug(name) {
      const port = known.get(name) ?? addInput(name);
      access.inputs.set(port.id, port);
      port.state = 'connected';
      if (port.connection === 'pending') port.connection = 'open';
      access.stateChanged(port);
      return port;
    },
    /**
     * @param {string} name
     * @param {number} channel 1..16
     * @param {number} controller
     * @param {number} value
     */
    controlChange(name, channel, controller, value) {
      return input(name).receive([0xb0 | (channel - 1), controller, value]);
    },
  };
}

/** Lets queued state changes (microtasks and the promises they start) run. */
export function settle() {
  return new Promise((resolve) => setTimeout(resolve, 0));
}
