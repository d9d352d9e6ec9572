// Serves a repository folder at a URL prefix in dev/preview and copies it into the build, so the
// demo scenes keep their audio next to them (relative `file` paths work in the CLI and the page).
import { createReadStream, statSync, cpSync, existsSync } from 'node:fs';
import { join, normalize, extname, resolve } from 'node:path';

const TYPES = {
  '.json': 'application/json', '.ogg': 'audio/ogg', '.flac': 'audio/flac', '.wav': 'audio/wav',
  '.sofa': 'application/octet-stream', '.hrir': 'application/octet-stream', '.txt': 'text/plain',
};

/**
 * @param {string} folder  folder relative to the project root
 * @param {string} prefix  URL prefix, e.g. '/scenes/'
 * @returns {import('vite').Plugin}
 */
export function serveFolder(folder, prefix) {
  let root = process.cwd();
  let outDir = 'dist';
  let building = false;
  /** @param {any} server */
  const middleware = (server) => {
    server.middlewares.use((req, res, next) => {
      const url = decodeURIComponent((req.url || '').split('?')[0]);
      if (!url.startsWith(prefix)) return next();
      const base = resolve(root, folder);
      const file = normalize(join(base, url.slice(prefix.length)));
      if (!file.startsWith(base)) return next();
      let st;
      try { st = statSync(file); } catch { return next(); }
      if (!st.isFile()) return next();
      res.setHeader('Content-Type', TYPES[extname(file)] || 'application/octet-stream');
      res.setHeader('Content-Length', String(st.size));
      createReadStream(file).pipe(res);
    });
  };
  return {
    name: `serve-folder:${folder}`,
    configResolved(config) {
      root = config.root;
      outDir = config.build.outDir;
      // Vitest's dev servers run closeBundle too, with a placeholder outDir: copy on builds only.
      building = config.command === 'build';
    },
    configureServer: middleware,
    configurePreviewServer: middleware,
    closeBundle() {
      if (!building) return;
      const src = resolve(root, folder);
      if (existsSync(src)) cpSync(src, resolve(root, outDir, prefix.replace(/^\/|\/$/g, '')), { recursive: true });
    },
  };
}
