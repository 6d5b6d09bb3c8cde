// Entry point for browsers and bundlers (vite, webpack 5): `await init()` fetches and
// instantiates the .wasm next to this file (bundlers emit it as an asset), then the
// functions of api.js are ready.
import initWasm from './delaunay_remesh.js';

export * from './api.js';

/**
 * Loads the WebAssembly module. Call (and await) once before any other function.
 * @param {RequestInfo | URL | Response | BufferSource | WebAssembly.Module} [wasm]
 *   where to load the .wasm from; by default the file beside this module.
 */
export default async function init(wasm) {
    await initWasm(wasm === undefined ? undefined : { module_or_path: wasm });
}
