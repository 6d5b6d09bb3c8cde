// Entry point for Node (ES module): reads the .wasm beside this file from disk and
// instantiates it synchronously at import, so Node never fetches a file: URL and
// `await init()` is optional here.
import { readFileSync } from 'node:fs';
import { initSync } from './delaunay_remesh.js';

export * from './api.js';

initSync({ module: readFileSync(new URL('./delaunay_remesh_bg.wasm', import.meta.url)) });

/** Does nothing in Node (the module is loaded at import); kept so code runs unchanged in both. */
export default async function init() {}
