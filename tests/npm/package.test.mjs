// The npm package as a user gets it: `npm pack` of pkg/, installed from the tarball into a
// throw-away project in a temp dir; then
//   1. a Node ES-module script (project/node_smoke.mjs) imports it and uses the API,
//   2. vite builds a small page (project/index.html + page.js) that imports it, and headless
//      Chromium runs the built page; webpack 5 builds the same page, and Chromium runs it too,
//   3. tsc --strict checks index.d.ts against project/types.ts; the README's examples run.
// Both scripts run the same checks (project/checks.js) and report { ok, checks, failures }.
// Needs `npm run build` first (pkg/), chromium on PATH, and the repo's node_modules (vite,
// playwright-core).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, execFile } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readdirSync, rmSync, writeFileSync, readFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { join, extname, resolve } from 'node:path';
import { promisify } from 'node:util';
import { gzipSync } from 'node:zlib';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = fileURLToPath(new URL('.', import.meta.url));
const repo = resolve(here, '../..');
const pkgDir = process.env.PKG_DIR ?? join(repo, 'pkg');
let work;
let project;

before(() => {
    work = mkdtempSync(join(tmpdir(), 'delaunay-remesh-npm-'));
    execFileSync('npm', ['pack', pkgDir, '--pack-destination', work, '--silent'], { stdio: 'pipe' });
    const tarball = readdirSync(work).find((f) => f.endsWith('.tgz'));
    assert.ok(tarball, 'npm pack made no tarball');
    project = join(work, 'project');
    cpSync(join(here, 'project'), project, { recursive: true });
    for (const name of ['suzanne.obj', 'spot.obj']) {
        cpSync(join(repo, 'tests/data', name), join(project, name));
    }
    writeFileSync(
        join(project, 'package.json'),
        JSON.stringify({ name: 'throw-away', private: true, type: 'module' }, null, 2),
    );
    execFileSync(
        'npm',
        ['install', '--no-audit', '--no-fund', '--loglevel=error', join(work, tarball)],
        { cwd: project, stdio: 'pipe' },
    );
});

after(() => {
    if (work && !process.env.KEEP_NPM_TEST_DIR) rmSync(work, { recursive: true, force: true });
});

function assertAllChecksPassed(result, t) {
    assert.deepEqual(result.failures, [], `failed checks:\n${result.failures.join('\n')}`);
    assert.ok(result.checks >= 60, `only ${result.checks} checks ran`);
    assert.equal(result.ok, true);
    t.diagnostic(`${result.checks} checks passed`);
}

test('the tarball holds the files package.json names, and only those', () => {
    const installed = join(project, 'node_modules', 'delaunay-remesh');
    const manifest = JSON.parse(readFileSync(join(installed, 'package.json'), 'utf8'));
    assert.equal(manifest.name, 'delaunay-remesh');
    assert.equal(manifest.type, 'module');
    const files = readdirSync(installed).sort();
    const shipped = manifest.files.filter((f) => readdirSync(pkgDir).includes(f));
    assert.ok(shipped.includes('delaunay_remesh_bg.wasm') && shipped.includes('index.d.ts'));
    const expected = [...shipped, 'package.json'].sort();
    assert.deepEqual(files, expected);
});

test('the .wasm stays under 464 KiB gzipped (the package size budget, ARCHITECTURE.md)', (t) => {
    const wasm = readFileSync(join(pkgDir, 'delaunay_remesh_bg.wasm'));
    const gzipped = gzipSync(wasm, { level: 9 }).length;
    t.diagnostic(`wasm ${(wasm.length / 1024).toFixed(0)} KiB raw, ${(gzipped / 1024).toFixed(0)} KiB gzipped`);
    assert.ok(gzipped < 464 * 1024, `${gzipped} bytes gzipped`);
});

test('a Node ES-module script imports the package and uses it', async (t) => {
    const { stdout } = await promisify(execFile)('node', ['node_smoke.mjs'], { cwd: project });
    assertAllChecksPassed(JSON.parse(stdout.trim().split('\n').pop()), t);
});

