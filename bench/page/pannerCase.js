// Baseline 1: one PannerNode (HRTF) per propagation path, placed where our plan puts the direct
// sound and its image sources. Only the panner: no delay line, no reflection low-pass, no
// directivity, so the baseline does less work per path than our chains.
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { syntheticScene } from './syntheticScene.js';
import { noiseBuffer } from './noise.js';
import { walkPose } from './walk.js';
import { timedRender } from './timedRender.js';
import { toWebAudio, orientationVectors } from './webAudioFrame.js';
import { RATE } from './oursCase.js';

// Chromium loads its HRTF database per sample rate; an offline render whose panner waits for it
// sometimes never finishes. This context is never rendered: it only keeps the 48 kHz database loaded.
let holder = null;
export function holdHrtfDatabase() {
  if (!holder) {
    const ctx = new OfflineAudioContext(2, 128, RATE);
    const p = new PannerNode(ctx, { panningModel: 'HRTF' });
    p.connect(ctx.destination);
    holder = { ctx, p };
  }
  return holder;
}

/** @param {import('./oursCase.js').RenderSpec} spec */
export async function runPanner(spec) {
  holdHrtfDatabase();
  const scene = syntheticScene(spec.K);
  const plan = makeRenderPlan(scene, { type: '3D', order: 1, imageOrder: spec.imageOrder, nfc: false });
  const ctx = new OfflineAudioContext({ numberOfChannels: 2, length: Math.ceil(spec.duration * RATE), sampleRate: RATE });
  const b0 = performance.now();
  const noise = noiseBuffer(ctx);
  const sources = plan.buffers.map(() => {
    const s = new AudioBufferSourceNode(ctx, { buffer: noise, loop: true });
    return s;
  });
  for (const path of plan.paths) {
    const [x, y, z] = toWebAudio(path.position);
    const panner = new PannerNode(ctx, {
      panningModel: 'HRTF', distanceModel: 'inverse', refDistance: 1, rolloffFactor: 1,
      positionX: x, positionY: y, positionZ: z,
    });
    sources[plan.speakers[path.speakerIndex].bufferIndex].connect(panner);
    panner.connect(ctx.destination);
  }
  const place = (t) => {
    const pose = walkPose(t);
    const l = ctx.listener;
    const [x, y, z] = toWebAudio(pose);
    const { forward, up } = orientationVectors(pose);
    l.positionX.setValueAtTime(x, t); l.positionY.setValueAtTime(y, t); l.positionZ.setValueAtTime(z, t);
    l.forwardX.setValueAtTime(forward[0], t); l.forwardY.setValueAtTime(forward[1], t); l.forwardZ.setValueAtTime(forward[2], t);
    l.upX.setValueAtTime(up[0], t); l.upY.setValueAtTime(up[1], t); l.upZ.setValueAtTime(up[2], t);
  };
  place(0);
  for (const s of sources) s.start(0);
  const buildMs = performance.now() - b0;
  const timing = await timedRender(ctx, {
    label: `PannerNode io=${spec.imageOrder} K=${spec.K}`, timeoutMs: spec.timeoutMs, tick: place,
  });
  return { ...timing, buildMs, paths: plan.paths.length, nodes: sources.length + plan.paths.length };
}
