// Test harness of the page's end-to-end tests: builds the page with vite into a temporary
// folder, serves it from a small static server on a free localhost port, and launches Debian's
// Chromium through playwright-core (never a downloaded browser) with a fresh profile.
import { execFile } from 'node:child_process';
import { execFileSync } from 'node:child_process';
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { chromium } from 'playwright-core';

export const ROOT = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const TYPES = {
  '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.wasm': 'application/wasm', '.obj': 'text/plain', '.png': 'image/png', '.svg': 'image/svg+xml',
  '.json': 'application/json',
};
export const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

/** `vite build` of www/ into a fresh temporary folder; returns that folder. */
export async function buildPage() {
  const outDir = await mkdtemp(join(tmpdir(), 'dr-page-'));
  const vite = join(ROOT, 'node_modules', '.bin', 'vite');
  await promisify(execFile)(vite, ['build', 'www', '--outDir', outDir, '--emptyOutDir', '--logLevel', 'warn'], {
    cwd: ROOT,
    env: { ...process.env, VITE_CONFIG_NATIVE_IGNORE_WARNING: 'true' },
  });
  return outDir;
}

/** Serves `dir` on 127.0.0.1 at a free port; resolves to { url, close }. */
export async function serve(dir) {
  const server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url, 'http://x').pathname);
    const file = normalize(join(dir, path.endsWith('/') ? `${path}index.html` : path));
    if (!file.startsWith(dir)) return void response.writeHead(403).end();
    try {
      const body = await readFile(file);
      response.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
      response.end(body);
    } catch {
      response.writeHead(404).end('not found');
    }
  });
  await new Promise((done) => server.listen(0, '127.0.0.1', done));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}/`, close: () => new Promise((done) => server.close(done)) };
}

/** Debian's Chromium binary: `command -v chromium`. */
export function chromiumPath() {
  return process.env.CHROMIUM ?? execFileSync('sh', ['-c', 'command -v chromium'], { encoding: 'utf8' }).trim();
}

/** Launches Chromium with a fresh profile; resolves to { context, close }. */
export async function launch() {
  const profile = await mkdtemp(join(tmpdir(), 'dr-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath(),
    args: CHROMIUM_ARGS,
    headless: true,
    acceptDownloads: true,
    viewport: { width: 1280, height: 860 },
  });
  return {
    context,
    close: async () => {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/**
 * The page's status helpers for a test file whose tab `getPage()` returns (set in `before`):
 * `status()` is the status text; `settledAfter(action)` runs `action`, waits for the page's
 * next settled status (done, error, …; the status element counts them in `data-settled`) and
 * returns its text.
 */
export function statusHelpers(getPage, timeout) {
  const status = () => getPage().getByTestId('status').textContent();
  const settledCount = () => getPage().getByTestId('status').evaluate((s) => Number(s.dataset.settled ?? 0));
  async function settledAfter(action) {
    const before = await settledCount();
    await action();
    await getPage().waitForFunction(
      (n) => Number(document.querySelector('[data-testid=status]').dataset.settled ?? 0) > n,
      before,
      { timeout },
    );
    return status();
  }
  return { status, settledAfter };
}