test('in Node the package reads every format fixture and writes every output format', async (t) => {
    const api = await import(pathToFileURL(join(project, 'node_modules/delaunay-remesh/node.js')));
    const fixture = (name) => readFileSync(join(repo, 'tests/data/formats', name));
    const good = {
        'torus.obj': 'obj', 'torus_binary.stl': 'stl', 'torus_ascii.stl': 'stl', 'torus_ascii.ply': 'ply',
        'torus_le.ply': 'ply', 'torus_be.ply': 'ply', 'torus.off': 'off', 'torus_colour.off': 'off',
        'torus_nodes.gltf': 'gltf', 'torus_mirrored.glb': 'glb',
    };
    for (const [name, format] of Object.entries(good)) {
        const mesh = api.parseMesh(fixture(name), { name });
        assert.equal(mesh.format, format, name);
        const info = api.inspect(mesh.vertices, mesh.faces, { faceLines: mesh.faceLines });
        assert.ok(info.remeshable, `${name}: ${JSON.stringify(info.problems)}`);
        assert.deepEqual([info.surfaceVertices, info.triangles, info.genus], [60, 120, 1], name);
    }
    const broken = {
        'broken_truncated.stl': ['StlTruncated', 'byteOffset', 584],
        'broken_format.ply': ['PlyHeader', 'line', 2],
        'broken_count.off': ['OffCountMismatch', 'line', 118],
        'broken_magic.glb': ['GlbBadMagic', 'byteOffset', 0],
        'broken_external.gltf': ['GltfExternalData', 'object', 'buffers[0]'],
    };
    for (const [name, [code, key, value]] of Object.entries(broken)) {
        assert.throws(() => api.parseMesh(fixture(name), { name }), (e) => e instanceof Error && e.code === code
            && e[key] === value && e.file === name && e.message.startsWith(`${name}: `), name);
    }
    const ply = api.parseMesh(fixture('torus_le.ply'));
    const out = api.remesh(ply.vertices, ply.faces, 0.05, { float64: true, verify: true });
    assert.deepEqual(out.verification, { ok: true, message: '' }, 'the invariant checker on the output');
    assert.equal(out.report.converged, true);
    for (const format of api.OUTPUT_FORMATS) {
        const back = api.parseMesh(api.writeMesh(out, format));
        assert.equal(back.format, format);
        assert.equal(back.vertices.length, out.vertices.length, format);
        assert.equal(back.faces.sizes.length, out.faces.length / 3, format);
    }
    t.diagnostic(`${Object.keys(good).length} formats read, ${Object.keys(broken).length} broken files refused`);
});

