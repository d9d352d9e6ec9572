// Every node the engine creates is registered here under the kind name the render plan counts
// (src/plan/nodeCounts.js), so a test can compare the live graph with the plan and prove that
// switching settings a hundred times leaves no node behind.

export class NodeRegistry {
  constructor() {
    /** @type {Map<AudioNode, string>} */
    this.kinds = new Map();
  }

  /**
   * @template {AudioNode} T
   * @param {string} kind
   * @param {T} node
   * @returns {T}
   */
  add(kind, node) {
    this.kinds.set(node, kind);
    return node;
  }

  /**
   * Disconnects every output of `node` and forgets it. Incoming connections are the caller's
   * business: they belong to nodes that outlive this one (see SourceBank.disconnect).
   * @param {AudioNode} node
   */
  release(node) {
    if (!this.kinds.has(node)) return;
    this.kinds.delete(node);
    node.disconnect();
  }

  /** @param {Iterable<AudioNode>} nodes */
  releaseAll(nodes) {
    for (const node of nodes) this.release(node);
  }

  /** @returns {number} live nodes */
  get size() {
    return this.kinds.size;
  }

  /** @returns {Record<string, number>} live nodes by kind */
  counts() {
    /** @type {Record<string, number>} */
    const out = {};
    for (const kind of this.kinds.values()) out[kind] = (out[kind] || 0) + 1;
    return out;
  }
}
