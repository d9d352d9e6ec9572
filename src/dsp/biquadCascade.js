// A cascade of biquads whose coefficients may change between blocks without resetting state.
// Direct form I: its state is the sections' own past inputs and outputs, which stay meaningful
// when the coefficients move (the state of a transposed form is coefficient-weighted and jumps).

/** @typedef {{b0:number, b1:number, b2:number, a1:number, a2:number}} Biquad */

// Below this a state value only adds denormal arithmetic (slow on x86) and nothing audible.
const DENORMAL = 1e-30;

export class BiquadCascade {
  /** @param {number} maxSections */
  constructor(maxSections) {
    this.count = 0;
    this.coef = new Float64Array(5 * maxSections);
    // Per section: x1, x2, y1, y2.
    this.state = new Float64Array(4 * maxSections);
  }

  /**
   * Replace the coefficients; the signal history is kept.
   * @param {Biquad[]} sections
   */
  setSections(sections) {
    if (5 * sections.length > this.coef.length) throw new RangeError(`BiquadCascade: ${sections.length} sections exceed the capacity ${this.coef.length / 5}`);
    for (let i = 0; i < sections.length; i++) {
      const s = sections[i];
      this.coef.set([s.b0, s.b1, s.b2, s.a1, s.a2], 5 * i);
    }
    if (sections.length > this.count) this.state.fill(0, 4 * this.count, 4 * sections.length);
    this.count = sections.length;
  }

  reset() {
    this.state.fill(0);
  }

  /**
   * Filter `input` into `output` (may be the same array); a missing input counts as silence.
   * @param {Float32Array|Float64Array|null} input
   * @param {Float32Array|Float64Array} output
   */
  process(input, output) {
    const n = output.length;
    if (input) {
      if (input !== output) for (let i = 0; i < n; i++) output[i] = input[i];
    } else {
      output.fill(0);
    }
    const c = this.coef, st = this.state;
    for (let s = 0; s < this.count; s++) {
      const b0 = c[5 * s], b1 = c[5 * s + 1], b2 = c[5 * s + 2], a1 = c[5 * s + 3], a2 = c[5 * s + 4];
      let x1 = st[4 * s], x2 = st[4 * s + 1], y1 = st[4 * s + 2], y2 = st[4 * s + 3];
      for (let i = 0; i < n; i++) {
        const x = output[i];
        const y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        x2 = x1; x1 = x; y2 = y1; y1 = y;
        output[i] = y;
      }
      // A NaN or infinity that got in (bad input upstream) would otherwise stay forever.
      if (!Number.isFinite(x1 + x2 + y1 + y2)) { x1 = x2 = y1 = y2 = 0; }
      st[4 * s] = Math.abs(x1) < DENORMAL ? 0 : x1;
      st[4 * s + 1] = Math.abs(x2) < DENORMAL ? 0 : x2;
      st[4 * s + 2] = Math.abs(y1) < DENORMAL ? 0 : y1;
      st[4 * s + 3] = Math.abs(y2) < DENORMAL ? 0 : y2;
    }
  }
}
