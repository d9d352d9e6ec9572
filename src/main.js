// Entry point of the page.
import { App } from './ui/app.js';

const app = new App(document);
// Test hook for the end-to-end tests: state and output levels, read-only by convention.
/** @type {any} */ (window).__walkthrough = {
  app,
  levels: () => app.session.levels(),
  status: () => app.session.status(),
};
app.start().catch((e) => {
  const status = document.getElementById('status');
  if (status) status.textContent = `Walkthrough could not start: ${e.message}`;
});
