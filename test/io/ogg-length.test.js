import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { oggLength, oggDecodedFrames } from '../../src/io/ogg-length.js';

// A minimal Ogg page, built here from RFC 3533 (the CRC is not checked by the reader).
function page({ serial = 1, granule = 0n, packet }) {
  const segs = [];
  let left = packet.length;
  while (left >= 255) { segs.push(255); left -= 255; }
  segs.push(left);
  const head = new Uint8Array(27 + segs.length);
  const v = new DataView(head.buffer);
  head.set([0x4f, 0x67, 0x67, 0x53], 0);
  v.setBigInt64(6, granule, true);
  v.setUint32(14, serial, true);
  head[26] = segs.length;
  head.set(segs, 27);
  return Uint8Array.from([...head, ...packet]);
}

const vorbisId = (rate) => {
  const p = new Uint8Array(30);
  p.set([1, ...[...'vorbis'].map((c) => c.charCodeAt(0))], 0);
  new DataView(p.buffer).setUint32(12, rate, true);
  return p;
};

describe('oggLength', () => {
  it('reads the last granule position of a Vorbis stream, ignoring -1 pages and other streams', () => {
    const file = Uint8Array.from([
      ...page({ packet: vorbisId(44100) }),
      ...page({ granule: 1000n, packet: new Uint8Array(300) }),
      ...page({ granule: -1n, packet: new Uint8Array(10) }),
      ...page({ granule: 2500n, packet: new Uint8Array(10) }),
      ...page({ serial: 9, granule: 99999n, packet: new Uint8Array(10) }),
    ]);
    expect(oggLength(file)).toEqual({ codec: 'vorbis', frames: 2500, sampleRate: 44100 });
    expect(oggDecodedFrames(file, 48000)).toBe(Math.round(2500 * 48000 / 44100));
  });

  it('subtracts the Opus pre-skip', () => {
    const head = new Uint8Array(19);
    head.set([...'OpusHead'].map((c) => c.charCodeAt(0)), 0);
    head[10] = 312 & 0xff; head[11] = 312 >> 8;
    const file = Uint8Array.from([...page({ packet: head }), ...page({ granule: 48312n, packet: new Uint8Array(5) })]);
    expect(oggLength(file)).toEqual({ codec: 'opus', frames: 48000, sampleRate: 48000 });
  });

  it('a file written by sox: 8 s at 48 kHz is 384000 frames', () => {
    const bytes = new Uint8Array(readFileSync(new URL('../../scenes/sounds/noise.ogg', import.meta.url)));
    expect(oggLength(bytes)).toEqual({ codec: 'vorbis', frames: 8 * 48000, sampleRate: 48000 });
  });

  it('says clearly what is wrong', () => {
    expect(() => oggLength(new TextEncoder().encode('RIFF....WAVEfmt xxxxxxxxxxxxxxxx'))).toThrow(/no Ogg page at byte 0/);
    expect(() => oggLength(new Uint8Array(0))).toThrow(/empty/);
    expect(() => oggLength(page({ packet: new Uint8Array(40) }))).toThrow(/neither Vorbis nor Opus/);
  });
});
