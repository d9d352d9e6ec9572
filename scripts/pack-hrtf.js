#!/usr/bin/env node
// Packs SOFA files into the app's compact .hrir format (src/hrtf/packed.js).
//   node scripts/pack-hrtf.js                  → the bundled defaults into public/hrtf/
//   node scripts/pack-hrtf.js IN.sofa OUT.hrir  → one file
// The bundled sets get their real licence and citation in the metadata: the SOFA files themselves
// say "No license provided" (MIT) or only "CC 3.0 BY-SA", which is not what a user must be told.

import { readFile, writeFile, mkdir } from 'node:fs/promises';
import { dirname, basename, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { readSofa } from '../src/hrtf/sofa/readSofa.js';
import { packHrirSet, unpackHrirSet } from '../src/hrtf/packed.js';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

const BUNDLED = [
  {
    sofa: 'hrtf/FHK_HRIR_L2354.sofa',
    out: 'public/hrtf/FHK_HRIR_L2354.hrir',
    meta: {
      title: 'Neumann KU 100 (FH Köln, 2354-point Lebedev grid)',
      license: 'CC BY-SA 3.0 (https://creativecommons.org/licenses/by-sa/3.0/); filters derived from it are CC BY-SA 3.0 too',
      citation: 'B. Bernschütz, "A spherical far field HRIR/HRTF compilation of the Neumann KU 100," AIA-DAGA 2013',
    },
  },
  {
    sofa: 'hrtf/MIT_KEMAR_normal_pinna.sofa',
    out: 'public/hrtf/MIT_KEMAR_normal_pinna.hrir',
    meta: {
      title: 'MIT KEMAR, normal pinna',
      license: 'Copyright 1994 MIT Media Laboratory; free use, provided the authors are cited',
      citation: 'W. G. Gardner and K. D. Martin, "HRTF measurements of a KEMAR," J. Acoust. Soc. Am. 97(6), 1995',
    },
  },
];

async function pack(sofaPath, outPath, extraMeta = {}) {
  const bytes = new Uint8Array(await readFile(sofaPath));
  const set = await readSofa(bytes, { name: basename(sofaPath) });
  /** @type {Record<string, string>} */
  const meta = { ...set.meta, ...extraMeta };
  if (extraMeta.license) meta.fileLicense = set.meta.license;
  const packed = packHrirSet({ ...set, meta: /** @type {typeof set.meta} */ (meta) });
  unpackHrirSet(packed, basename(outPath)); // refuse to write what the app would refuse to read
  await mkdir(dirname(outPath), { recursive: true });
  await writeFile(outPath, packed);
  console.log(`${basename(sofaPath)} → ${outPath}: ${set.count} directions × ${set.length} taps @ ${set.sampleRate} Hz, ${(packed.length / 1024).toFixed(0)} KiB`);
}

async function main(args) {
  if (args.length === 0) {
    for (const b of BUNDLED) await pack(resolve(root, b.sofa), resolve(root, b.out), b.meta);
    return;
  }
  if (args.length !== 2) throw new Error('usage: node scripts/pack-hrtf.js [IN.sofa OUT.hrir]');
  await pack(args[0], args[1]);
}

main(process.argv.slice(2)).catch((e) => {
  console.error(`pack-hrtf: ${e.message}`);
  process.exit(1);
});
