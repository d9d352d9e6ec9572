// The denormal row: sound, then a long silence, in one render. If recursive state (NFC filters,
// reflection low-passes, the worklets' lanes) decayed into subnormal floats, the silent stretch
// would cost more render-thread CPU per audio second than the sound did (the Node-side version is
// test/extreme/denormal-bench.js). The Node side reads the CPU at the probes named here.
import { buildOurs, RATE } from './oursCase.js';
import { noiseBuffer } from './noise.js';
import { timedRender } from './timedRender.js';

/** Long enough for the longest path delay, the decoder filters and the NFC filters to ring out. */
export const TAIL_SECONDS = 0.5;

/**
 * @param {import('./oursCase.js').RenderSpec & {soundSeconds:number}} spec  duration = sound + tail + silence
 */
export async function runSilence(spec) {
  if (!(spec.soundSeconds > 0 && spec.duration > spec.soundSeconds + TAIL_SECONDS + 0.1)) {
    throw new RangeError(`runSilence: need 0 < soundSeconds and duration > soundSeconds + ${TAIL_SECONDS + 0.1} s, got ${spec.soundSeconds}, ${spec.duration}`);
  }
  // One buffer as long as the render, noise then zeros: the engine loops its sources, this never wraps.
  const source = (/** @type {BaseAudioContext} */ ctx) => {
    const length = /** @type {OfflineAudioContext} */ (ctx).length;
    const b = ctx.createBuffer(1, length, ctx.sampleRate);
    const n = Math.round(spec.soundSeconds * ctx.sampleRate);
    b.getChannelData(0).set(noiseBuffer(ctx, spec.soundSeconds).getChannelData(0).subarray(0, n));
    return b;
  };
  const { ctx, plan, engine } = await buildOurs({ ...spec, still: true }, source);
  const silenceFrom = spec.soundSeconds + TAIL_SECONDS;
  let subnormal = 0, silentPeak = 0;
  const timing = await timedRender(ctx, {
    label: `silence after sound, ${spec.type} N=${spec.order} io=${spec.imageOrder} K=${spec.K}`,
    timeoutMs: spec.timeoutMs,
    marks: { soundEnd: spec.soundSeconds, silence: silenceFrom },
    onRendered: (b) => {
      for (let c = 0; c < b.numberOfChannels; c++) {
        const x = b.getChannelData(c);
        for (let i = Math.round(silenceFrom * RATE); i < x.length; i++) {
          const v = Math.abs(x[i]);
          if (v > silentPeak || Number.isNaN(v)) silentPeak = Number.isNaN(v) ? Infinity : v;
          if (v !== 0 && v < 2 ** -126) subnormal++;
        }
      }
    },
  });
  engine.dispose();
  const q = 128 / RATE;
  return {
    ...timing, paths: plan.paths.length, encoder: plan.settings.encoder, soundSeconds: spec.soundSeconds, silenceFrom,
    // Between the probes: the first one sits at quantum 1, the last one quantum before the end.
    soundSpan: Math.round(spec.soundSeconds / q) * q - q,
    silenceSpan: (Math.floor(ctx.length / 128) - 1) * q - Math.round(silenceFrom / q) * q,
    subnormal, silentPeak,
  };
}