test('a vite build of a small page imports the package; the page works in headless Chromium', async (t) => {
    const { build } = await import('vite');
    const outDir = join(work, 'dist');
    await build({ root: project, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
    const emitted = readdirSync(join(outDir, 'assets'));
    assert.ok(emitted.some((f) => f.endsWith('.wasm')), `vite emitted no .wasm: ${emitted}`);

    const result = await inBrowser(await serveStatic(outDir), () => window.__result);
    assertAllChecksPassed(result, t);
});

// Opens the server's page in headless Chromium; waits for `ready()` to be truthy in the page
// and returns its value. Page errors fail the test.
async function inBrowser(server, ready) {
    const { chromium } = await import('playwright-core');
    const browser = await chromium.launch({
        executablePath: execFileSync('sh', ['-c', 'command -v chromium'], { encoding: 'utf8' }).trim(),
        args: [
            '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
            '--disable-background-networking', '--disable-component-update', '--disable-sync',
        ],
    });
    try {
        const page = await browser.newPage();
        const errors = [];
        page.on('pageerror', (e) => errors.push(String(e)));
        await page.goto(`http://127.0.0.1:${server.address().port}/`);
        const handle = await page.waitForFunction(ready, null, { timeout: 120_000 });
        const value = await handle.jsonValue();
        assert.deepEqual(errors, []);
        return value;
    } finally {
        await browser.close();
        server.close();
    }
}

test('a webpack 5 build of the same page imports the package; it works in headless Chromium', async (t) => {
    const { default: webpack } = await import('webpack');
    const outDir = join(work, 'webpack-dist');
    const stats = await promisify(webpack)({
        mode: 'production',
        context: project,
        entry: './page.js',
        output: { path: outDir, filename: 'main.js' },
        // page.js imports the OBJ text as `./suzanne.obj?raw` (vite's syntax); the same here.
        module: { rules: [{ resourceQuery: /raw/, type: 'asset/source' }] },
        performance: { hints: false },
    });
    assert.ok(!stats.hasErrors(), stats.toString({ all: false, errors: true }));
    const emitted = readdirSync(outDir);
    assert.ok(emitted.some((f) => f.endsWith('.wasm')), `webpack emitted no .wasm: ${emitted}`);
    writeFileSync(join(outDir, 'index.html'),
        '<!doctype html><html><body><pre id="out"></pre><script src="main.js"></script></body></html>');
    const result = await inBrowser(await serveStatic(outDir), () => window.__result);
    assertAllChecksPassed(result, t);
});

test('the TypeScript declarations accept the documented calls and reject wrong ones', async () => {
    const tsc = join(repo, 'node_modules/typescript/bin/tsc');
    for (const resolution of ['nodenext', 'bundler']) {
        const module = resolution === 'bundler' ? 'esnext' : 'nodenext';
        await promisify(execFile)('node', [tsc, '-p', 'tsconfig.json', '--module', module,
            '--moduleResolution', resolution], { cwd: project }).catch((e) => {
            assert.fail(`tsc (${resolution}) failed:\n${e.stdout}${e.stderr}`);
        });
    }
});

test('every field of a real report and mesh info is declared in index.d.ts', async () => {
    const api = await import(pathToFileURL(join(project, 'node_modules/delaunay-remesh/node.js')));
    const declarations = readFileSync(join(project, 'node_modules/delaunay-remesh/index.d.ts'), 'utf8');
    const declared = new Set([...declarations.matchAll(/^\s*(\w+)\??:/gm)].map((m) => m[1]));
    const fields = (o) => Object.entries(o).flatMap(([k, v]) =>
        (v && typeof v === 'object' && !Array.isArray(v) && !/^\d+$/.test(Object.keys(v)[0] ?? '')
            ? [k, ...fields(v)] : [k]));
    const cube = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1];
    const quads = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]];
    const report = api.remesh(cube, quads, 0.1).report;
    const info = api.inspect(cube, quads);
    const progress = [];
    api.remesh(cube, quads, 0.1, { onProgress: (p) => { progress.push(p); } });
    const missing = [...fields(report), ...fields(info), ...fields(progress[0])]
        .filter((k) => !/^\d+$/.test(k) && !declared.has(k));
    assert.deepEqual([...new Set(missing)], [], 'fields without a declaration');
});

test('the bad-input corpus (tests/data/bad) gives its expected codes through the package', async () => {
    const api = await import(pathToFileURL(join(project, 'node_modules/delaunay-remesh/node.js')));
    const dir = join(repo, 'tests/data/bad');
    const expected = readFileSync(join(dir, 'expected.txt'), 'utf8').split('\n')
        .filter((l) => l.trim() && !l.startsWith('#')).map((l) => l.split(/\s+/));
    assert.ok(expected.length >= 30);
    const wrong = [];
    for (const [name, code] of expected) {
        let got;
        try {
            const mesh = api.parseObj(readFileSync(join(dir, name)));
            const info = api.inspect(mesh.vertices, mesh.faces, { faceLines: mesh.faceLines });
            const out = api.remesh(mesh.vertices, mesh.faces, 0.1, { maxVertices: 400, maxSeconds: 30, verify: true });
            assert.ok(info.remeshable && out.faces.length > 0, name);
            assert.ok(out.verification.ok, `${name}: ${out.verification.message}`);
            got = 'ok';
        } catch (e) {
            if (!e.code) throw e;
            got = e.code;
        }
        if (got !== code) wrong.push(`${name}: ${got} (expected ${code})`);
    }
    assert.deepEqual(wrong, []);
});

