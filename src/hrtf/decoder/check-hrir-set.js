// The design code indexes typed arrays by count and length; a malformed set would give NaN filters
// or silent garbage, so it is rejected here with a message that names the field.

/**
 * @param {import('../types.js').HrirSet} set
 */
export function checkHrirSet(set) {
  if (set == null || typeof set !== 'object') throw new TypeError('HRIR set must be an object');
  const { sampleRate, length, count } = set;
  if (!(Number.isFinite(sampleRate) && sampleRate > 0)) throw new RangeError(`HRIR set sampleRate must be > 0, got ${sampleRate}`);
  if (!(Number.isInteger(length) && length >= 1)) throw new RangeError(`HRIR set length must be an integer >= 1, got ${length}`);
  if (!(Number.isInteger(count) && count >= 1)) throw new RangeError(`HRIR set count must be an integer >= 1, got ${count}`);
  for (const key of /** @type {const} */ (['azimuth', 'elevation'])) {
    const a = set[key];
    if (a == null || a.length !== count) throw new RangeError(`HRIR set ${key} must have ${count} entries, has ${a?.length}`);
    for (let i = 0; i < count; i++) {
      if (!Number.isFinite(a[i])) throw new RangeError(`HRIR set ${key}[${i}] is not finite (${a[i]})`);
    }
  }
  for (const key of /** @type {const} */ (['left', 'right'])) {
    const a = set[key];
    if (a == null || a.length !== count * length) {
      throw new RangeError(`HRIR set ${key} must hold count*length = ${count * length} samples, has ${a?.length}`);
    }
    for (let i = 0; i < a.length; i++) {
      if (!Number.isFinite(a[i])) throw new RangeError(`HRIR set ${key} sample ${i} (direction ${Math.floor(i / length)}) is not finite`);
    }
  }
}
