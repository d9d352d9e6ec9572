// Baseline 2: Google's Resonance Audio with its room on. Its early reflections and late reverb are
// shared by all sources, so a Resonance "path" is one source and the image order does not apply.
import * as resonanceModule from 'resonance-audio';
import { syntheticScene, ROOM } from './syntheticScene.js';
import { noiseBuffer } from './noise.js';
import { walkPose } from './walk.js';
import { timedRender } from './timedRender.js';
import { orientationVectors } from './webAudioFrame.js';
import { RATE } from './oursCase.js';

const mod = /** @type {any} */ (resonanceModule);
const ResonanceAudio = mod.ResonanceAudio ?? mod.default?.ResonanceAudio;

const MATERIALS = {
  left: 'plaster-smooth', right: 'plaster-smooth', front: 'plaster-smooth', back: 'plaster-smooth',
  down: 'wood-panel', up: 'acoustic-ceiling-tiles',
};

// Resonance's origin is the room's centre, in Web Audio axes.
const toRoom = (p) => [p.x - ROOM.width / 2, p.z - ROOM.height / 2, -(p.y - ROOM.length / 2)];

/**
 * @param {any} scene
 * @param {number} ms
 */
async function rendererReady(scene, ms) {
  const end = performance.now() + ms;
  while (!scene._listener?._renderer?._isRendererReady) {
    if (performance.now() > end) throw new Error(`Resonance Audio: its HRIR renderer did not initialise within ${ms / 1000} s`);
    await new Promise((r) => setTimeout(r, 5));
  }
}

/** @param {import('./oursCase.js').RenderSpec & {resonanceOrder: number}} spec */
export async function runResonance(spec) {
  if (typeof ResonanceAudio !== 'function') throw new Error('resonance-audio did not load (no ResonanceAudio export)');
  const objects = syntheticScene(spec.K).objects;
  const ctx = new OfflineAudioContext({ numberOfChannels: 2, length: Math.ceil(spec.duration * RATE), sampleRate: RATE });
  const b0 = performance.now();
  const scene = new ResonanceAudio(ctx, { ambisonicOrder: spec.resonanceOrder });
  scene.setRoomProperties({ width: ROOM.width, height: ROOM.height, depth: ROOM.length }, MATERIALS);
  scene.output.connect(ctx.destination);
  const noise = noiseBuffer(ctx);
  for (const o of objects) {
    const src = new AudioBufferSourceNode(ctx, { buffer: noise, loop: true });
    const s = scene.createSource();
    s.setPosition(...toRoom(/** @type {any} */ (o).position));
    src.connect(s.input);
    src.start(0);
  }
  const place = (t) => {
    const pose = walkPose(t);
    scene.setListenerPosition(...toRoom(pose));
    const { forward, up } = orientationVectors(pose);
    scene.setListenerOrientation(...forward, ...up);
  };
  place(0);
  const buildMs = performance.now() - b0;
  await rendererReady(scene, spec.timeoutMs);
  const timing = await timedRender(ctx, {
    label: `Resonance order ${spec.resonanceOrder} K=${spec.K}`, timeoutMs: spec.timeoutMs, tick: place,
  });
  return { ...timing, buildMs, paths: spec.K, nodes: null };
}
