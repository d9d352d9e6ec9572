// Offsets -> 1-based line and column, the way an editor counts them: a line ends at \n, \r\n or a
// lone \r, and a column counts characters (code points), so an emoji in a name does not shift the
// columns after it by one.

/**
 * @param {string} text
 * @returns {(offset:number) => {line:number, column:number}}
 */
export function createPositionLookup(text) {
  /** @type {number[]|null} */
  let lineStarts = null;

  function buildLineStarts() {
    const starts = [0];
    for (let i = 0; i < text.length; i++) {
      const c = text.charCodeAt(i);
      if (c === 10) starts.push(i + 1);
      else if (c === 13) {
        if (text.charCodeAt(i + 1) === 10) i++;
        starts.push(i + 1);
      }
    }
    return starts;
  }

  return function positionOf(offset) {
    if (lineStarts === null) lineStarts = buildLineStarts();
    const at = Math.max(0, Math.min(offset, text.length));
    let lo = 0;
    let hi = lineStarts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (lineStarts[mid] <= at) lo = mid;
      else hi = mid - 1;
    }
    let column = 1;
    for (let i = lineStarts[lo]; i < at; i++) {
      const c = text.charCodeAt(i);
      const isHighSurrogate = c >= 0xd800 && c <= 0xdbff;
      const next = text.charCodeAt(i + 1);
      if (isHighSurrogate && next >= 0xdc00 && next <= 0xdfff && i + 1 < at) i++;
      column++;
    }
    return { line: lo + 1, column };
  };
}
