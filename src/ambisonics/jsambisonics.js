// JSAmbisonics is CommonJS; its default export arrives as the namespace under Vite but wrapped in
// `default` under Node and Vitest. Everything imports it through here so the shape is fixed once.
import * as ns from 'ambisonics';

/** @type {any} */
const anyNs = ns;
/** @type {any} */
const jsAmbisonics = anyNs.monoEncoder ? anyNs : anyNs.default;

export default jsAmbisonics;
