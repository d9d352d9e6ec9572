// Accuracy against cost: each decoder's binaural error (reports/accuracy.json) next to what its
// type and order cost the render thread (bench/results/latest.json, our worklet encoder), and the
// rules that pick a setting from the two. Cost does not depend on the decoder method or max-rE:
// they change the filters' content, not their number or length.

/** @typedef {{ildDb:number, itdUs:number, lsdDb:number}} Errors */
/** @typedef {{type:string, order:number, channels:number, method:string, maxRE:boolean, sphere:Errors, horizontal:Errors}} AccuracyRow */
/**
 * @typedef {object} Cost  one image order
 * @property {number|null} usPerPathQuantum
 * @property {number|null} fixedUsPerQuantum
 * @property {number|null} pathsAtRealTime
 * @property {number|null} objectsAtRealTime
 */
/** @typedef {AccuracyRow & {decoder:string, cost:(Cost|null)[]}} TradeoffRow  cost[imageOrder], null = not measured */

export const IMAGE_ORDERS = [0, 1, 2];
export const PATHS_PER_OBJECT = [1, 7, 25];

/** @param {{method:string, maxRE:boolean}} r */
export const decoderName = (r) => `${r.method}${r.maxRE ? ' + max-rE' : ''}`;

/**
 * @param {{rows: AccuracyRow[]}} accuracy  reports/accuracy.json
 * @param {{capacity: any[]}} bench         bench/results/latest.json
 * @returns {TradeoffRow[]}
 */
export function joinTradeoff(accuracy, bench) {
  if (!accuracy || !Array.isArray(accuracy.rows)) throw new TypeError('joinTradeoff: the accuracy data has no rows array (run npm run report:accuracy)');
  if (!bench || !Array.isArray(bench.capacity)) throw new TypeError('joinTradeoff: the benchmark data has no capacity array (run npm run bench)');
  const ours = bench.capacity.filter((c) => {
    const s = c && c.setting;
    // Results written before the encoder switch carry no encoder: those were GainNode graphs.
    return s && s.engine === 'ours' && s.encoder === 'worklet' && !s.nfc && !s.still;
  });
  return accuracy.rows.map((r) => {
    for (const k of ['sphere', 'horizontal']) {
      const e = r[k];
      if (!e || ![e.ildDb, e.itdUs, e.lsdDb].every(Number.isFinite)) throw new TypeError(`joinTradeoff: ${r.type} N=${r.order} ${decoderName(r)} has no finite ${k} errors`);
    }
    const cost = IMAGE_ORDERS.map((io) => {
      const c = ours.find((o) => o.setting.type === r.type && o.setting.order === r.order && o.setting.imageOrder === io);
      if (!c) return null;
      return {
        usPerPathQuantum: finiteOrNull(c.usPerPathQuantum), fixedUsPerQuantum: finiteOrNull(c.fixedUsPerQuantum),
        pathsAtRealTime: finiteOrNull(c.pathsAtRealTime), objectsAtRealTime: finiteOrNull(c.objectsAtRealTime),
      };
    });
    return { ...r, decoder: decoderName(r), cost };
  });
}

/** @param {unknown} v */
const finiteOrNull = (v) => (typeof v === 'number' && Number.isFinite(v) ? v : null);

/**
 * Settings no other beats on both axes: more paths at real time and a smaller error.
 * @param {TradeoffRow[]} rows
 * @param {number} imageOrder
 * @param {'sphere'|'horizontal'} scope
 * @param {'lsdDb'|'itdUs'|'ildDb'} metric
 * @returns {TradeoffRow[]} by capacity, largest first
 */
export function paretoFront(rows, imageOrder, scope, metric) {
  const measured = rows.filter((r) => r.cost[imageOrder]?.pathsAtRealTime != null);
  const front = measured.filter((a) => !measured.some((b) => b !== a
    && b.cost[imageOrder].pathsAtRealTime >= a.cost[imageOrder].pathsAtRealTime && b[scope][metric] <= a[scope][metric]
    && (b.cost[imageOrder].pathsAtRealTime > a.cost[imageOrder].pathsAtRealTime || b[scope][metric] < a[scope][metric])));
  return front.sort((a, b) => b.cost[imageOrder].pathsAtRealTime - a.cost[imageOrder].pathsAtRealTime);
}

/**
 * The most accurate setting (smallest LSD, then ITD) that renders `objects` objects at the image
 * order in real time, or null when none does.
 * @param {TradeoffRow[]} rows
 * @param {{objects:number, imageOrder:number, scope:'sphere'|'horizontal', types?:string[]}} need
 * @returns {TradeoffRow|null}
 */
export function pickSetting(rows, need) {
  if (!(Number.isInteger(need.objects) && need.objects > 0)) throw new RangeError(`pickSetting: objects must be a positive integer, got ${need.objects}`);
  if (!IMAGE_ORDERS.includes(need.imageOrder)) throw new RangeError(`pickSetting: image order must be 0, 1 or 2, got ${need.imageOrder}`);
  const paths = need.objects * PATHS_PER_OBJECT[need.imageOrder];
  const fits = rows.filter((r) => (r.cost[need.imageOrder]?.pathsAtRealTime ?? -1) >= paths && (!need.types || need.types.includes(r.type)));
  fits.sort((a, b) => a[need.scope].lsdDb - b[need.scope].lsdDb || a[need.scope].itdUs - b[need.scope].itdUs);
  return fits[0] ?? null;
}
