// One problem per line, in the `file:line:column` form editors and terminals turn into links.

/**
 * @param {import('./types.js').Problem} problem
 * @param {string} [fileName]
 * @returns {string} e.g. `scene.json:12:7 error [2].position.z: expected a finite number, got "1m"`
 */
export function formatProblem(problem, fileName) {
  let where = fileName ?? '';
  if (problem.line !== undefined) {
    where = fileName ? `${fileName}:${problem.line}:${problem.column ?? 1}` : `line ${problem.line}, column ${problem.column ?? 1}`;
  }
  const path = problem.path ? ` ${problem.path}` : '';
  return `${where ? where + ' ' : ''}${problem.severity}${path}: ${problem.message}`;
}
