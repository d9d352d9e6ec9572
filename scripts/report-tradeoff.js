// node scripts/report-tradeoff.js — accuracy against run time, in one table and one plot.
// Joins reports/accuracy.json (npm run report:accuracy: binaural error of every decoder against the
// KU100) with bench/results/latest.json (npm run bench: render-thread cost of every type and order,
// worklet encoder, image order 0/1/2). Writes reports/tradeoff.md and reports/tradeoff.svg. Neither
// input is re-measured here, so the report is only as fresh as the two files.
import { readFile, writeFile, mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { joinTradeoff } from '../bench/lib/tradeoff.js';
import { tradeoffMarkdown } from '../bench/lib/tradeoffMd.js';
import { tradeoffSvg } from '../bench/lib/tradeoffSvg.js';

const root = fileURLToPath(new URL('..', import.meta.url));

/** @param {string} rel @param {string} makeWith */
async function readJson(rel, makeWith) {
  let text;
  try {
    text = await readFile(root + rel, 'utf8');
  } catch {
    throw new Error(`${rel} is missing: run ${makeWith} first`);
  }
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new Error(`${rel} is not valid JSON (${e.message}): run ${makeWith} again`);
  }
}

async function main() {
  const accuracy = await readJson('reports/accuracy.json', 'npm run report:accuracy');
  const bench = await readJson('bench/results/latest.json', 'npm run bench');
  const rows = joinTradeoff(accuracy, bench);
  if (!rows.some((r) => r.cost.some(Boolean))) {
    throw new Error('bench/results/latest.json has no worklet-encoder sweep for any type and order in the accuracy report: run npm run bench (results from before the encoder switch carry no encoder)');
  }
  const m = bench.machine ?? {};
  const md = tradeoffMarkdown(rows, {
    benchDate: bench.date ?? '?', benchMode: bench.mode ?? '?', hrtf: accuracy.hrtf ?? '?',
    machine: `${m.cpuModel ?? '?'} × ${m.cores ?? '?'}, Chromium ${m.browser ?? '?'}`,
  });
  await mkdir(root + 'reports', { recursive: true });
  await writeFile(root + 'reports/tradeoff.md', md);
  await writeFile(root + 'reports/tradeoff.svg', tradeoffSvg(rows, 0));
  process.stdout.write(`wrote reports/tradeoff.md and reports/tradeoff.svg (${rows.length} decoder rows, ${rows.filter((r) => r.cost[0]).length} with a measured cost)\n`);
}

main().catch((e) => {
  process.stderr.write(`report-tradeoff: ${e && e.message ? e.message : e}\n`);
  process.exit(1);
});
