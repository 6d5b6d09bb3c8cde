// Entry point for browsers and bundlers (vite, webpack 5): `await init()` fetches and
// instantiates the .wasm next to this file (bundlers emit it as an asset), then the
// functions are ready.
import initWasm, * as core from './delaunay_remesh.js';
import { createApi } from './api.js';

export const {
    DEFAULT_LAMBDA, parseObj, toObj, parseMesh, writeMesh, inspect, remesh, version,
} = createApi(core);
export { INPUT_FORMATS, OUTPUT_FORMATS } from './api.js';

/**
 * Loads the WebAssembly module. Call (and await) once before any other function.
 * @param {RequestInfo | URL | Response | BufferSource | WebAssembly.Module} [wasm]
 *   where to load the .wasm from; by default the file beside this module.
 */
export default async function init(wasm) {
    await initWasm(wasm === undefined ? undefined : { module_or_path: wasm });
}
