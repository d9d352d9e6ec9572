import { describe, it, expect } from 'vitest';
import { createServer } from 'node:http';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadHrtfFromBytes, loadHrtfFromUrl, createHrtfHolder } from '../../src/hrtf/loadHrtf.js';
import { HrtfError } from '../../src/hrtf/sofa/HrtfError.js';
import { bundled, corruptDir, repoRoot } from './files.js';

const corrupt = () => new Uint8Array(readFileSync(join(corruptDir, 'fail-issue-163.sofa')));
const packedKu100 = () => new Uint8Array(readFileSync(join(repoRoot, 'public/hrtf/FHK_HRIR_L2354.hrir')));

describe('loadHrtfFromBytes (Node: SOFA read directly, packed decoded in place)', () => {
  it('a SOFA file gives {ok:true, hrirSet}', async () => {
    const r = await loadHrtfFromBytes(bundled('MIT_KEMAR_normal_pinna.sofa'), 'kemar.sofa');
    expect(r.ok).toBe(true);
    expect(r.ok && r.hrirSet.count).toBe(710);
  });

  it('a packed default gives the same numbers as its SOFA source', async () => {
    const a = await loadHrtfFromBytes(packedKu100(), 'ku100.hrir');
    const b = await loadHrtfFromBytes(bundled('FHK_HRIR_L2354.sofa'), 'ku100.sofa');
    expect(a.ok && b.ok).toBe(true);
    if (a.ok && b.ok) expect(Array.from(a.hrirSet.left.subarray(0, 128))).toEqual(Array.from(b.hrirSet.left.subarray(0, 128)));
  });

  it('corrupt, empty and wrongly typed input give {ok:false, error: HrtfError}, never a throw', async () => {
    for (const [bytes, pattern] of [[corrupt(), /truncated/], [new Uint8Array(0), /empty/], ['nope', /expected file bytes/]]) {
      const r = await loadHrtfFromBytes(/** @type {any} */ (bytes), 'f.sofa');
      expect(r.ok).toBe(false);
      if (!r.ok) {
        expect(r.error).toBeInstanceOf(HrtfError);
        expect(r.error.message).toMatch(pattern);
      }
    }
  });

  it('an ArrayBuffer is accepted as well as a Uint8Array', async () => {
    const r = await loadHrtfFromBytes(packedKu100().buffer, 'ku100.hrir');
    expect(r.ok).toBe(true);
  });
});

describe('the holder keeps the last good HRTF when a new one fails', () => {
  it('good → corrupt → current is still the good one; the failure is reported', async () => {
    const holder = createHrtfHolder();
    expect(holder.current).toBeNull();
    const first = await holder.loadBytes(packedKu100(), 'ku100.hrir');
    expect(first.ok).toBe(true);
    const good = holder.current;
    const second = await holder.loadBytes(corrupt(), 'broken.sofa');
    expect(second.ok).toBe(false);
    expect(holder.current).toBe(good);
  });
});

describe('loadHrtfFromUrl', () => {
  it('fetches a file over HTTP, names it after the URL, and reports HTTP errors', async () => {
    const server = createServer((req, res) => {
      if (req.url === '/hrtf/kemar.sofa') {
        res.end(bundled('MIT_KEMAR_normal_pinna.sofa'));
      } else {
        res.statusCode = 404;
        res.end();
      }
    });
    await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
    const { port } = /** @type {import('node:net').AddressInfo} */ (server.address());
    try {
      const ok = await loadHrtfFromUrl(`http://127.0.0.1:${port}/hrtf/kemar.sofa`);
      expect(ok.ok).toBe(true);
      expect(ok.ok && ok.hrirSet.meta.source).toBe('kemar.sofa');
      const missing = await loadHrtfFromUrl(`http://127.0.0.1:${port}/hrtf/none.sofa`);
      expect(missing.ok).toBe(false);
      expect(!missing.ok && missing.error.message).toMatch(/HTTP 404/);
    } finally {
      await new Promise((resolve) => server.close(resolve));
    }
  });

  it('an unreachable server is an error result, not a rejection', async () => {
    const r = await loadHrtfFromUrl('http://127.0.0.1:1/x.sofa');
    expect(r.ok).toBe(false);
    expect(!r.ok && r.error.message).toMatch(/Cannot fetch/);
  });
});
