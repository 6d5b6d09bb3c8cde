#!/usr/bin/env bash
# Self-test of scripts/setup.sh's "missing" branches on a machine that has everything: runs the
# script with fake tools in front of (or instead of) the real ones, and checks what it decided
# and which install commands it issued. No real install happens except `apt-get` in case 1
# (root on Debian only: it updates the package lists and finds chromium installed).
#   1. chromium missing, root on Debian  -> apt-get install chromium chromium-driver
#   2. chromium missing, not root        -> error that says what to install
#   3. wasm target, rustfmt missing      -> rustup target add / component add
#   4. wasm-bindgen of another version   -> cargo install wasm-bindgen-cli --version <Cargo.lock's>
#   5. package-lock.json changed         -> npm ci, and a second run skips it
set -uo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
fake="$(mktemp -d "${TMPDIR:-/tmp}/setup-check.XXXXXX")"
trap 'rm -rf "$fake"' EXIT
failures=0
passes=0
pass() { echo "check-setup: ok: $*"; passes=$((passes + 1)); }
fail() { echo "check-setup: FAILED: $*"; failures=$((failures + 1)); }

# A bin dir with every tool of the real PATH except the named ones.
path_without() {
    local dir="$fake/path-$RANDOM" entry tool
    mkdir -p "$dir"
    IFS=: read -ra entries <<<"$PATH"
    for entry in "${entries[@]}"; do
        for tool in "$entry"/*; do
            [[ -x "$tool" && ! -e "$dir/${tool##*/}" ]] && ln -s "$tool" "$dir/${tool##*/}"
        done
    done
    for tool in "$@"; do rm -f "$dir/$tool"; done
    echo "$dir"
}

# Fake cargo home: cargo/rustup wrappers that log their calls and fake the installs; every other
# call goes to the real tool.
make_fake_cargo_home() {
    local home="$fake/cargo-home"
    mkdir -p "$home/bin"
    local real_cargo real_rustup
    real_cargo="$(command -v cargo)"
    real_rustup="$(command -v rustup)"
    cat >"$home/bin/cargo" <<FAKE
#!/usr/bin/env bash
echo "cargo \$*" >>"$fake/calls.log"
if [[ "\$1" == install ]]; then
    printf '#!/bin/sh\necho "wasm-bindgen %s"\n' "\$4" >"$home/bin/wasm-bindgen"
    printf '#!/bin/sh\necho "wasm-bindgen-test-runner %s"\n' "\$4" >"$home/bin/wasm-bindgen-test-runner"
    chmod +x "$home/bin/wasm-bindgen" "$home/bin/wasm-bindgen-test-runner"
    exit 0
fi
exec "$real_cargo" "\$@"
FAKE
    cat >"$home/bin/rustup" <<FAKE
#!/usr/bin/env bash
echo "rustup \$*" >>"$fake/calls.log"
case "\$*" in
    "target list --installed") echo x86_64-unknown-linux-gnu ;;
    "component list --installed") echo clippy-x86_64-unknown-linux-gnu ;;
    "target add"*|"component add"*) ;;
    *) exec "$real_rustup" "\$@" ;;
esac
FAKE
    printf '#!/bin/sh\necho "wasm-bindgen 0.2.100"\n' >"$home/bin/wasm-bindgen"
    printf '#!/bin/sh\necho "wasm-bindgen-test-runner 0.2.100"\n' >"$home/bin/wasm-bindgen-test-runner"
    chmod +x "$home/bin/"*
    echo "$home"
}

cd "$root"

# 1. chromium missing, root on Debian.
if [[ "$(id -u)" == 0 && -f /etc/debian_version ]]; then
    out="$(PATH="$(path_without chromium chromedriver)" bash scripts/setup.sh 2>&1)"
    if grep -q "installing Debian packages chromium chromium-driver" <<<"$out" \
        && grep -q "still not on PATH" <<<"$out"; then
        pass "chromium missing as root: apt-get install ran (and, PATH hiding it, was reported)"
    else
        fail "chromium missing as root: $out"
    fi
fi

# 2. chromium missing, not root (a fake `id`).
dir="$(path_without chromium chromedriver id)"
printf '#!/bin/sh\necho 1000\n' >"$dir/id" && chmod +x "$dir/id"
out="$(PATH="$dir" bash scripts/setup.sh 2>&1)"
if [[ $? != 0 ]] && grep -q "apt-get install chromium chromium-driver" <<<"$out"; then
    pass "chromium missing, not root: fails and says what to install"
else
    fail "chromium missing, not root: $out"
fi

# 3 + 4. wasm target, rustfmt and the right wasm-bindgen missing (fake cargo home).
home="$(make_fake_cargo_home)"
want="$(awk '/^name = "wasm-bindgen"$/ {f=1; next} f && /^version/ {gsub(/"/,"",$3); print $3; exit}' Cargo.lock)"
out="$(CARGO_HOME="$home" PATH="$home/bin:$(path_without wasm-bindgen wasm-bindgen-test-runner cargo rustup)" \
    SETUP_SKIP_BROWSER=1 bash scripts/setup.sh 2>&1)"
calls="$(cat "$fake/calls.log" 2>/dev/null)"
grep -q "rustup target add wasm32-unknown-unknown" <<<"$calls" && pass "missing wasm target: rustup target add" \
    || fail "missing wasm target: $calls / $out"
grep -q "rustup component add rustfmt" <<<"$calls" && pass "missing rustfmt: rustup component add" \
    || fail "missing rustfmt: $calls / $out"
if grep -q "cargo install wasm-bindgen-cli --version $want --force" <<<"$calls" \
    && ! grep -q -- "--locked" <<<"$calls" && grep -q "installed $want" <<<"$out"; then
    pass "wasm-bindgen 0.2.100 installed, $want locked: cargo install --version $want (not --locked)"
else
    fail "wasm-bindgen version mismatch: $calls / $out"
fi
: >"$fake/calls.log"
CARGO_HOME="$home" PATH="$home/bin:$(path_without wasm-bindgen wasm-bindgen-test-runner cargo rustup)" \
    SETUP_SKIP_BROWSER=1 bash scripts/setup.sh >/dev/null 2>&1
grep -q "cargo install" "$fake/calls.log" && fail "second run installed wasm-bindgen again" \
    || pass "wasm-bindgen of the right version: no install"

# 5. package-lock.json changed: stamp mismatch -> npm ci; then a second run skips it.
echo stale >node_modules/.setup-lock.sha256
out="$(SETUP_SKIP_BROWSER=1 bash scripts/setup.sh 2>&1)"
grep -q "npm ci" <<<"$out" && pass "changed lock: npm ci" || fail "changed lock: $out"
out="$(SETUP_SKIP_BROWSER=1 bash scripts/setup.sh 2>&1)"
grep -q "node_modules matches" <<<"$out" && pass "unchanged lock: no npm ci" || fail "unchanged lock: $out"

echo "check-setup: $passes passed, $failures failed"
exit $((failures > 0))
