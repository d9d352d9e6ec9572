import { describe, it, expect } from 'vitest';
import { joinTradeoff, paretoFront, pickSetting, decoderName } from '../../bench/lib/tradeoff.js';
import { methodWins, tradeoffMarkdown } from '../../bench/lib/tradeoffMd.js';
import { tradeoffSvg } from '../../bench/lib/tradeoffSvg.js';

const err = (lsdDb, itdUs = 10, ildDb = 1) => ({ lsdDb, itdUs, ildDb });
const acc = (type, order, method, maxRE, lsd) => ({ type, order, channels: (order + 1) ** 2, method, maxRE, sphere: err(lsd), horizontal: err(lsd + 0.5) });
const cap = (type, order, imageOrder, pathsAtRealTime, extra = {}) => ({
  setting: { engine: 'ours', type, order, imageOrder, encoder: 'worklet', nfc: false, still: false, ...extra },
  usPerPathQuantum: 1333 / pathsAtRealTime, fixedUsPerQuantum: 0, pathsAtRealTime, objectsAtRealTime: Math.floor(pathsAtRealTime / [1, 7, 25][imageOrder]),
});

const accuracy = { rows: [acc('3D', 1, 'magls', false, 3), acc('3D', 1, 'vls', false, 5), acc('3D', 3, 'magls', false, 1), acc('3D', 3, 'vls', false, 2), acc('3D', 2, 'magls', false, 2)] };
const bench = {
  capacity: [
    cap('3D', 1, 0, 400), cap('3D', 3, 0, 80), cap('3D', 3, 1, 30),
    cap('3D', 2, 0, 9999, { encoder: 'nodes' }), // the other encoder: not joined
    cap('3D', 2, 0, 9999, { nfc: true }), // a pruning row: not joined
    { setting: { engine: 'ours', type: '3D', order: 2, imageOrder: 0 }, pathsAtRealTime: 9999 }, // no encoder: old GainNode results
    { setting: { engine: 'panner', type: '3D', order: 1, imageOrder: 0 }, pathsAtRealTime: 9999 },
  ],
};

describe('joinTradeoff', () => {
  const rows = joinTradeoff(accuracy, bench);
  it('joins every decoder of a type and order to that layout\'s worklet cost', () => {
    const r = rows.find((o) => o.type === '3D' && o.order === 3 && o.method === 'vls');
    expect(r.cost[0].pathsAtRealTime).toBe(80);
    expect(r.cost[1].pathsAtRealTime).toBe(30);
    expect(r.cost[2]).toBeNull();
    expect(r.decoder).toBe('vls');
  });
  it('ignores GainNode, NFC, encoder-less and baseline rows', () => {
    expect(rows.find((o) => o.order === 2).cost).toEqual([null, null, null]);
  });
  it('names decoders with their max-rE switch', () => {
    expect(decoderName({ method: 'magls', maxRE: true })).toBe('magls + max-rE');
  });
  it('says which input is wrong', () => {
    expect(() => joinTradeoff({}, bench)).toThrow(/accuracy.*rows/);
    expect(() => joinTradeoff(accuracy, {})).toThrow(/capacity/);
    const bad = { rows: [{ ...acc('3D', 1, 'magls', false, 1), sphere: err(NaN) }] };
    expect(() => joinTradeoff(bad, bench)).toThrow(/3D N=1 magls.*finite sphere/);
  });
});

describe('paretoFront and pickSetting', () => {
  const rows = joinTradeoff(accuracy, bench);
  it('keeps only settings nothing beats on both capacity and error', () => {
    const front = paretoFront(rows, 0, 'sphere', 'lsdDb');
    // 3D N=1 vls (400 paths, 5 dB) loses to N=1 magls (400 paths, 3 dB); N=3 vls (80, 2) to N=3 magls (80, 1).
    expect(front.map((r) => `${r.order} ${r.method}`)).toEqual(['1 magls', '3 magls']);
  });
  it('picks the lowest error that fits the paths of the scene', () => {
    expect(pickSetting(rows, { objects: 50, imageOrder: 0, scope: 'sphere' }).order).toBe(3);
    expect(pickSetting(rows, { objects: 100, imageOrder: 0, scope: 'sphere' }).order).toBe(1);
    // 4 objects × 7 paths = 28 ≤ 30: N=3 still fits at image order 1; 5 × 7 = 35 does not, and nothing else was measured there.
    expect(pickSetting(rows, { objects: 4, imageOrder: 1, scope: 'horizontal' }).order).toBe(3);
    expect(pickSetting(rows, { objects: 5, imageOrder: 1, scope: 'horizontal' })).toBeNull();
  });
  it('rejects impossible scenes with a message', () => {
    expect(() => pickSetting(rows, { objects: 0, imageOrder: 0, scope: 'sphere' })).toThrow(/positive integer/);
    expect(() => pickSetting(rows, { objects: 1, imageOrder: 3, scope: 'sphere' })).toThrow(/image order/);
  });
});

describe('report writers', () => {
  const rows = joinTradeoff(accuracy, bench);
  it('counts how often magls beats vls', () => {
    // A comparison needs magls, vls and magls + max-rE of one layout: none without max-rE rows.
    expect(methodWins(rows)).toMatchObject({ pairs: 0 });
    // N=1 and N=3, two scopes each; magls is below vls in all four; max-rE raises the LSD only at N=1.
    const withRe = joinTradeoff({ rows: [...accuracy.rows, acc('3D', 1, 'magls', true, 4), acc('3D', 3, 'magls', true, 0.5)] }, bench);
    expect(methodWins(withRe)).toEqual({ pairs: 4, magls: 4, maxreItd: 0, maxreLsd: 2 });
  });
  it('draws one marker per measured decoder row', () => {
    const svg = tradeoffSvg(rows, 0);
    const measured = rows.filter((r) => r.cost[0]).length;
    expect((svg.match(/<title>/g) ?? []).length).toBe(4 * measured);
    expect(svg).not.toMatch(/NaN|undefined/);
  });
  it('says so when nothing can be plotted', () => {
    expect(tradeoffSvg(rows, 2)).toContain('No setting');
  });
  it('writes a table row per decoder and no NaN', () => {
    const md = tradeoffMarkdown(rows, { benchDate: 'd', benchMode: 'full', machine: 'm', hrtf: 'h' });
    expect((md.match(/^\| 3D \|/gm) ?? []).length).toBe(rows.length);
    expect(md).not.toMatch(/NaN|undefined/);
  });
});
