// Node ES module: import the installed package and run the shared checks.
import { readFileSync } from 'node:fs';
import init, * as api from 'delaunay-remesh';
import { run } from './checks.js';

await init();
const suzanne = readFileSync(new URL('./suzanne.obj', import.meta.url), 'utf8');
console.log(JSON.stringify(run(api, { suzanne })));
