// Node ES module: import the installed package and run the shared checks.
import { readFileSync } from 'node:fs';
import init, * as api from 'delaunay-remesh';
import { run } from './checks.mjs';

await init();
const obj = readFileSync(new URL('./spot_quadrangulated.obj', import.meta.url), 'utf8');
console.log(JSON.stringify(run(api, obj)));
