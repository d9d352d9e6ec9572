// Entry point of the page; the UI is assembled in src/ui/.
const app = document.getElementById('app');
if (app) app.textContent = 'Walkthrough is loading…';
