// Builds the app, serves it with `vite preview` on 127.0.0.1 and hands the URL to the tests.
import { build, preview } from 'vite';

/** @param {{provide: (key: string, value: unknown) => void}} project */
export default async function setup(project) {
  await build({ logLevel: 'warn' });
  const server = await preview({ preview: { host: '127.0.0.1', port: 0, strictPort: false }, logLevel: 'warn' });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new Error('vite preview did not report a URL');
  project.provide('baseUrl', url);
  return async () => { await server.close(); };
}
