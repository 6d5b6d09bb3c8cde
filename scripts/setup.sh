#!/usr/bin/env bash
# Fresh-machine setup for delaunay-remesh: installs what `npm start` and `npm test` need and
# nothing that is already there. Idempotent; on a machine that has everything it takes about
# a second. Each step prints one line saying what it found or did.
#
#   chromium + chromedriver  Debian packages (apt) when root on Debian; elsewhere: says what to install
#   rustfmt, clippy          rustup components
#   wasm32-unknown-unknown   rustup target
#   wasm-bindgen-cli         exactly the wasm-bindgen version in Cargo.lock (cargo install, NOT --locked:
#                            its lock file names a crate version the registry no longer has)
#   node_modules             `npm ci`, only when package-lock.json changed since the last install
#
# Environment: SETUP_SKIP_BROWSER=1 skips the browser step (for `npm start`, which needs none).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

say() { printf 'setup: %s\n' "$*"; }
die() { printf 'setup: ERROR: %s\n' "$*" >&2; exit 1; }

# cargo installs binaries into ~/.cargo/bin; a fresh shell may not have it on PATH yet.
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

need_tool() {
    command -v "$1" >/dev/null 2>&1 || die "'$1' not found: $2"
}

setup_browser() {
    if [[ "${SETUP_SKIP_BROWSER:-0}" == 1 ]]; then
        say "browser: skipped (SETUP_SKIP_BROWSER=1)"
        return
    fi
    if command -v chromium >/dev/null 2>&1 && command -v chromedriver >/dev/null 2>&1; then
        say "browser: chromium and chromedriver present ($(chromium --version 2>/dev/null | head -n1))"
        return
    fi
    if [[ "$(id -u)" == 0 && -f /etc/debian_version ]] && command -v apt-get >/dev/null 2>&1; then
        say "browser: installing Debian packages chromium chromium-driver (apt-get)"
        DEBIAN_FRONTEND=noninteractive apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver >/dev/null
        command -v chromium >/dev/null 2>&1 && command -v chromedriver >/dev/null 2>&1 \
            || die "apt-get installed chromium, but chromium/chromedriver are still not on PATH"
        say "browser: installed $(chromium --version 2>/dev/null | head -n1)"
        return
    fi
    die "chromium and chromedriver (of the same version) are needed for the browser tests.
  Debian/Ubuntu: sudo apt-get install chromium chromium-driver
  elsewhere:     install Chromium and the matching ChromeDriver and put both on PATH
                 (set CHROMEDRIVER=/path/to/chromedriver if it is not called chromedriver)"
}

setup_rust() {
    need_tool cargo "install Rust with rustup (https://rustup.rs), then rerun"
    need_tool rustup "the wasm target is installed with rustup; install Rust with rustup"
    local installed
    installed="$(rustup component list --installed 2>/dev/null || true)"
    for component in rustfmt clippy; do
        if grep -q "^$component" <<<"$installed"; then
            say "rust: component $component present"
        else
            say "rust: adding component $component (rustup)"
            rustup component add "$component"
        fi
    done
    if rustup target list --installed | grep -qx wasm32-unknown-unknown; then
        say "rust: target wasm32-unknown-unknown present"
    else
        say "rust: adding target wasm32-unknown-unknown (rustup)"
        rustup target add wasm32-unknown-unknown
    fi
}

# The wasm-bindgen version the crate is locked to: `version = "X"` right after `name = "wasm-bindgen"`.
locked_wasm_bindgen_version() {
    awk '/^name = "wasm-bindgen"$/ { found = 1; next }
         found && /^version = / { gsub(/"/, "", $3); print $3; exit }' Cargo.lock
}

setup_wasm_bindgen() {
    local want have_cli have_runner
    want="$(locked_wasm_bindgen_version)"
    [[ -n "$want" ]] || die "no wasm-bindgen entry in Cargo.lock"
    have_cli="$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)"
    have_runner="$(wasm-bindgen-test-runner --version 2>/dev/null | awk '{print $2}' || true)"
    if [[ "$have_cli" == "$want" && "$have_runner" == "$want" ]]; then
        say "wasm-bindgen-cli: $want present"
        return
    fi
    say "wasm-bindgen-cli: have '${have_cli:-none}', need $want: cargo install (takes ~7 min on 2 cores)"
    # Not --locked: the CLI's own lock names webpki-roots 1.0.11, which the registry does not serve.
    # Its own target dir so that a project CARGO_TARGET_DIR is not filled with the CLI's build.
    CARGO_TARGET_DIR="${TMPDIR:-/tmp}/wasm-bindgen-cli-build" \
        cargo install wasm-bindgen-cli --version "$want" --force
    have_cli="$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)"
    [[ "$have_cli" == "$want" ]] || die "after install, wasm-bindgen --version says '$have_cli', not $want
  (is another wasm-bindgen earlier on PATH? $(command -v wasm-bindgen || echo none))"
    say "wasm-bindgen-cli: installed $want"
}

setup_node() {
    need_tool node "install Node.js >= 20.19 (with npm)"
    need_tool npm "install npm (it comes with Node.js)"
    local major minor
    IFS=. read -r major minor _ <<<"$(node --version | tr -d v)"
    if ((major < 20 || (major == 20 && minor < 19))); then
        die "Node.js $(node --version) is too old: vite 8 needs >= 20.19"
    fi
    local stamp="node_modules/.setup-lock.sha256" lock_sum
    lock_sum="$(sha256sum package-lock.json | awk '{print $1}')"
    if [[ -f "$stamp" && "$(cat "$stamp")" == "$lock_sum" ]]; then
        say "node: node_modules matches package-lock.json (node $(node --version))"
        return
    fi
    say "node: package-lock.json changed since the last install: npm ci"
    npm ci --no-audit --no-fund --loglevel=error
    echo "$lock_sum" >"$stamp"
    say "node: installed $(find node_modules -mindepth 1 -maxdepth 1 | wc -l) packages"
}

start=$SECONDS
setup_browser
setup_rust
setup_wasm_bindgen
setup_node
say "done in $((SECONDS - start)) s"
