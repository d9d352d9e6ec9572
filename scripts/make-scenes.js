// Regenerates every demo scene: scenes/*.json and the audio in scenes/sounds/.
//   node scripts/make-scenes.js [--keep-wav DIR]
// Synthesis is seeded and uses only deterministic arithmetic, so the JSON and the 16-bit WAV
// intermediates are the same bytes on every run; their SHA-256 go to scenes/sounds/manifest.json.
// The OGG files come from sox (repeatable mode, -R) and libvorbis: identical on this machine's
// versions, but another libvorbis may encode differently. Needs sox (and espeak-ng for the voice).

import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { encodeWav } from '../src/io/wav.js';
import { DEMO_LOOP, loopFrames } from './synth/loop.js';
import { SOURCES, renderSource, LOOP_MAX_PEAK } from './synth/sources.js';
import { recordArray } from './synth/cardioid-array.js';
import { paperFig2 } from './synth/scenes/paper-fig2.js';
import { ensembleHall } from './synth/scenes/ensemble-hall.js';
import { large32 } from './synth/scenes/large-32.js';
import { formatSceneJson } from './synth/scene-json.js';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const SCENES_DIR = join(ROOT, 'scenes');
// Vorbis quality (-C): 5 is ~ 80 kbit/s a channel. Arrays get 6: their inter-channel differences
// are the point, and Vorbis couples channel pairs more coarsely at low quality.
const QUALITY_MONO = 5;
const QUALITY_ARRAY = 6;

const sha256 = (bytes) => createHash('sha256').update(bytes).digest('hex');

function sox(args) {
  try {
    execFileSync('sox', args, { stdio: ['ignore', 'ignore', 'pipe'] });
  } catch (err) {
    const why = err.code === 'ENOENT' ? 'sox is not installed (apt-get install sox libsox-fmt-all)' : String(err.stderr || err.message).trim();
    throw new Error(`make-scenes: sox ${args.join(' ')} failed: ${why}`);
  }
}

function soxVersion() {
  return execFileSync('sox', ['--version'], { encoding: 'utf8' }).trim().replace(/^sox:\s*/, '');
}

function parseArgs(argv) {
  const opts = { keepWav: null };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--keep-wav' && argv[i + 1]) opts.keepWav = resolve(argv[++i]);
    else throw new Error(`make-scenes: unknown argument "${argv[i]}" (usage: make-scenes.js [--keep-wav DIR])`);
  }
  return opts;
}

function peakOf(channels) {
  let m = 0;
  for (const ch of channels) for (const v of ch) m = Math.max(m, Math.abs(v));
  return m;
}

function rmsOf(channels) {
  let e = 0;
  let n = 0;
  for (const ch of channels) { for (const v of ch) e += v * v; n += ch.length; }
  return Math.sqrt(e / n);
}

function main() {
  const opts = parseArgs(process.argv.slice(2));
  const wavDir = opts.keepWav ?? mkdtempSync(join(tmpdir(), 'walkthrough-scenes-'));
  mkdirSync(wavDir, { recursive: true });
  mkdirSync(join(SCENES_DIR, 'sounds'), { recursive: true });
  const fs = DEMO_LOOP.sampleRate;
  const manifest = {
    generator: 'scripts/make-scenes.js',
    sox: soxVersion(),
    sampleRate: fs,
    loopSeconds: loopFrames(DEMO_LOOP) / fs,
    bpm: DEMO_LOOP.bpm,
    files: /** @type {Record<string, object>} */ ({}),
  };

  const encode = (file, channels, quality, extra) => {
    const wav = encodeWav(channels.map((c) => Float32Array.from(c)), fs, { format: 'pcm16' });
    const wavPath = join(wavDir, file.replace(/^sounds\//, '').replace(/\.ogg$/, '.wav'));
    writeFileSync(wavPath, wav);
    const out = join(SCENES_DIR, file);
    sox(['-R', '-D', wavPath, '-C', String(quality), out]);
    const ogg = readFileSync(out);
    manifest.files[file] = {
      channels: channels.length, ...extra,
      peak: +peakOf(channels).toFixed(4), rms: +rmsOf(channels).toFixed(4),
      wavSha256: sha256(wav), oggSha256: sha256(ogg), oggBytes: ogg.length,
    };
    console.log(`${file}: ${channels.length} ch, ${(ogg.length / 1024).toFixed(0)} KiB`);
  };

  try {
    /** @type {Record<string, Float64Array>} */
    const loops = {};
    for (const [name, def] of Object.entries(SOURCES)) {
      loops[name] = renderSource(name);
      encode(`sounds/${name}.ogg`, [loops[name]], QUALITY_MONO, { source: name, seed: def.seed, description: def.description });
    }

    for (const scene of [paperFig2(), ensembleHall(), large32()]) {
      for (const rec of scene.recordings) {
        const capsules = recordArray(rec.array, rec.sources.map((s) => ({ ...s, signal: loops[s.loop] })), fs);
        // One gain for all four channels keeps the level differences between capsules.
        const g = LOOP_MAX_PEAK / peakOf(capsules);
        const fileChannels = rec.channelOrder.map((speaker) => capsules[speaker - 1].map((v) => v * g));
        encode(rec.file, fileChannels, QUALITY_ARRAY, {
          array: rec.array, channelOrder: rec.channelOrder, recorded: rec.sources.map((s) => s.loop), normalisationGain: +g.toFixed(6),
        });
      }
      writeFileSync(join(SCENES_DIR, `${scene.name}.json`), formatSceneJson(scene.objects));
      console.log(`scenes/${scene.name}.json: ${scene.objects.length - 1} objects`);
    }
    writeFileSync(join(SCENES_DIR, 'sounds', 'manifest.json'), JSON.stringify(manifest, null, 2) + '\n');
  } finally {
    if (!opts.keepWav) rmSync(wavDir, { recursive: true, force: true });
  }
}

main();
