// Paired benchmark: the same remesh run natively (target/release/remesh --json) and through the
// npm package in Node (pkg/, built by `npm run build`), interleaved, a few rounds. Prints per
// model the speed ratio native/wasm (1.0: wasm as fast as native; issue 10 asks >= 0.7) of the
// whole run and of every `timings` step, from the minimum over rounds of each side.
//
//   cargo build --release --bin remesh && npm run build
//   node examples/bench_wasm_native.mjs [--rounds N] [--vertices N] [--max-radius R]
//        [--lambda L] [--warm] [MODEL.obj ...]
//
// Defaults: 3 rounds; the shared models /work/shared/meshes/{bunny,spot,fandisk,mc_genus2}.obj
// plus a bumpy torus from /work/shared/tools/gen_surface.py (made in the temp dir); default λ;
// `maxRadius` calibrated natively (three runs) so the output has about --vertices (30000)
// vertices, then the same maxRadius on both sides. Each wasm run is a fresh `node` process, as
// each native run is a fresh process (V8 compiles the module with Liftoff and tiers hot
// functions up to TurboFan while it runs; that is part of what a user waits for); --warm runs
// the model once more in the same process first and times the second run.
// Step times are wall-clock (the report's own `timings`, the same clock::now() on both sides),
// so on a busy machine compare the CPU lines: the native process's user+sys (less reading and
// writing), the wasm call's CPU over all of Node's threads (with V8's background TurboFan
// compiles) and over its main thread alone (Linux /proc). Figures: README "Performance",
// ARCHITECTURE.md "The JavaScript side".
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, basename } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repo = resolve(fileURLToPath(new URL('.', import.meta.url)), '..');
const args = process.argv.slice(2);

// CPU seconds of this process's main thread (Linux: /proc/self/task/PID/stat, in clock ticks
// of 1/100 s): the remesh call without V8's background compile threads.
function mainThreadCpu() {
    const stat = readFileSync(`/proc/self/task/${process.pid}/stat`, 'utf8');
    const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
    return (Number(fields[11]) + Number(fields[12])) / 100;
}

if (args[0] === '--child') {
    // One wasm run: --child MODEL LAMBDA MAX_RADIUS WARM; prints {seconds, report} as JSON.
    const [, model, lambda, maxRadius, warm] = args;
    const api = await import(pathToFileURL(join(repo, 'pkg/node.js')).href);
    const mesh = api.parseMesh(readFileSync(model), { name: model });
    const options = { maxRadius: Number(maxRadius) };
    if (warm === '1') api.remesh(mesh.vertices, mesh.faces, Number(lambda), options);
    const cpu0 = process.cpuUsage();
    const main0 = mainThreadCpu();
    const start = performance.now();
    const out = api.remesh(mesh.vertices, mesh.faces, Number(lambda), options);
    const seconds = (performance.now() - start) / 1000;
    const used = process.cpuUsage(cpu0);
    const cpu = (used.user + used.system) / 1e6;
    const main = mainThreadCpu() - main0;
    process.stdout.write(JSON.stringify({ seconds, cpu, main, report: out.report }));
    process.exit(0);
}

let rounds = 3;
let vertices = 30000;
let maxRadius = null;
let lambda = 0.02;
let warm = false;
const models = [];
for (let i = 0; i < args.length; i++) {
    const a = args[i];
    if (a === '--rounds') rounds = Number(args[++i]);
    else if (a === '--vertices') vertices = Number(args[++i]);
    else if (a === '--max-radius') maxRadius = Number(args[++i]);
    else if (a === '--lambda') lambda = Number(args[++i]);
    else if (a === '--warm') warm = true;
    else if (a.startsWith('--')) throw new Error(`unknown option ${a}`);
    else models.push(a);
}
const tmp = mkdtempSync(join(tmpdir(), 'bench-wasm-native-'));
if (models.length === 0) {
    for (const name of ['bunny', 'spot', 'fandisk', 'mc_genus2']) {
        models.push(`/work/shared/meshes/${name}.obj`);
    }
    const torus = join(tmp, 'torus_seed7.obj');
    execFileSync('python3', ['/work/shared/tools/gen_surface.py', torus, '--kind', 'torus',
        '--seed', '7', '--res', '160']);
    models.push(torus);
}
const cli = join(repo, 'target/release/remesh');
for (const needed of [cli, join(repo, 'pkg/node.js')]) {
    if (!existsSync(needed)) throw new Error(`${needed} missing: cargo build --release --bin remesh && npm run build`);
}

