// Paths of the SOFA files the HRTF tests read (bundled in the repo, so CI needs nothing else).
import { readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

export const repoRoot = fileURLToPath(new URL('../..', import.meta.url));
export const hrtfDir = join(repoRoot, 'hrtf');
export const corruptDir = fileURLToPath(new URL('./fixtures/corrupt', import.meta.url));

/** @param {string} file  name inside hrtf/ */
export function bundled(file) {
  return new Uint8Array(readFileSync(join(hrtfDir, file)));
}

export function corruptFiles() {
  return readdirSync(corruptDir).filter((f) => f.endsWith('.sofa')).sort();
}
