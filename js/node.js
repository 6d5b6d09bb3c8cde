// Entry point for Node (ES module): reads the .wasm beside this file from disk and
// instantiates it synchronously at import, so Node never fetches a file: URL and
// `await init()` is optional here.
import { readFileSync } from 'node:fs';
import * as core from './delaunay_remesh.js';
import { createApi } from './api.js';

core.initSync({ module: readFileSync(new URL('./delaunay_remesh_bg.wasm', import.meta.url)) });

export const {
    DEFAULT_LAMBDA, parseObj, toObj, parseMesh, writeMesh, inspect, remesh, version,
} = createApi(core);
export { INPUT_FORMATS, OUTPUT_FORMATS } from './api.js';

/** Does nothing in Node (the module is loaded at import); kept so code runs unchanged in both. */
export default async function init() {}
