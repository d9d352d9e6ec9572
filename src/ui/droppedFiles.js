// Resolves a scene's audio `file` names against files the user picked or dropped with it.

/**
 * Finds the dropped file a scene entry refers to: the exact relative path first, then the name.
 * @param {string} file as written in the scene (e.g. "sounds/noise.ogg")
 * @param {{name:string, webkitRelativePath?:string}[]} files
 */
export function matchDroppedFile(file, files) {
  const clean = file.replace(/\\/g, '/').replace(/^\.\//, '');
  const exact = files.find((f) => f.webkitRelativePath && f.webkitRelativePath.endsWith(clean));
  if (exact) return exact;
  const base = clean.split('/').pop();
  return files.find((f) => f.name === base) || null;
}

/**
 * Splits picked files into the scene JSON and the rest.
 * @template {{name:string, type?:string}} F
 * @param {F[]} files
 * @returns {{json: F[], audio: F[]}}
 */
export function splitDropped(files) {
  const json = files.filter((f) => /\.json$/i.test(f.name) || f.type === 'application/json');
  const audio = files.filter((f) => !json.includes(f));
  return { json, audio };
}
