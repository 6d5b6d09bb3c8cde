#!/usr/bin/env bash
# `npm run build`: the npm package `delaunay-remesh` in pkg/.
#
#   1. cargo rustc --lib --crate-type cdylib --release --target wasm32-unknown-unknown
#      (`lto = true` only takes effect when the cdylib is the sole crate type: ~20% smaller)
#   2. wasm-bindgen --target web: ES-module glue; the wrapper's Node entry hands it the bytes,
#      so Node never fetches a file: URL
#   3. wasm-opt -O3 from npm's binaryen (Debian's binaryen 108 breaks the module), inlining
#      a function with one caller only when it is small (-ocimfs 100): V8 compiles each
#      function on its own and optimises it only between calls, so merging big once-called
#      functions (the export shims absorbing all of `remesh`, `parseMesh`) made it optimise
#      code that never runs again (measured: 0.12 s less background compile CPU, bunny 30k).
#      DR_WASM_NAMES=1 keeps the name section (-g), for profiles with `node --cpu-prof`.
#   4. the JS wrapper, index.d.ts, README and package.json from js/
#   5. prints the size of the .wasm, raw and gzipped
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

if [[ "${DR_SETUP_DONE:-0}" != 1 ]]; then
    SETUP_SKIP_BROWSER=1 bash scripts/setup.sh
fi

say() { printf 'build: %s\n' "$*"; }

target_dir="${CARGO_TARGET_DIR:-$root/target}"
wasm_in="$target_dir/wasm32-unknown-unknown/release/delaunay_remesh.wasm"
out="$root/pkg"
start=$SECONDS

say "cargo rustc --release --target wasm32-unknown-unknown (cdylib, LTO)"
cargo rustc --lib --crate-type cdylib --release --target wasm32-unknown-unknown

say "wasm-bindgen --target web -> pkg/"
rm -rf "$out"
mkdir -p "$out"
wasm-bindgen --target web --no-typescript --out-dir "$out" --out-name delaunay_remesh "$wasm_in"

say "wasm-opt -O3 (npm binaryen $(node_modules/.bin/wasm-opt --version | awk '{print $3}'))"
# The features rustc enables by default for wasm32-unknown-unknown; wasm-opt must keep them.
names=()
[[ "${DR_WASM_NAMES:-0}" == 1 ]] && names=(-g)
node_modules/.bin/wasm-opt -O3 --one-caller-inline-max-function-size 100 "${names[@]}" \
    --enable-bulk-memory --enable-mutable-globals --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-reference-types --enable-multivalue --enable-simd \
    "$out/delaunay_remesh_bg.wasm" -o "$out/delaunay_remesh_bg.wasm"

say "JS wrapper, types, README, package.json"
cp js/api.js js/index.js js/node.js js/index.d.ts "$out/"
cp js/README.md "$out/README.md"
version="$(awk -F'"' '/^version = / { print $2; exit }' Cargo.toml)"
sed "s/\"0.0.0-from-cargo\"/\"$version\"/" js/package.json >"$out/package.json"
cp LICENSE "$out/" 2>/dev/null || true

raw=$(stat -c %s "$out/delaunay_remesh_bg.wasm")
gz=$(gzip -9 -c "$out/delaunay_remesh_bg.wasm" | wc -c)
js_raw=$(cat "$out"/*.js | wc -c)
js_gz=$(cat "$out"/*.js | gzip -9 | wc -c)
size="wasm $((raw / 1024)) KiB raw, $((gz / 1024)) KiB gzipped; JS $((js_raw / 1024)) KiB raw, $((js_gz / 1024)) KiB gzipped"
echo "$size" >"$out/.size.txt"
say "pkg/ delaunay-remesh@$version in $((SECONDS - start)) s: $size"
