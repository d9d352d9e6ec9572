import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, writeFileSync, copyFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll } from 'vitest';

const script = fileURLToPath(new URL('../../scripts/validate.js', import.meta.url));
const fixtures = fileURLToPath(new URL('../fixtures/scenes/', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'walkthrough-validate-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

/** @param {string[]} args */
function run(...args) {
  const r = spawnSync(process.execPath, [script, ...args], { encoding: 'utf8' });
  return { code: r.status, out: r.stdout, err: r.stderr };
}

/** A WAV header (RIFF, fmt chunk, empty data chunk) with the given channel count, per the RIFF spec. */
function wav(channels) {
  const b = Buffer.alloc(44);
  b.write('RIFF', 0, 'latin1');
  b.writeUInt32LE(36, 4);
  b.write('WAVE', 8, 'latin1');
  b.write('fmt ', 12, 'latin1');
  b.writeUInt32LE(16, 16);
  b.writeUInt16LE(1, 20);
  b.writeUInt16LE(channels, 22);
  b.writeUInt32LE(48000, 24);
  b.writeUInt32LE(48000 * 2 * channels, 28);
  b.writeUInt16LE(2 * channels, 32);
  b.writeUInt16LE(16, 34);
  b.write('data', 36, 'latin1');
  b.writeUInt32LE(0, 40);
  return b;
}

describe('scripts/validate.js', () => {
  it('no arguments or an unknown option is a usage error, exit 2, usage on stderr', () => {
    for (const args of [[], ['--frobnicate']]) {
      const r = run(...args);
      expect(r.code).toBe(2);
      expect(r.err).toContain('usage: node scripts/validate.js FILE...');
    }
    expect(run('--help').code).toBe(0);
  });

  it('the printed Fig. 2 fails with both problems as file:line:column, exit 1, no stack trace', () => {
    const file = join(fixtures, 'paper-fig2-as-printed.json');
    const r = run(file);
    expect(r.code).toBe(1);
    expect(r.out).toContain(`${file}:20:5 error [2].center: duplicate key "center"`);
    expect(r.out).toContain(`${file}:24:51 error [2].channelMapping: a line break inside a string`);
    expect(r.out + r.err).not.toMatch(/\bat .*\.js:\d+/);
  });

  it('the corrected Fig. 2 fails while its audio files are missing, and passes once they exist', () => {
    const dir = join(work, 'fig2');
    mkdirSync(join(dir, 'sounds'), { recursive: true });
    const scene = join(dir, 'scene.json');
    copyFileSync(join(fixtures, 'paper-fig2-corrected.json'), scene);

    const missing = run(scene);
    expect(missing.code).toBe(1);
    expect(missing.out).toContain(`${scene}:15:13 error [1].file: audio file not found: ${join(dir, 'sounds', 'noise.wav')}`);

    writeFileSync(join(dir, 'sounds', 'noise.wav'), wav(1));
    writeFileSync(join(dir, 'sounds', 'oktava1.ogg'), 'not checked beyond existence');
    const ok = run(scene);
    expect(ok.out).toBe(`OK ${scene}: 2 objects, 5 virtual speakers\n`);
    expect(ok.code).toBe(0);
  });

  it('a WAV with too few channels for an array is an error', () => {
    const dir = join(work, 'channels');
    mkdirSync(dir, { recursive: true });
    const scene = join(dir, 's.json');
    writeFileSync(join(dir, 'stereo.wav'), wav(2));
    writeFileSync(scene, JSON.stringify([
      { type: 'room', width: 3, length: 3, height: 3, listenerStart: { x: 1, y: 1 } },
      { type: 'fourChannelArray', center: { x: 1.5, y: 1.5 }, file: 'stereo.wav' },
    ]));
    const r = run(scene);
    expect(r.code).toBe(1);
    expect(r.out).toContain('stereo.wav has 2 channels; a fourChannelArray needs 4');
  });

  it('several files: warnings are printed under OK, and one bad file makes the exit status 1', () => {
    const dir = join(work, 'many');
    mkdirSync(dir, { recursive: true });
    writeFileSync(join(dir, 'a.wav'), wav(1));
    const good = join(dir, 'good.json');
    writeFileSync(good, JSON.stringify([
      { type: 'room', width: 3, length: 3, height: 3, listenerStart: { x: 1, y: 1 } },
      { type: 'mono', position: { x: 9, y: 1 }, file: 'a.wav' },
    ]));
    const r = run(good, join(dir, 'absent.json'));
    expect(r.code).toBe(1);
    expect(r.out).toContain(`OK ${good}: 1 object, 1 virtual speaker, 1 warning`);
    expect(r.out).toMatch(/warning \[1\]\.position: .*x = 9 > width 3/);
    expect(r.out).toContain('absent.json: error: cannot read the file: no such file');
  });
});
