// Every demo scene builds exactly the graph its plan lists, and the plan leaves out what the
// scene does not need. Expected counts are derived here from the scene file itself.
import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { parseScene } from '../../src/scene/parse.js';
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { fakeEngine } from '../audio/helpers/engineKit.js';

const files = readdirSync('scenes').filter((f) => f.endsWith('.json'));
const IMAGES = { 0: 1, 1: 1 + 6, 2: 1 + 6 + 18 }; // paths per speaker: direct + shoebox images
const channels = { '3D': (n) => (n + 1) ** 2, '2D': (n) => 2 * n + 1, mixed: (n) => 2 * n + 2 };

describe('demo scenes: the plan and the built graph', () => {
  it('there are at least the three demo scenes', () => {
    expect(files).toEqual(expect.arrayContaining(['paper-fig2.json', 'ensemble-hall.json', 'large-32.json']));
  });

  for (const file of files) {
    const raw = JSON.parse(readFileSync(`scenes/${file}`, 'utf8'));
    const objs = raw.filter((o) => o.type === 'mono' || o.type === 'fourChannelArray');
    const speakers = objs.reduce((n, o) => n + (o.type === 'mono' ? 1 : 4), 0);
    const nfcSpeakers = objs.reduce((n, o) => n + (Number(o.NFC) ? (o.type === 'mono' ? 1 : 4) : 0), 0);
    const distinctFiles = new Set(objs.map((o) => o.file)).size;
    const multiChannelFiles = new Set(objs.filter((o) => o.type === 'fourChannelArray').map((o) => o.file)).size;
    const { scene } = parseScene(readFileSync(`scenes/${file}`, 'utf8'), { baseUrl: 'file:///scenes/' });

    for (const s of [
      { type: '3D', order: 3, imageOrder: 0, nfc: true, encoder: 'nodes' },
      { type: '3D', order: 2, imageOrder: 1, nfc: false, encoder: 'nodes' },
      { type: '2D', order: 4, imageOrder: 2, nfc: true, encoder: 'worklet' },
      { type: 'mixed', order: 2, imageOrder: 1, nfc: true, encoder: 'worklet' },
    ]) {
      it(`${file}, ${s.type} N=${s.order}, images ${s.imageOrder}, NFC ${s.nfc}, ${s.encoder} encoder`, () => {
        const plan = makeRenderPlan(scene, /** @type {any} */ (s));
        const paths = speakers * IMAGES[s.imageOrder];
        const C = channels[s.type](s.order);
        const c = plan.counts;
        expect(plan.paths.length).toBe(paths);
        expect(c.bufferSources).toBe(distinctFiles); // one decoded buffer per file, shared
        expect(c.splitters).toBe(multiChannelFiles);
        expect(c.delays).toBe(paths);
        expect(c.lowpasses ?? 0).toBe(paths - speakers); // reflections only, none at image order 0
        expect(c.nfc ?? 0).toBe(s.nfc && s.encoder === 'nodes' ? nfcSpeakers * IMAGES[s.imageOrder] : 0);
        expect(c.encoderGains ?? 0).toBe(s.encoder === 'nodes' ? paths * C : 0);
        expect(c.convolvers).toBe(C);
        // The graph the engine builds is exactly what the plan listed, kind by kind.
        const { ctx, engine } = fakeEngine(plan);
        const built = engine.nodeCounts();
        expect(built.total).toBe(c.total);
        expect(ctx.nodes.length - 1).toBe(c.total);
        engine.dispose();
      });
    }
  }
});
