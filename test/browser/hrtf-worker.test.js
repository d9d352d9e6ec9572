import { describe, it, expect } from 'vitest';
import { loadHrtfFromUrl, createHrtfHolder } from '../../src/hrtf/loadHrtf.js';

// Files under the repo root are served by Vitest's Vite server: hrtf/ as /hrtf/…, public/hrtf/ too.
describe('SOFA parsing in a Web Worker (Chromium)', () => {
  it('loads the MIT KEMAR SOFA file through the worker with the README values', async () => {
    const r = await loadHrtfFromUrl('/hrtf/MIT_KEMAR_normal_pinna.sofa');
    if (!r.ok) throw r.error;
    const set = r.hrirSet;
    expect([set.count, set.length, set.sampleRate, set.radius]).toEqual([710, 512, 44100, 1.4]);
    expect(set.right[100 * 512 + 37]).toBe(0.19354248046875);
    expect(set.left).toBeInstanceOf(Float32Array);
    expect(set.azimuth).toBeInstanceOf(Float64Array);
  });

  it('h5wasm never reaches the page itself: only the worker loads it', () => {
    const names = performance.getEntriesByType('resource').map((e) => e.name);
    expect(names.some((n) => /worker\.js/.test(n))).toBe(true);
    expect(names.filter((n) => /h5wasm|hdf5_util|readSofa/.test(n))).toEqual([]);
  });

  it('a corrupt file comes back as an error result; the holder keeps the good set', async () => {
    const holder = createHrtfHolder();
    const good = await holder.loadUrl('/hrtf/FHK_HRIR_L2354.hrir');
    expect(good.ok).toBe(true);
    const kept = holder.current;
    const bad = await holder.loadUrl('/test/hrtf/fixtures/corrupt/fail-issue-163.sofa');
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.error.message).toMatch(/fail-issue-163\.sofa .*truncated file/);
    expect(holder.current).toBe(kept);
    expect(kept.count).toBe(2354);
  });

  it('the worker still works after rejecting a file', async () => {
    const r = await loadHrtfFromUrl('/hrtf/LISTEN_1002_IRC_1002_C_HRIR.sofa');
    expect(r.ok && r.hrirSet.count).toBe(187);
  });
});
