// JavaScript shipped to the user: a production build into a temporary folder, split into what the
// first page load fetches (the entry and its static imports) and what loads later (dynamic imports,
// workers, worklets), raw and gzip-compressed.
import { build } from 'vite';
import { mkdtempSync, readFileSync, rmSync, readdirSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative, extname } from 'node:path';
import { gzipSync } from 'node:zlib';

const CODE = new Set(['.js', '.mjs', '.css', '.wasm']);

/** @param {string} dir @returns {string[]} */
function walk(dir) {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? walk(p) : [p];
  });
}

/**
 * @param {string} root  repository
 * @returns {Promise<{initial:{files:number, bytes:number, gzip:number}, lazy:{files:number, bytes:number, gzip:number},
 *   chunks:{file:string, bytes:number, gzip:number, initial:boolean}[]}>}
 */
export async function bundleSize(root) {
  const outDir = mkdtempSync(join(tmpdir(), 'walkthrough-bench-build-'));
  try {
    await build({ root, logLevel: 'error', build: { outDir, emptyOutDir: true, manifest: 'manifest.json' } });
    const manifest = JSON.parse(readFileSync(join(outDir, 'manifest.json'), 'utf8'));
    const initial = new Set();
    const visit = (key) => {
      const m = manifest[key];
      if (!m || initial.has(m.file)) return;
      initial.add(m.file);
      for (const css of m.css ?? []) initial.add(css);
      for (const k of m.imports ?? []) visit(k);
    };
    for (const [key, m] of Object.entries(manifest)) if (m.isEntry) visit(key);
    const chunks = walk(outDir)
      .map((p) => relative(outDir, p))
      .filter((f) => CODE.has(extname(f)))
      .map((file) => {
        const bytes = readFileSync(join(outDir, file));
        return { file, bytes: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length, initial: initial.has(file) };
      })
      .sort((a, b) => b.bytes - a.bytes);
    const sum = (list) => ({ files: list.length, bytes: list.reduce((s, c) => s + c.bytes, 0), gzip: list.reduce((s, c) => s + c.gzip, 0) });
    return { initial: sum(chunks.filter((c) => c.initial)), lazy: sum(chunks.filter((c) => !c.initial)), chunks };
  } finally {
    rmSync(outDir, { recursive: true, force: true });
  }
}
