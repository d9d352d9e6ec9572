// "Voice": short spoken phrases, one per bar, from espeak-ng (a build-time tool; the result is
// committed). espeak-ng writes 22.05 kHz; sox resamples with its high-quality rate effect.
// Both run in repeatable mode, so the same text gives the same bytes (checked here with
// espeak-ng 1.51 and SoX 14.4.2).

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { decodeWav } from '../../src/io/wav.js';
import { addCircular, beatFrames, loopFrames } from './loop.js';

export const PHRASES = Object.freeze(['This is the voice.', 'I stand on the stage.', 'Turn your head.', 'Can you find me?']);

/**
 * Speak `text` and return it at `sampleRate`.
 * @param {string} text
 * @param {number} sampleRate
 * @returns {Float64Array}
 */
export function speak(text, sampleRate) {
  const dir = mkdtempSync(join(tmpdir(), 'walkthrough-speech-'));
  try {
    const raw = join(dir, 'raw.wav');
    const wav = join(dir, 'out.wav');
    run('espeak-ng', ['-v', 'en-gb', '-s', '150', '-p', '45', '-w', raw, text]);
    run('sox', ['-R', '-D', raw, '-b', '16', wav, 'rate', '-v', String(sampleRate)]);
    const { channels } = decodeWav(new Uint8Array(readFileSync(wav)));
    return Float64Array.from(channels[0]);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/**
 * One phrase at the start of each bar (cut to a bar if longer).
 * @param {import('./loop.js').LoopSpec} spec
 * @returns {Float64Array}
 */
export function voiceLoop(spec) {
  const out = new Float64Array(loopFrames(spec));
  const bar = beatFrames(spec) * spec.beatsPerBar;
  for (let b = 0; b < spec.bars; b++) {
    const phrase = speak(PHRASES[b % PHRASES.length], spec.sampleRate).subarray(0, bar);
    addCircular(out, phrase, b * bar);
  }
  return out;
}

function run(cmd, args) {
  try {
    execFileSync(cmd, args, { stdio: ['ignore', 'ignore', 'pipe'] });
  } catch (err) {
    const why = err.code === 'ENOENT' ? `${cmd} is not installed (apt-get install ${cmd === 'sox' ? 'sox' : 'espeak-ng'})` : String(err.stderr || err.message).trim();
    throw new Error(`speech: ${cmd} failed: ${why}`);
  }
}
