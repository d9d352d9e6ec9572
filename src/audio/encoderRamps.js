// SmoothParam's rules for a whole gain array at once: every change is a linear ramp that starts
// where the previous one ended, a pause in the ticks first pins the held values to now, a jump is
// only for a set nobody hears yet, and non-finite targets keep the last value. The points go to
// the encoder worklet, which interpolates them per sample as an AudioParam would.

export class EncoderRamps {
  /**
   * @param {{postMessage: (msg:any, transfer?:Transferable[]) => void}} port  the worklet's port
   * @param {number} size        gain entries
   * @param {number} sampleRate  of the context: times become absolute frames
   * @param {ArrayLike<number>} [initial]  the values before any point (default 0), as the
   *   processor holds them: where a NaN first target is taken from
   */
  constructor(port, size, sampleRate, initial) {
    if (!port || typeof port.postMessage !== 'function') throw new TypeError('EncoderRamps: the encoder node has no message port');
    if (!(sampleRate > 0)) throw new RangeError(`EncoderRamps: sampleRate must be positive, got ${sampleRate}`);
    this.port = port;
    this.rate = sampleRate;
    this.syncs = 0;
    /** @type {Float32Array} where the gains are heading: the values of the last point */
    this.target = new Float32Array(size);
    if (initial) this.target.set(initial);
    /** time of the last point, s */
    this.lastTime = 0;
  }

  /**
   * @param {ArrayLike<number>} values  NaN/Infinity entries keep their target
   * @returns {Float32Array} the accepted values (a new array)
   */
  accept(values) {
    const v = new Float32Array(this.target.length);
    for (let k = 0; k < v.length; k++) v[k] = Number.isFinite(values[k]) ? values[k] : this.target[k];
    return v;
  }

  /**
   * @param {ArrayLike<number>} values
   * @param {number} time
   * @returns {boolean} false when the time was rejected
   */
  jumpTo(values, time) {
    if (!Number.isFinite(time)) return false;
    const at = Math.max(time, this.lastTime);
    const v = this.accept(values);
    this.send([at], [1], [v]);
    this.target = v;
    this.lastTime = at;
    return true;
  }

  /**
   * @param {ArrayLike<number>} values
   * @param {number} time      s, the ramp starts (now)
   * @param {number} duration  s
   * @returns {boolean} false when rejected or nothing changed
   */
  rampTo(values, time, duration) {
    if (!Number.isFinite(time)) return false;
    const v = this.accept(values);
    if (time >= this.lastTime && v.every((x, k) => x === this.target[k])) return false;
    const times = [], steps = [], points = [];
    if (this.lastTime < time) { times.push(time); steps.push(1); points.push(this.target); }
    let end = time + Math.max(Number.isFinite(duration) ? duration : 0, 1e-4);
    if (end <= this.lastTime) end = this.lastTime + 1e-4;
    times.push(end); steps.push(0); points.push(v);
    this.send(times, steps, points);
    this.target = v;
    this.lastTime = end;
    return true;
  }

  /**
   * @param {number[]} times
   * @param {number[]} steps
   * @param {Float32Array[]} points
   */
  send(times, steps, points) {
    const size = this.target.length;
    const values = new Float32Array(points.length * size);
    points.forEach((p, i) => values.set(p, i * size));
    const frames = Float64Array.from(times, (t) => t * this.rate);
    this.port.postMessage({ type: 'points', frames, steps: Uint8Array.from(steps), values }, [values.buffer, frames.buffer]);
  }

  dispose() {
    this.port.postMessage({ type: 'dispose' });
  }

  /**
   * Resolves once the worklet has received every point sent so far. An offline render schedules
   * the whole walk before it starts, and must not start before the gains are there.
   * @param {number} [timeoutMs]
   * @returns {Promise<void>}
   */
  sync(timeoutMs = 5000) {
    const port = /** @type {any} */ (this.port);
    const id = ++this.syncs;
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => { port.removeEventListener?.('message', onMessage); reject(new Error(`the encoder worklet did not answer within ${timeoutMs} ms`)); }, timeoutMs);
      const onMessage = (/** @type {MessageEvent} */ e) => {
        if (!e.data || e.data.type !== 'synced' || e.data.id !== id) return;
        clearTimeout(timer);
        port.removeEventListener('message', onMessage);
        resolve();
      };
      port.addEventListener('message', onMessage);
      if (typeof port.start === 'function') port.start();
      port.postMessage({ type: 'sync', id });
    });
  }
}
