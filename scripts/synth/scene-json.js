// Scene files laid out like the paper's Fig. 2: one key per line, small nested objects such as
// {"x": 1, "y": 2} kept on one line, so a file reads (and diffs) object by object.

/**
 * @param {object[]} objects
 * @returns {string}  JSON text ending in a newline
 */
export function formatSceneJson(objects) {
  const body = objects.map((obj) => {
    const lines = Object.entries(obj).map(([k, v]) => `    ${JSON.stringify(k)}: ${inline(v)}`);
    return `  {\n${lines.join(',\n')}\n  }`;
  });
  return `[\n${body.join(',\n')}\n]\n`;
}

function inline(v) {
  if (Array.isArray(v)) return `[${v.map(inline).join(', ')}]`;
  if (v !== null && typeof v === 'object') {
    return `{${Object.entries(v).map(([k, x]) => `${JSON.stringify(k)}: ${inline(x)}`).join(', ')}}`;
  }
  return JSON.stringify(v);
}
