// Measures the binaural output's RMS per ear (status display and the end-to-end test hook).

export class LevelMeter {
  /** @param {BaseAudioContext} ctx */
  constructor(ctx) {
    this.input = ctx.createGain();
    this.output = this.input;
    this.splitter = ctx.createChannelSplitter(2);
    this.analysers = [ctx.createAnalyser(), ctx.createAnalyser()];
    this.input.connect(this.splitter);
    this.analysers.forEach((a, i) => { a.fftSize = 2048; this.splitter.connect(a, i); });
    this.scratch = new Float32Array(2048);
  }

  /** @returns {{left:number, right:number}} */
  rms() {
    const [left, right] = this.analysers.map((a) => {
      a.getFloatTimeDomainData(this.scratch);
      let s = 0;
      for (let i = 0; i < this.scratch.length; i++) s += this.scratch[i] * this.scratch[i];
      return Math.sqrt(s / this.scratch.length);
    });
    return { left, right };
  }
}
