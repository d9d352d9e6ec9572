import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { OfflineAudioContext } from 'node-web-audio-api';
import { decodeAudioFile } from '../../src/io/decodeAudio.js';
import { encodeWav } from '../../src/io/wav.js';

describe('decodeAudioFile', () => {
  it('returns an OGG loop at the length its stream declares (8 s at 48 kHz)', async () => {
    const ctx = new OfflineAudioContext(1, 128, 48000);
    const bytes = new Uint8Array(readFileSync('scenes/sounds/' + JSON.parse(readFileSync('scenes/paper-fig2.json', 'utf8'))[1].file.split('/').pop()));
    const buf = await decodeAudioFile(ctx, bytes);
    expect(buf.length).toBe(8 * 48000);
  });

  it('leaves a WAV file exactly as written', async () => {
    const ctx = new OfflineAudioContext(1, 128, 48000);
    const x = Float32Array.from({ length: 1000 }, (_, i) => Math.sin(i / 10) / 2);
    const buf = await decodeAudioFile(ctx, encodeWav([x], 48000, { format: 'float32' }));
    expect(buf.length).toBe(1000);
    expect(buf.getChannelData(0)[123]).toBeCloseTo(x[123], 6);
  });
});
