// The one place that writes to AudioParams. Every change is a linear ramp that starts where the
// last one ended, so the parameter trajectory is continuous whatever the tick rate: delay ramps
// are what produce the Doppler shift, gain ramps are what keep moves click-free. Non-finite
// targets are dropped here, at the boundary, so no NaN or Infinity ever reaches the audio thread.

export class SmoothParam {
  /**
   * @param {AudioParam} param
   * @param {number} initial  applied at time 0: only ever called on a node nobody hears yet
   * @param {{min?:number, max?:number, maxRate?:number}} [range]  maxRate: largest slope of a ramp,
   *   units per second (a delay's must stay below 1 s/s, see pathChain.js)
   */
  constructor(param, initial, range = {}) {
    this.param = param;
    this.min = range.min ?? -Infinity;
    this.max = range.max ?? Infinity;
    this.maxRate = range.maxRate ?? Infinity;
    /** the last rampTo stopped short of its value because of maxRate: call again to catch up */
    this.pending = false;
    this.target = this.clamp(Number.isFinite(initial) ? initial : 0);
    /** time of the last scheduled event, s */
    this.lastTime = 0;
    param.setValueAtTime(this.target, 0);
  }

  /** @param {number} v */
  clamp(v) {
    return Math.min(this.max, Math.max(this.min, v));
  }

  /**
   * Jump to `value` at `time`. Only for nodes nobody hears yet (a graph that is about to fade in):
   * a jump on an audible parameter is a click.
   * @param {number} value
   * @param {number} time
   * @returns {boolean} false when the value was rejected
   */
  jumpTo(value, time) {
    if (!Number.isFinite(value) || !Number.isFinite(time)) return false;
    const at = Math.max(time, this.lastTime);
    this.target = this.clamp(value);
    this.param.setValueAtTime(this.target, at);
    this.lastTime = at;
    return true;
  }

  /**
   * Ramp linearly to `value`, reaching it `duration` seconds after `time`.
   * @param {number} value
   * @param {number} time      context time the ramp starts (the current time, usually)
   * @param {number} duration  s, > 0
   * @returns {boolean} false when the value was rejected or nothing changed
   */
  rampTo(value, time, duration) {
    if (!Number.isFinite(value) || !Number.isFinite(time)) return false;
    let v = this.clamp(value);
    this.pending = false;
    if (v === this.target && time >= this.lastTime) return false;
    // A ramp starts at the previous event; after a pause in the ticks that event lies in the past
    // and the ramp would jump to its interpolated value. Pin the held value to now first.
    const start = Math.max(time, this.lastTime);
    if (this.lastTime < time) this.param.setValueAtTime(this.target, time);
    let end = time + Math.max(duration, 1e-4);
    if (end <= this.lastTime) end = this.lastTime + 1e-4;
    const step = this.maxRate * (end - start);
    if (Math.abs(v - this.target) > step) {
      v = this.target + Math.sign(v - this.target) * step;
      this.pending = true;
    }
    this.param.linearRampToValueAtTime(v, end);
    this.target = v;
    this.lastTime = end;
    return true;
  }
}
