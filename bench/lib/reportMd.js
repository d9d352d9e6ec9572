// results JSON -> markdown tables (bench/results/latest.md).

const f = (v, d = 0) => (v == null || !Number.isFinite(v) ? '–' : v.toFixed(d));
const pct = (v) => (v == null || !Number.isFinite(v) ? '–' : `${(100 * v).toFixed(0)} %`);
const kb = (b) => (b == null ? '–' : `${(b / 1024).toFixed(0)} KiB`);

/** @param {string[]} head @param {any[][]} rows */
function table(head, rows) {
  return [`| ${head.join(' | ')} |`, `| ${head.map(() => '---').join(' | ')} |`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');
}

/** @param {any} R the results object */
export function reportMarkdown(R) {
  const out = [];
  const m = R.machine;
  out.push(`# Walkthrough benchmark (${R.mode})`, '');
  out.push(`${R.date} · ${m.cpuModel} × ${m.cores} · ${(m.memoryBytes / 2 ** 30).toFixed(1)} GiB · ${m.os} · Node ${m.node} · Chromium ${m.browser} · load average at start ${m.loadAverage.map((x) => x.toFixed(2)).join(' ')}`, '');
  out.push(`Render-thread CPU ${R.cpuProbe ? 'read from /proc per-thread schedstat' : 'NOT available: wall time used'}; ${R.sampleRate} Hz; 128-frame quantum = ${f(R.quantumUs, 1)} µs; budget = 50 % of one core = ${f(R.quantumUs / 2, 0)} µs per quantum. See docs/bench.md.`, '');
  if (R.errors.length) {
    out.push('## ERRORS', '', ...R.errors.map((e) => `- **${e.split('\n')[0]}**`), '');
  }

  out.push('## Capacity', '');
  out.push('Fit on the median CPU per K; "best" fits the fastest run per K (other load only adds time); "wall" fits wall time.', '');
  out.push(table(['engine / setting', 'µs per path per quantum', 'fixed µs', 'r²', 'paths at real time', 'objects at real time', 'best: paths at RT', 'wall: paths at RT', 'largest K measured (paths)'],
    R.capacity.map((c) => [c.label, f(c.usPerPathQuantum, 2), f(c.fixedUsPerQuantum, 0), f(c.r2, 3), f(c.pathsAtRealTime), f(c.objectsAtRealTime), f(c.bestPathsAtRealTime), f(c.wallPathsAtRealTime), `${c.points} K (${c.maxPathsMeasured})`])));
  out.push('');
  out.push('### Our capacity as a ratio to the baselines', '');
  out.push('PannerNode: paths at real time, same image order. Resonance Audio: objects at real time (its room is shared by all sources; ours at image order ≥ 1 builds the reflections per object).', '');
  out.push(table(['setting', '× PannerNode (paths)', '× Resonance o1 (objects)', '× Resonance o3 (objects)'],
    R.ratios.map((r) => [r.label, f(r.vsPannerPaths, 2), f(r.vsResonance1Objects, 2), f(r.vsResonance3Objects, 2)])));
  out.push('');

  out.push('### Worklet encoder against GainNode encoder', '');
  out.push('The same settings, scene and walk with `settings.encoder` = `worklet` (the default in browsers) and `nodes` (a GainNode per path and channel).', '');
  out.push(table(['setting', 'worklet µs/path/q', 'GainNodes µs/path/q', 'worklet paths at RT', 'GainNodes paths at RT', 'worklet / GainNodes (paths)'],
    (R.encoders ?? []).map((e) => [e.label, f(e.workletUsPerPath, 2), f(e.nodesUsPerPath, 2), f(e.workletPaths), f(e.nodesPaths), f(e.pathsRatio, 2)])));
  out.push('');
  const c = R.encoderCheck;
  if (c) {
    const s = c.spec;
    out.push(`Same output: K=${s.K} objects, ${s.type} N=${s.order}, image order ${s.imageOrder}, NFC ${s.nfc ? 'on' : 'off'}, walking, ${s.duration} s: max |worklet − GainNodes| = ${c.maxDiff.toExponential(2)} `
      + `(output peak ${f(c.peak, 3)}). The same worklet render without any \`engine.sync()\` (neither before \`startRendering()\` nor at the ticks): ${c.maxDiffNoSync.toExponential(2)}`
      + (c.maxDiffNoSync > 1e-4 ? ' — its gains arrived after the quanta they were meant for.' : ' — in this run the port messages happened to arrive in time anyway; the wait is what guarantees it.'), '');
  }
  out.push('## Sweeps (median of runs; spread = (max − min) / median)', '');
  const rows = [];
  for (const sw of R.sweeps) {
    for (const p of sw.points) {
      rows.push([sw.label, p.K, p.paths, p.nodes ?? '–', p.skipped ? `skipped: ${p.skipped}` : f(p.usPerQuantum), p.skipped ? '' : pct(p.spread),
        p.skipped ? '' : f(p.rtfCpu, 2), p.skipped ? '' : f(p.rtfWall, 2), p.skipped ? '' : f(p.buildMs), p.skipped ? '' : f(p.tickUsPerTick)]);
    }
  }
  out.push(table(['engine / setting', 'K', 'paths', 'nodes', 'CPU µs / quantum', 'spread', 'RTF (CPU)', 'RTF (wall)', 'build ms', 'tick µs'], rows), '');

  out.push('## Leave out what is not needed', '');
  out.push(table(['comparison', 'without', 'with', 'saved'], R.pruning.map((p) => [p.what, p.without, p.with, p.saved])), '');
  if (R.silence?.length) {
    out.push('### Silence after sound (denormals)', '');
    out.push('One render: noise, then silence. Render-thread CPU per audio second while the sound plays and from 0.5 s after it stops (tails rung out) to the end; if filter state decayed into subnormal floats, the silence would cost more. Listener standing still, as `test/extreme/denormal-bench.js` (the Node-side version).', '');
    out.push(table(['encoder', 'paths', 'sound s', 'silence s', 'sound: ms CPU / s', 'silence: ms CPU / s', 'silence / sound', 'subnormal output samples', 'peak during silence'],
      R.silence.map((r) => [r.encoder, r.paths, f(r.soundSeconds, 2), f(r.silenceSeconds, 2), f(r.soundMsPerSecond, 1), f(r.silenceMsPerSecond, 1), f(r.ratio, 2), r.subnormal, r.silentPeak === 0 ? '0' : r.silentPeak.toExponential(1)])), '');
  }
  out.push('### Built graph = plan.counts', '');
  out.push(table(['scene / setting', 'paths', 'planned nodes', 'built nodes', 'match'],
    R.counts.map((c) => [c.label, c.paths, c.planned, c.built, c.match ? 'yes' : '**MISMATCH**'])), '');

  out.push('## Start-up', '');
  out.push(`Demo scenes with the page's defaults (${JSON.stringify(R.startup[0]?.settings ?? {})}), magls decoder, KU100; "first quantum" is the built graph's first 128 frames on an OfflineAudioContext.`, '');
  const stageNames = [...new Set(R.startup.flatMap((s) => Object.keys(s.stages)))];
  out.push(table(['scene', 'paths', ...stageNames.map((s) => `${s} ms`), 'total ms'],
    R.startup.map((s) => [s.scene, s.paths, ...stageNames.map((n) => f(s.stages[n], 1)), f(s.totalMs, 0)])), '');
  out.push('### SOFA files (h5wasm, main thread)', '');
  out.push(table(['file', 'directions', 'taps', 'rate', 'first read ms (incl. h5wasm load on the first file)', 'second read ms'],
    R.sofa.map((s) => [s.file, s.directions, s.taps, s.sampleRate, f(s.firstMs, 0), f(s.warmMs, 0)])), '');
  out.push('### Decoder design (KU100, 2354 directions)', '');
  out.push(table(['type', 'N', 'method', 'channels', 'taps', 'ms'], R.design.map((d) => [d.type, d.order, d.method, d.channels, d.taps, f(d.ms, 1)])), '');
  const rs = R.resample;
  if (rs) out.push(`Resampling all ${rs.filters} filters of ${rs.type} N=${rs.order} (${rs.tapsIn} taps) ${rs.fromRate} → ${rs.toRate} Hz: ${f(rs.ms, 1)} ms.`, '');

  out.push('## Bundle and memory', '');
  if (R.bundle) {
    out.push(table(['part', 'files', 'bytes', 'gzip'], [
      ['initial (entry + static imports)', R.bundle.initial.files, kb(R.bundle.initial.bytes), kb(R.bundle.initial.gzip)],
      ['lazy (dynamic imports, workers, worklets)', R.bundle.lazy.files, kb(R.bundle.lazy.bytes), kb(R.bundle.lazy.gzip)],
    ]), '');
    out.push(table(['chunk', 'initial', 'bytes', 'gzip'], R.bundle.chunks.slice(0, 12).map((c) => [c.file, c.initial ? 'yes' : 'lazy', kb(c.bytes), kb(c.gzip)])), '');
  }
  out.push(`Peak JS heap seen (performance.memory after each graph build): ${R.memory.peakJsHeap == null ? '–' : `${(R.memory.peakJsHeap / 2 ** 20).toFixed(0)} MiB`}; renderer peak resident set (VmHWM): ${R.memory.rendererPeakRss ? `${(R.memory.rendererPeakRss / 2 ** 20).toFixed(0)} MiB` : '–'}.`, '');
  if (R.midi) {
    out.push('## Head tracker (bench/midi-latency.js)', '');
    out.push(table(['smoothing', 'messages', 'median µs', 'p99 µs', 'max µs'], R.midi.results.map((r) => [r.smoothing ? 'on' : 'off', r.messages, f(r.medianUs, 1), f(r.p99Us, 1), f(r.maxUs, 1)])), '');
  }
  out.push(`Run time ${f(R.elapsedS, 0)} s.`, '');
  return out.join('\n');
}
