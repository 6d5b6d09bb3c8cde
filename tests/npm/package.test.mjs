// The npm package as a user gets it: `npm pack` of pkg/, installed from the tarball into a
// throw-away project in a temp dir; then
//   1. a Node ES-module script (project/node_smoke.mjs) imports it and uses the API,
//   2. vite builds a small page (project/index.html + page.js) that imports it, and headless
//      Chromium runs the built page.
// Both scripts run the same checks (project/checks.js) and report { ok, checks, failures }.
// Needs `npm run build` first (pkg/), chromium on PATH, and the repo's node_modules (vite,
// playwright-core).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, execFile } from 'node:child_process';
import { cpSync, mkdtempSync, readdirSync, rmSync, writeFileSync, readFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { join, extname, resolve } from 'node:path';
import { promisify } from 'node:util';
import { fileURLToPath } from 'node:url';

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
    for (const name of ['suzanne.obj']) {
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
    assert.ok(result.checks >= 30, `only ${result.checks} checks ran`);
    assert.equal(result.ok, true);
    t.diagnostic(`${result.checks} checks passed${
        result.skipped.length ? `; skipped: ${result.skipped.join(', ')}` : ''}`);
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

test('a Node ES-module script imports the package and uses it', async (t) => {
    const { stdout } = await promisify(execFile)('node', ['node_smoke.mjs'], { cwd: project });
    assertAllChecksPassed(JSON.parse(stdout.trim().split('\n').pop()), t);
});

test('a vite build of a small page imports the package; the page works in headless Chromium', async (t) => {
    const { build } = await import('vite');
    const outDir = join(work, 'dist');
    await build({ root: project, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
    const emitted = readdirSync(join(outDir, 'assets'));
    assert.ok(emitted.some((f) => f.endsWith('.wasm')), `vite emitted no .wasm: ${emitted}`);

    const server = await serveStatic(outDir);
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
        const handle = await page.waitForFunction(() => window.__result, null, { timeout: 60_000 });
        const result = await handle.jsonValue();
        assert.deepEqual(errors, []);
        assertAllChecksPassed(result, t);
    } finally {
        await browser.close();
        server.close();
    }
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