test('maxSeconds stops a run with stopReason "time limit" and the mesh so far', async () => {
    const api = await import(pathToFileURL(join(project, 'node_modules/delaunay-remesh/node.js')));
    const mesh = api.parseObj(readFileSync(join(project, 'spot.obj')));
    const out = api.remesh(mesh.vertices, mesh.faces, 0.005, { maxSeconds: 0.05, verify: true });
    assert.equal(out.report.stopReason, 'time limit');
    assert.ok(out.verification.ok, out.verification.message);
    assert.equal(out.report.converged, false);
    assert.ok(out.faces.length > 0);
    assert.throws(() => api.remesh(mesh.vertices, mesh.faces, 0.1, { maxSeconds: -1 }),
        (e) => e.code === 'InvalidMaxSeconds');
    assert.throws(() => api.remesh(mesh.vertices, mesh.faces, 0.1, { maxVertices: 4_000_000 }),
        (e) => e.code === 'InvalidMaxVertices' && /GB/.test(e.message));
});

// The package README's examples, as a user would paste them.
function readmeExample(heading) {
    const readme = readFileSync(join(project, 'node_modules/delaunay-remesh/README.md'), 'utf8');
    const section = readme.slice(readme.indexOf(`## ${heading}`));
    const match = /```js\n([\s\S]*?)```/.exec(section);
    assert.ok(match, `no js example under "## ${heading}"`);
    return match[1];
}

test("the README's Node example runs on an OBJ file", async (t) => {
    writeFileSync(join(project, 'remesh-file.mjs'), readmeExample('Node'));
    const run = promisify(execFile);
    const { stdout } = await run('node', ['remesh-file.mjs', 'spot.obj', 'out.obj', '0.05'], { cwd: project });
    t.diagnostic(stdout.trim());
    const api = await import(pathToFileURL(join(project, 'node_modules/delaunay-remesh/node.js')));
    const out = api.parseObj(readFileSync(join(project, 'out.obj')));
    const info = api.inspect(out.vertices, out.faces);
    assert.ok(info.remeshable, `output not closed and manifold: ${JSON.stringify(info.problems)}`);
    assert.equal(info.eulerCharacteristic, 2);
    // An open input: the example reports the problems and exits 1.
    await assert.rejects(run('node', ['remesh-file.mjs', 'suzanne.obj', 'bad.obj'], { cwd: project }),
        (e) => e.code === 1 && /BoundaryEdges/.test(e.stderr));
});

test("the README's three.js example works in a vite-built page", async (t) => {
    const dir = join(work, 'three-app');
    cpSync(project, dir, { recursive: true, filter: (f) => !f.endsWith('.obj') });
    mkdirSync(join(dir, 'public'), { recursive: true });
    cpSync(join(repo, 'tests/data/spot.obj'), join(dir, 'public/bunny.obj'));
    writeFileSync(join(dir, 'index.html'),
        '<!doctype html><html><body><script type="module" src="./example.js"></script></body></html>');
    writeFileSync(join(dir, 'example.js'), [
        'const scene = new THREE.Scene();',
        readmeExample('three.js'),
        'window.__result = { positions: geometry.attributes.position.count, indices: geometry.index.count,',
        '    vertices: report.outputVertices, triangles: report.outputTriangles, meshes: scene.children.length };',
    ].join('\n'));
    const { build } = await import('vite');
    const outDir = join(work, 'three-dist');
    await build({
        root: dir, logLevel: 'warn',
        resolve: { alias: { three: join(repo, 'node_modules/three') } },
        build: { outDir, emptyOutDir: true, target: 'es2022' },
    });
    const result = await inBrowser(await serveStatic(outDir), () => window.__result);
    assert.equal(result.positions, result.vertices);
    assert.equal(result.indices, 3 * result.triangles);
    assert.equal(result.meshes, 1);
});

const mime = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.obj': 'text/plain' };

function serveStatic(dir) {
    const server = createServer((req, res) => {
        const path = new URL(req.url, 'http://x').pathname;
        const file = join(dir, path === '/' ? 'index.html' : path);
        try {
            const body = readFileSync(file);
            res.writeHead(200, { 'content-type': mime[extname(file)] ?? 'application/octet-stream' });
            res.end(body);
        } catch {
            res.writeHead(404).end();
        }
    });
    return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok(server)));
}
