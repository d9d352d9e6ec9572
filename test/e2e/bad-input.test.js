// Broken scenes and SOFA files are reported where the user looks, and never replace what plays.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import h5wasm from 'h5wasm/node';
import { useWalkthrough, expectFlowing, repoPath, fixturePath } from './support.js';

const brokenScene = repoPath('test/fixtures/scenes/paper-fig2-as-printed.json');
const kemarSofa = repoPath('hrtf/MIT_KEMAR_normal_pinna.sofa');
const corruptSofa = repoPath('test/hrtf/fixtures/corrupt/fail-issue-163.sofa');

/**
 * Where the figure as printed breaks, found by a scan written for this test: the second `"center"`
 * key, and the first line break met inside a string. Lines and columns 1-based.
 */
function brokenSpots(text) {
  const lines = text.split('\n');
  const centers = [];
  lines.forEach((l, i) => { const c = l.indexOf('"center"'); if (c >= 0) centers.push({ line: i + 1, column: c + 1 }); });
  let inString = false;
  let escaped = false;
  let line = 1;
  let column = 0;
  let lineBreak = null;
  for (const ch of text) {
    column++;
    if (inString && ch === '\n') { lineBreak = { line, column }; break; }
    if (ch === '\n') { line++; column = 0; continue; }
    if (escaped) escaped = false;
    else if (inString && ch === '\\') escaped = true;
    else if (ch === '"') inString = !inString;
  }
  return { duplicate: centers[1], lineBreak };
}

/** The SOFA global attributes the page may build its title from (read here with h5wasm directly). */
async function sofaAttributes(path) {
  await h5wasm.ready;
  const f = new h5wasm.File(path, 'r');
  try {
    const text = (k) => { const v = f.attrs[k]?.value; return typeof v === 'string' ? v.trim() : ''; };
    return { title: text('Title'), database: text('DatabaseName'), listener: text('ListenerShortName'), license: text('License') };
  } finally {
    f.close();
  }
}

const { page, errors } = useWalkthrough({ play: true });

describe('the paper figure as printed (not valid JSON)', () => {
  const spots = brokenSpots(readFileSync(brokenScene, 'utf8'));

  it('is broken where this test expects', () => {
    expect(spots.duplicate).toBeTruthy();
    expect(spots.lineBreak).toBeTruthy();
  });

  it('shows the problems with line and column, and keeps the previous scene', async () => {
    await page.evaluate(() => { const w = /** @type {any} */ (window); w.__sceneBefore = w.__walkthrough.app.scene; });
    await page.setInputFiles('#scene-file', brokenScene);
    await page.waitForSelector('#problems:not([hidden])', { timeout: 10_000 });
    const text = await page.textContent('#problems');
    expect(text).toContain('paper-fig2-as-printed.json was not loaded');
    expect(text).toContain('previous scene keeps playing');
    expect(text).toMatch(new RegExp(`line ${spots.duplicate.line}:${spots.duplicate.column} .*duplicate key "center"`));
    expect(text).toMatch(new RegExp(`line ${spots.lineBreak.line}:${spots.lineBreak.column} .*line break`));
    const items = await page.$$eval('#problems li', (li) => li.length);
    expect(items).toBeGreaterThanOrEqual(2);
    expect(await page.evaluate(() => { const w = /** @type {any} */ (window); return w.__walkthrough.app.scene === w.__sceneBefore; })).toBe(true);
  });

  it('lets the sound play on', async () => {
    expect(await page.evaluate(() => /** @type {any} */ (window).__walkthrough.status().state)).toBe('running');
    await expectFlowing(page);
  });

  it('closes the panel with Dismiss', async () => {
    await page.click('#problems button');
    expect(await page.isHidden('#problems')).toBe(true);
  });
});

describe('a scene chosen without its audio file', () => {
  it('names the missing file and keeps the previous scene', async () => {
    const json = fixturePath('left-noise.json');
    const wanted = JSON.parse(readFileSync(json, 'utf8'))[1].file;
    await page.evaluate(() => { const w = /** @type {any} */ (window); w.__sceneBefore = w.__walkthrough.app.scene; });
    await page.setInputFiles('#scene-file', json);
    await page.waitForSelector('#problems:not([hidden])', { timeout: 10_000 });
    const text = await page.textContent('#problems');
    expect(text).toContain('left-noise.json was not loaded');
    expect(text).toContain(`[1].file: "${wanted}" was not among the files you chose`);
    expect(await page.evaluate(() => { const w = /** @type {any} */ (window); return w.__walkthrough.app.scene === w.__sceneBefore; })).toBe(true);
    await expectFlowing(page);
    await page.click('#problems button');
  });
});

describe('SOFA files chosen by the user', () => {
  it('uses a valid SOFA file and names it', async () => {
    const a = await sofaAttributes(kemarSofa);
    // The KEMAR file has no Title: what names it are its database and listener.
    const name = a.title || `${a.database} — ${a.listener}`;
    expect(name.length).toBeGreaterThan(3);
    await page.setInputFiles('#hrtf-file', kemarSofa);
    await expect.poll(() => page.textContent('#hrtf-info'), { timeout: 30_000 }).toContain(name);
    const info = await page.textContent('#hrtf-info');
    expect(info).toContain(a.license);
    expect(await page.isHidden('#problems')).toBe(true);
    expect(await page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.session.hrtfMeta.source)).toBe('MIT_KEMAR_normal_pinna.sofa');
    await expectFlowing(page);
  });

  it('reports a corrupt SOFA file and keeps the KEMAR set', async () => {
    const a = await sofaAttributes(kemarSofa);
    const name = a.title || `${a.database} — ${a.listener}`;
    await page.evaluate(() => { const w = /** @type {any} */ (window); w.__setBefore = w.__walkthrough.app.session.hrirSet; });
    await page.setInputFiles('#hrtf-file', corruptSofa);
    await page.waitForSelector('#problems:not([hidden])', { timeout: 30_000 });
    const text = await page.textContent('#problems');
    expect(text).toContain('fail-issue-163.sofa was not loaded');
    expect(text).toContain(`still using ${name}`);
    expect(text).toMatch(/truncated/);
    expect(await page.textContent('#hrtf-info')).toContain(name);
    expect(await page.evaluate(() => { const w = /** @type {any} */ (window); return w.__walkthrough.app.session.hrirSet === w.__setBefore; })).toBe(true);
    await expectFlowing(page);
  });

  it('reports a file that is not HDF5 at all', async () => {
    await page.click('#problems button');
    const wav = readFileSync(fixturePath('noise-mono.wav'));
    await page.setInputFiles('#hrtf-file', { name: 'noise.sofa', mimeType: 'application/octet-stream', buffer: wav });
    await page.waitForSelector('#problems:not([hidden])', { timeout: 30_000 });
    const text = await page.textContent('#problems');
    expect(text).toContain('noise.sofa was not loaded');
    expect(text).not.toMatch(/undefined|NaN|\[object/);
    expect(await page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.session.hrtfMeta.source)).toBe('MIT_KEMAR_normal_pinna.sofa');
    await expectFlowing(page);
  });

  it('raised no page errors on the way', () => {
    expect(errors).toEqual([]);
  });
});
