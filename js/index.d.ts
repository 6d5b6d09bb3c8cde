/** Loads the WebAssembly module; await it once before calling anything else (a no-op in Node). */
export default function init(
    wasm?: RequestInfo | URL | Response | BufferSource | WebAssembly.Module,
): Promise<void>;

/** The package version, e.g. `"0.1.0"`. */
export function version(): string;
