// A small page built by vite: import the installed package the way a front-end app does.
import init, * as api from 'delaunay-remesh';
import suzanne from './suzanne.obj?raw';
import { run } from './checks.js';

try {
    await init();
    window.__result = run(api, { suzanne });
} catch (e) {
    window.__result = { ok: false, checks: 0, failures: [`init: ${e && e.message}`] };
}
document.getElementById('out').textContent = JSON.stringify(window.__result, null, 2);
