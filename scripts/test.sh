#!/usr/bin/env bash
# `npm test`: every test of the project, in the order that fails cheapest first.
#
#   setup      scripts/setup.sh (installs what is missing; about a second when nothing is)
#   fmt        cargo fmt --check
#   clippy     native --all-targets, and wasm32 --lib plus the wasm-only test files, -D warnings;
#              and cargo doc --no-deps --lib with -D warnings (broken or private intra-doc links)
#   native     cargo test (lib, integration tests, CLI tests, doc tests)
#   wasm       the same integration tests compiled to wasm32, run by wasm-bindgen-test in headless
#              Chromium (WASM_BINDGEN_USE_BROWSER=1); fails if no test ran or the browser was not used
#   build      npm run build (the npm package in pkg/)
#   package    tests/npm: npm pack, install the tarball in a throw-away project, a Node script and a
#              vite-built page (in headless Chromium) import it and use it
#   e2e        node --test tests/e2e/ (the page's tests), when that directory has tests
#
# Each stage ends with one `== stage: ok (N s)` line; the first failure stops the run.
# TEST_STAGES="fmt clippy" runs only the named stages (setup always runs unless TEST_SKIP_SETUP=1).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"

run_start=$SECONDS
total_passed=0
total_failed=0
declare -a summary=()
current=""

on_exit() {
    local status=$?
    if ((status != 0)) && [[ -n "$current" ]]; then
        echo "== $current: FAILED (exit $status) after $((SECONDS - stage_start)) s"
        echo "== npm test: FAILED in stage '$current' after $((SECONDS - run_start)) s"
    fi
}
trap on_exit EXIT

wanted() {
    [[ -z "${TEST_STAGES:-}" ]] || [[ " $TEST_STAGES " == *" $1 "* ]]
}

begin() {
    current="$1"
    stage_start=$SECONDS
    echo
    echo "== $current: $2"
}

end() {
    local line="$current: ok ($((SECONDS - stage_start)) s)${1:+, $1}"
    echo "== $line"
    summary+=("$line")
    current=""
}

if [[ "${TEST_SKIP_SETUP:-0}" != 1 ]]; then
    begin setup "scripts/setup.sh"
    bash scripts/setup.sh
    end
fi

if wanted fmt; then
    begin fmt "cargo fmt --check"
    cargo fmt --all -- --check
    end
fi

if wanted clippy; then
    begin clippy "cargo clippy, native and wasm32, -D warnings"
    cargo clippy --all-targets -- -D warnings
    # For wasm32: the library, and the wasm-only test files (the others are linted natively;
    # linting all of them again for wasm32 costs about 2 minutes on a fresh machine).
    wasm_only=()
    for file in tests/*.rs; do
        if grep -q '^#!\[cfg(target_arch = "wasm32")\]' "$file"; then
            wasm_only+=(--test "$(basename "$file" .rs)")
        fi
    done
    cargo clippy --lib "${wasm_only[@]}" --target wasm32-unknown-unknown -- -D warnings
    RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --lib --quiet
    end "wasm32: lib + $((${#wasm_only[@]} / 2)) wasm-only test files; cargo doc"
fi

# Sums the passed/failed counts of every `test result:` line in a log.
count_results() {
    awk '/test result:/ {
            for (i = 1; i <= NF; i++) {
                if ($(i + 1) ~ /^passed/) passed += $i
                if ($(i + 1) ~ /^failed/) failed += $i
            }
         }
         END { printf "%d %d\n", passed, failed }' "$1"
}

# Adds the pass/fail counts of a node --test log to the totals.
add_node_counts() {
    local passed failed
    passed=$(awk '/^ℹ pass / { print $3 }' "$1" | tail -n1)
    failed=$(awk '/^ℹ fail / { print $3 }' "$1" | tail -n1)
    total_passed=$((total_passed + ${passed:-0})) total_failed=$((total_failed + ${failed:-0}))
}

logs="$(mktemp -d "${TMPDIR:-/tmp}/delaunay-remesh-test.XXXXXX")"

if wanted native; then
    begin native "cargo test (native)"
    cargo test 2>&1 | tee "$logs/native.log"
    read -r passed failed < <(count_results "$logs/native.log")
    total_passed=$((total_passed + passed)) total_failed=$((total_failed + failed))
    end "$passed passed, $failed failed"
fi

if wanted wasm; then
    begin wasm "cargo test --target wasm32-unknown-unknown in headless Chromium"
    CHROMEDRIVER="${CHROMEDRIVER:-$(command -v chromedriver || true)}"
    [[ -x "$CHROMEDRIVER" ]] || { echo "chromedriver not found (run scripts/setup.sh)"; exit 1; }
    export CHROMEDRIVER
    # The runner picks the browser from these; it reads webdriver.json from the crate root.
    export WASM_BINDGEN_USE_BROWSER=1
    export WASM_BINDGEN_TEST_TIMEOUT="${WASM_BINDGEN_TEST_TIMEOUT:-120}"
    # --tests: the lib's unit tests are native-only (#[test] in src/); the integration tests in
    # tests/ carry both attributes. The runner rejects -q.
    cargo test --target wasm32-unknown-unknown --tests 2>&1 | tee "$logs/wasm.log"
    read -r passed failed < <(count_results "$logs/wasm.log")
    if ! grep -q "Running headless tests in Chrome" "$logs/wasm.log"; then
        echo "the wasm tests did not run in headless Chrome(ium)"
        exit 1
    fi
    if ((passed == 0)); then
        echo "no wasm test ran"
        exit 1
    fi
    total_passed=$((total_passed + passed)) total_failed=$((total_failed + failed))
    end "$passed passed, $failed failed in headless Chromium"
fi

if wanted build; then
    begin build "npm run build"
    DR_SETUP_DONE=1 bash scripts/build.sh
    end "$(cat pkg/.size.txt 2>/dev/null || true)"
fi

if wanted package; then
    begin package "tests/npm: the packed package in a fresh project (Node + vite + Chromium)"
    node --test --test-reporter=spec tests/npm/ 2>&1 | tee "$logs/package.log"
    add_node_counts "$logs/package.log"
    end "$(grep -E '^ℹ (pass|fail|skipped) ' "$logs/package.log" | tr -d 'ℹ' | paste -sd, | tr -s ' ' | sed 's/^ //')"
fi

if wanted e2e; then
    if compgen -G "tests/e2e/*.test.*" >/dev/null || compgen -G "tests/e2e/*.spec.*" >/dev/null \
        || compgen -G "tests/e2e/**/*.test.*" >/dev/null; then
        begin e2e "node --test tests/e2e/ (the page)"
        node --test --test-reporter=spec tests/e2e/ 2>&1 | tee "$logs/e2e.log"
        add_node_counts "$logs/e2e.log"
        end "$(grep -E '^ℹ (pass|fail|skipped) ' "$logs/e2e.log" | tr -d 'ℹ' | paste -sd, | tr -s ' ' | sed 's/^ //')"
    else
        echo
        echo "== e2e: no tests in tests/e2e/ yet"
        summary+=("e2e: none yet")
    fi
fi

rm -rf "$logs"
echo
echo "== summary"
for line in "${summary[@]}"; do echo "   $line"; done
echo "== npm test: all stages passed in $((SECONDS - run_start)) s"
echo "total: $total_passed passed, $total_failed failed"
