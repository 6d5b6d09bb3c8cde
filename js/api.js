// The friendly JavaScript API over the wasm exports (delaunay_remesh.js).
import * as core from './delaunay_remesh.js';

/** The package version, e.g. "0.1.0". */
export function version() {
    return core.version();
}
