// Shows scene/HRTF problems as plain text (scene names and values never become markup).

/** @typedef {import('../scene/types.js').Problem} Problem */

export class ProblemsPanel {
  /** @param {HTMLElement} el */
  constructor(el) {
    this.el = el;
  }

  /**
   * @param {string} title e.g. "my-scene.json was not loaded — the previous scene keeps playing"
   * @param {Problem[]} problems
   */
  show(title, problems) {
    const doc = this.el.ownerDocument;
    this.el.replaceChildren();
    const h = doc.createElement('h2');
    h.textContent = title;
    const ul = doc.createElement('ul');
    for (const p of problems) {
      const li = doc.createElement('li');
      li.className = p.severity === 'warning' ? 'warning' : 'error';
      const where = p.line ? `line ${p.line}${p.column ? `:${p.column}` : ''} ` : '';
      li.textContent = `${p.severity === 'warning' ? 'warning' : 'error'}: ${where}${p.path ? `${p.path}: ` : ''}${p.message}`;
      ul.append(li);
    }
    const close = doc.createElement('button');
    close.type = 'button';
    close.textContent = 'Dismiss';
    close.addEventListener('click', () => this.hide());
    this.el.append(h, ul, close);
    this.el.hidden = false;
  }

  hide() {
    this.el.hidden = true;
    this.el.replaceChildren();
  }
}
