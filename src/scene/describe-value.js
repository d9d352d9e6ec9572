// How a found value is quoted in a message: strings as written in JSON (so "1m" shows its quotes),
// containers by kind (printing a whole object would drown the message).

const MAX_STRING = 40;

/**
 * @param {unknown} value
 * @returns {string}
 */
export function describeValue(value) {
  if (value === undefined) return 'nothing';
  if (value === null) return 'null';
  if (typeof value === 'string') {
    const shown = value.length > MAX_STRING ? value.slice(0, MAX_STRING) + '…' : value;
    return JSON.stringify(shown);
  }
  if (typeof value === 'number') {
    if (Number.isNaN(value)) return 'NaN';
    if (!Number.isFinite(value)) return `${value > 0 ? '' : '-'}a number too large to represent`;
    return String(value);
  }
  if (typeof value === 'boolean') return String(value);
  if (Array.isArray(value)) return value.length === 0 ? 'an empty array' : `an array of ${value.length}`;
  if (typeof value === 'object') return 'an object';
  return `a ${typeof value}`;
}
