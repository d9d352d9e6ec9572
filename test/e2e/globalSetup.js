// Builds the app into a fresh temporary folder (parallel runs never share a dist/), serves it with
// `vite preview` on 127.0.0.1 and hands the URL to the tests.
import { build, preview } from 'vite';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

/** @param {{provide: (key: string, value: unknown) => void}} project */
export default async function setup(project) {
  const outDir = mkdtempSync(join(tmpdir(), 'walkthrough-e2e-'));
  await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  const server = await preview({ build: { outDir }, preview: { host: '127.0.0.1', port: 0, strictPort: false }, logLevel: 'warn' });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new Error('vite preview did not report a URL');
  project.provide('baseUrl', url);
  return async () => {
    await server.close();
    rmSync(outDir, { recursive: true, force: true });
  };
}
