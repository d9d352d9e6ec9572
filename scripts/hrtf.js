#!/usr/bin/env node
// Prints what the app would load from each SOFA (or packed .hrir) file, or why it refuses it.
// Exit status 1 if any file fails. Usage: node scripts/hrtf.js FILE...

import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { readSofaDetailed } from '../src/hrtf/sofa/readSofa.js';
import { isPackedHrir, unpackHrirSet } from '../src/hrtf/packed.js';
import { elevationCoverage } from '../src/hrtf/sofa/coverage.js';

const fmt = (x, d = 1) => (Math.round(x * 10 ** d) / 10 ** d).toString();

async function describe(path) {
  const name = basename(path);
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(path));
  } catch (e) {
    return { ok: false, lines: [`${path}: cannot read the file (${e.code || e.message})`] };
  }
  try {
    let set;
    let report = null;
    if (isPackedHrir(bytes)) set = unpackHrirSet(bytes, name);
    else ({ hrirSet: set, report } = await readSofaDetailed(bytes, { name }));
    const cov = elevationCoverage(set);
    const lines = [`${path}: OK`];
    lines.push(`  convention     ${set.meta.convention}${report ? '' : ' (packed .hrir)'}`);
    lines.push(`  directions     ${set.count}${report && report.mergedDuplicates ? ` (${report.mergedDuplicates} duplicates merged)` : ''}`);
    lines.push(`  taps           ${set.length}${report && report.fileTaps !== set.length ? ` (${report.fileTaps} in the file)` : ''}`);
    lines.push(`  sample rate    ${set.sampleRate} Hz`);
    const dropped = report && report.droppedRadii.length
      ? ` (dropped: ${report.droppedRadii.map((r) => `${r.radius} m × ${r.count}`).join(', ')})` : '';
    lines.push(`  radius         ${set.radius} m${dropped}`);
    lines.push(`  elevation      ${fmt(cov.minElevationDeg)}° … ${fmt(cov.maxElevationDeg)}°${cov.bottomCapMissing ? ' — bottom cap missing' : ''}${cov.topCapMissing ? ' — top cap missing' : ''}`);
    if (report) {
      const d = report.delay;
      lines.push(`  Data.Delay     ${d.applied ? `applied (${d.minSamples}–${d.maxSamples} samples${d.fractional ? ', fractional' : ''})` : d.maxSamples !== 0 ? `uniform ${d.maxSamples} samples, dropped (pure latency)` : 'none'}`);
      if (report.listenerRotated) lines.push('  head frame     rotated from ListenerView/ListenerUp');
      if (report.fromSpectrum) lines.push('  IRs            inverse DFT of the stored spectra');
    } else {
      lines.push(`  Data.Delay     ${set.meta.delay ?? 'n/a'}`);
    }
    for (const [label, key] of [['title', 'title'], ['licence', 'license'], ['author', 'author'], ['organization', 'organization'], ['references', 'references']]) {
      if (set.meta[key]) lines.push(`  ${label.padEnd(14)} ${set.meta[key].replace(/\s+/g, ' ')}`);
    }
    return { ok: true, lines };
  } catch (e) {
    return { ok: false, lines: [`${path}: REJECTED — ${e.message}`] };
  }
}

async function main(paths) {
  if (paths.length === 0) {
    console.error('usage: node scripts/hrtf.js FILE...');
    return 2;
  }
  let failed = 0;
  for (const p of paths) {
    const { ok, lines } = await describe(p);
    (ok ? console.log : console.error)(lines.join('\n'));
    if (!ok) failed++;
  }
  return failed ? 1 : 0;
}

main(process.argv.slice(2)).then((code) => { process.exitCode = code; });
