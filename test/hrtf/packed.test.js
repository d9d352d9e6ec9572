import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { readSofa } from '../../src/hrtf/sofa/readSofa.js';
import { packHrirSet, unpackHrirSet, isPackedHrir, crc32 } from '../../src/hrtf/packed.js';
import { HrtfError } from '../../src/hrtf/sofa/HrtfError.js';
import { bundled, repoRoot } from './files.js';

const sameBits = (a, b) => {
  if (a.length !== b.length || a.constructor !== b.constructor) return false;
  const x = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  const y = new Uint8Array(b.buffer, b.byteOffset, b.byteLength);
  for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return false;
  return true;
};

const expectSameSet = (got, want) => {
  for (const k of ['sampleRate', 'length', 'count', 'radius']) expect(got[k]).toBe(want[k]);
  for (const k of ['azimuth', 'elevation', 'left', 'right']) expect(sameBits(got[k], want[k])).toBe(true);
  expect(got.meta).toEqual(want.meta);
};

describe('packed .hrir format', async () => {
  const kemar = await readSofa(bundled('MIT_KEMAR_normal_pinna.sofa'));
  const ku100 = await readSofa(bundled('FHK_HRIR_L2354.sofa'));

  it('CRC-32 of "123456789" is the standard check value 0xCBF43926', () => {
    expect(crc32(new TextEncoder().encode('123456789'))).toBe(0xcbf43926);
  });

  it('SOFA → pack → unpack is bit-exact (KEMAR and KU100)', () => {
    for (const set of [kemar, ku100]) expectSameSet(unpackHrirSet(packHrirSet(set)), set);
  });

  it('directions exactly at azimuth ±180° and the poles survive packing (float32 rounds them outward)', () => {
    const set = { ...kemar, azimuth: Float64Array.from(kemar.azimuth), elevation: Float64Array.from(kemar.elevation) };
    set.azimuth[0] = Math.PI; set.elevation[0] = 0;
    set.azimuth[1] = -Math.PI; set.elevation[1] = -Math.PI / 2;
    set.azimuth[2] = 0; set.elevation[2] = Math.PI / 2;
    const back = unpackHrirSet(packHrirSet(set));
    expect(Math.fround(back.azimuth[0])).toBe(Math.fround(Math.PI));
    expect(Math.fround(back.elevation[1])).toBe(Math.fround(-Math.PI / 2));
    expect(Math.fround(back.elevation[2])).toBe(Math.fround(Math.PI / 2));
  });

  it('the file size is the header plus float32 directions and IRs, and the magic is "WTHR"', () => {
    const bytes = packHrirSet(kemar);
    const json = new DataView(bytes.buffer).getUint32(8, true);
    expect(bytes.length).toBe(12 + json + 4 * (2 * 710 + 2 * 710 * 512) + 4);
    expect(new TextDecoder().decode(bytes.subarray(0, 4))).toBe('WTHR');
    expect(isPackedHrir(bytes)).toBe(true);
  });

  it('the shipped defaults in public/hrtf/ equal the bundled SOFA files, data-wise', () => {
    const shipped = unpackHrirSet(new Uint8Array(readFileSync(join(repoRoot, 'public/hrtf/FHK_HRIR_L2354.hrir'))));
    for (const k of ['azimuth', 'elevation', 'left', 'right']) expect(sameBits(shipped[k], ku100[k])).toBe(true);
    expect(shipped.meta.license).toMatch(/CC BY-SA 3\.0/);
  });

  const bytes = packHrirSet(kemar);
  const rejects = (b, pattern) => {
    let err = null;
    try { unpackHrirSet(b, 'x.hrir'); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(HrtfError);
    expect(err.message).toMatch(pattern);
  };

  it('truncated files are rejected at any cut', () => {
    for (const cut of [0, 3, 10, 15, 100, bytes.length / 2, bytes.length - 5, bytes.length - 1]) rejects(bytes.slice(0, cut), /^x\.hrir: /);
  });

  it('one garbled byte anywhere is caught by the checksum', () => {
    for (const at of [20, 5000, bytes.length - 10]) {
      const b = bytes.slice();
      b[at] ^= 0x40;
      rejects(b, /checksum mismatch/);
    }
  });

  it('wrong magic, a future version, and a lying JSON length are named', () => {
    const magic = bytes.slice();
    magic[0] = 0;
    rejects(magic, /magic "WTHR" missing/);
    const version = bytes.slice();
    new DataView(version.buffer).setUint32(4, 2, true);
    rejects(version, /version 2 is not supported/);
    const json = bytes.slice();
    new DataView(json.buffer).setUint32(8, 0x7fffffff, true);
    rejects(json, /header claims/);
  });

  it('a consistent file whose content is implausible is refused by the shared validator', () => {
    const bad = { ...kemar, left: kemar.left.slice() };
    bad.left[5] = -231;
    expect(() => packHrirSet(bad)).toThrow(/-231/);
  });
});