function native(model, r) {
    const start = performance.now();
    const rusage = join(tmp, 'rusage.txt');
    const text = execFileSync('/usr/bin/time', ['-f', '%U %S', '-o', rusage, cli, model,
        '-o', join(tmp, 'out.obj'), '--json', '--lambda', String(lambda), '--max-radius',
        String(r)], { maxBuffer: 1 << 26 });
    const seconds = (performance.now() - start) / 1000;
    const report = JSON.parse(text);
    // The CLI's report also times reading and writing files, which the package does not do.
    const t = report.timings;
    const io = (t.read ?? 0) + (t.write ?? 0);
    const [user, sys] = readFileSync(rusage, 'utf8').trim().split(/\s+/).slice(-2).map(Number);
    return { seconds, report, core: t.total - io, cpu: user + sys - io };
}

function wasm(model, r) {
    const text = execFileSync(process.execPath, [fileURLToPath(import.meta.url), '--child', model,
        String(lambda), String(r), warm ? '1' : '0'], { maxBuffer: 1 << 26 });
    const run = JSON.parse(text);
    const t = run.report.timings;
    return { ...run, core: t.total - (t.read ?? 0) - (t.write ?? 0) };
}

// maxRadius giving about `vertices` output vertices: the count goes as 1/r² where r binds.
function calibrate(model) {
    const text = readFileSync(model, 'utf8');
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (const line of text.split('\n')) {
        if (!line.startsWith('v ')) continue;
        const p = line.split(/\s+/).slice(1, 4).map(Number);
        for (let k = 0; k < 3; k++) {
            lo[k] = Math.min(lo[k], p[k]);
            hi[k] = Math.max(hi[k], p[k]);
        }
    }
    let r = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 150;
    for (let i = 0; i < 3; i++) {
        const n = native(model, r).report.outputVertices;
        r *= Math.sqrt(n / vertices);
    }
    return r;
}

const fmt = (x, d = 3) => (Number.isFinite(x) ? x.toFixed(d) : '-');
const summary = [];
for (const model of models) {
    const r = maxRadius ?? calibrate(model);
    const runs = { native: [], wasm: [] };
    for (let i = 0; i < rounds; i++) {
        runs.native.push(native(model, r));
        runs.wasm.push(wasm(model, r));
    }
    const best = (side, f) => Math.min(...runs[side].map(f));
    const n = runs.native[0].report.outputVertices;
    const nw = runs.wasm[0].report.outputVertices;
    console.log(`\n${basename(model)}: maxRadius ${r.toPrecision(4)}, ${n} vertices natively,`
        + ` ${nw} in wasm; min of ${rounds} rounds${warm ? ' (wasm warm)' : ''}`);
    console.log(`${'step'.padEnd(14)} ${'native s'.padStart(9)} ${'wasm s'.padStart(9)} ${'ratio'.padStart(6)}`);
    const row = (name, a, b) => console.log(`${name.padEnd(14)} ${fmt(a).padStart(9)} ${fmt(b).padStart(9)} ${fmt(a / b, 2).padStart(6)}`);
    const coreN = best('native', (x) => x.core);
    const coreW = best('wasm', (x) => x.core);
    for (const key of Object.keys(runs.native[0].report.timings)) {
        if (key === 'total' || key === 'read' || key === 'write') continue;
        const a = best('native', (x) => x.report.timings[key]);
        const b = best('wasm', (x) => x.report.timings[key]);
        if (a < 0.002 && b < 0.002) continue;
        row(key, a, b);
    }
    row('core total', coreN, coreW);
    row('CPU s*', best('native', (x) => x.cpu), best('wasm', (x) => x.cpu));
    row('main CPU s*', best('native', (x) => x.cpu), best('wasm', (x) => x.main));
    row('call wall*', best('native', (x) => x.seconds), best('wasm', (x) => x.seconds));
    summary.push([basename(model), n, coreN, coreW, best('native', (x) => x.cpu),
        best('wasm', (x) => x.cpu), best('wasm', (x) => x.main)]);
}
console.log('\nratio = native time / wasm time. wall: the report\'s timings.total less read/write.'
    + ' CPU: user+sys of the native process less read/write; of the remesh call in Node, all'
    + ' threads (with V8\'s background compiles) and its main thread alone.');
console.log('model          vertices  native s  wasm s  ratio  native CPU  wasm CPU  ratio  main CPU  ratio');
for (const [name, n, a, b, ca, cb, cm] of summary) {
    console.log(`${name.padEnd(14)} ${String(n).padStart(8)} ${fmt(a).padStart(9)} ${fmt(b).padStart(7)}`
        + ` ${fmt(a / b, 2).padStart(6)} ${fmt(ca).padStart(11)} ${fmt(cb).padStart(9)} ${fmt(ca / cb, 2).padStart(6)}`
        + ` ${fmt(cm).padStart(9)} ${fmt(ca / cm, 2).padStart(6)}`);
}
