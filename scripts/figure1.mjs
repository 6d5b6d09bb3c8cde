// The paper's Fig. 1: one model remeshed at two λ, side by side with their vertex counts.
//
//   npm run build && node scripts/figure1.mjs [OUT.png] [lambdaA] [lambdaB]
//
// Builds the page (www/), serves it, opens the built-in bunny at each λ in headless Chromium,
// screenshots the output view and writes both, captioned, as one PNG (default docs/figure1.png,
// λ 0.04 and 0.01).
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT, buildPage, launch, serve } from '../tests/e2e/harness.mjs';

const [out = join(ROOT, 'docs', 'figure1.png'), ...lambdas] = process.argv.slice(2);
const pair = lambdas.length === 2 ? lambdas : ['0.04', '0.01'];

const built = await buildPage();
const server = await serve(built);
const browser = await launch();
const dir = await mkdtemp(join(tmpdir(), 'figure1-'));
try {
  const shots = [];
  for (const lambda of pair) {
    const page = await browser.context.newPage();
    await page.setViewportSize({ width: 1100, height: 800 });
    await page.goto(`${server.url}?lambda=${lambda}`);
    await page.evaluate(() => localStorage.removeItem('delaunay-remesh.density'));
    await page.waitForFunction(() => document.querySelector('[data-testid=status]').textContent === 'done',
      null, { timeout: 600_000 });
    const vertices = await page.evaluate(() => {
      const row = [...document.querySelectorAll('[data-testid=stats] tr')]
        .find((r) => r.cells[0]?.textContent.trim() === 'vertices');
      return row?.cells[2]?.textContent.trim();
    });
    const file = join(dir, `lambda-${lambda}.png`);
    await page.getByTestId('output-view').screenshot({ path: file });
    shots.push({ lambda, vertices, data: (await readFile(file)).toString('base64') });
    await page.close();
  }
  const page = await browser.context.newPage();
  await page.setViewportSize({ width: 900, height: 420 });
  const cells = shots.map((s) => `<figure><img src="data:image/png;base64,${s.data}">
    <figcaption>λ = ${s.lambda}: ${s.vertices} vertices</figcaption></figure>`).join('');
  await page.setContent(`<style>body{margin:0;display:flex;background:#fff;font:16px sans-serif}
    figure{margin:8px;flex:1;text-align:center} img{width:100%;height:360px;object-fit:contain}</style>${cells}`);
  await page.screenshot({ path: out, type: 'png' });
  console.log(`figure1: ${out} (${shots.map((s) => `λ ${s.lambda}: ${s.vertices} vertices`).join(', ')})`);
} finally {
  await browser.close();
  await server.close();
  await rm(built, { recursive: true, force: true });
  await rm(dir, { recursive: true, force: true });
}
