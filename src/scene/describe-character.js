// Names for the character a syntax error stops at. Printing it raw helps nobody when it is
// invisible (a tab, a non-breaking space) or looks like another one (a typographic quote).

const NAMES = Object.freeze({
  '\t': 'a tab',
  '\n': 'a line break',
  '\r': 'a line break',
  '\u00a0': 'a non-breaking space (U+00A0)',
  '\u200b': 'a zero-width space (U+200B)',
  '\ufeff': 'a byte-order mark (U+FEFF)',
  '\u201c': 'a typographic quote “ (U+201C)',
  '\u201d': 'a typographic quote ” (U+201D)',
  '\u2018': 'a typographic quote ‘ (U+2018)',
  '\u2019': 'a typographic quote ’ (U+2019)',
});

/**
 * @param {string} text
 * @param {number} offset
 * @returns {string} e.g. `'x'`, `a tab`, `the end of the file`
 */
export function describeCharacter(text, offset) {
  if (offset >= text.length) return 'the end of the file';
  const cp = text.codePointAt(offset) ?? 0;
  const ch = String.fromCodePoint(cp);
  if (Object.prototype.hasOwnProperty.call(NAMES, ch)) return NAMES[ch];
  const hex = 'U+' + cp.toString(16).toUpperCase().padStart(4, '0');
  if (cp < 0x20 || cp === 0x7f) return `the control character ${hex}`;
  if (/\s/u.test(ch)) return `an unusual space (${hex})`;
  return `'${ch}'`;
}
