#!/usr/bin/env bash
# `npm start`: set up, build the npm package (release wasm) into pkg/, and serve the page in www/
# with vite on http://localhost:$PORT/ (default 8080). Until the page exists, it runs the
# command-line program on a built-in model instead and prints its report.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

SETUP_SKIP_BROWSER=1 bash scripts/setup.sh
DR_SETUP_DONE=1 bash scripts/build.sh

if [[ ! -f www/index.html ]]; then
    echo "start: www/index.html does not exist yet: running the command-line program instead"
    cargo run --release --bin remesh -- info tests/data/spot.obj
    exit
fi

port="${PORT:-8080}"
# The vite config may sit in www/ (root www) or at the top (which then names its own root).
if compgen -G "vite.config.*" >/dev/null && ! compgen -G "www/vite.config.*" >/dev/null; then
    args=(serve)
else
    args=(serve www)
fi
echo "start: serving the page at http://localhost:$port/ (Ctrl-C stops)"
exec node_modules/.bin/vite "${args[@]}" --port "$port" --strictPort --host "${HOST:-localhost}"
