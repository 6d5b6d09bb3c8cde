// End-to-end test of hole filling on the page (issue 13): an open mesh whose holes can be
// filled is loaded with the prompt "N holes — fill them and remesh?", and one click fills the
// holes and remeshes the closed result. A small open cube and a holed quad torus at a coarse λ.
import assert from 'node:assert/strict';
import { readFile, rm } from 'node:fs/promises';
import { after, before, test } from 'node:test';
import { buildPage, launch, serve, statusHelpers } from './harness.mjs';
import { checkClosedTriangleObj, holedTorusObj, openCubeObj } from './meshes.mjs';

const RUN_TIMEOUT = 240_000;
let server, browser, page, built;
const pageErrors = [];

before(async () => {
  built = await buildPage();
  server = await serve(built);
  browser = await launch();
  page = await browser.context.newPage();
  page.on('pageerror', (error) => pageErrors.push(error.message));
  // A coarse λ keeps the first run (the default example) short.
  await page.goto(`${server.url}?verify&lambda=0.1`);
});

after(async () => {
  await browser?.close();
  await server?.close();
  if (built) await rm(built, { recursive: true, force: true });
});

const { settledAfter } = statusHelpers(() => page, RUN_TIMEOUT);

async function outputRows() {
  return page.getByTestId('stats').evaluate((panel) => {
    const rows = {};
    for (const tr of panel.querySelectorAll('tbody tr')) {
      const [name, ...cells] = [...tr.children].map((c) => c.textContent.trim());
      rows[name] = cells.map((c) => Number(c.replaceAll(',', '')));
    }
    return rows;
  });
}

const file = (name, text) => ({ name, mimeType: 'text/plain', buffer: Buffer.from(text) });

test('an open cube: "1 hole — fill it and remesh?", one click gives a closed output', async () => {
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=status]').dataset.settled ?? 0) > 0,
    null, { timeout: RUN_TIMEOUT });
  assert.equal(await page.getByTestId('holes-prompt').isVisible(), false, 'no prompt for the closed example');
  const loaded = await settledAfter(() => page.getByTestId('file-input').setInputFiles(file('open_cube.obj', openCubeObj())));
  assert.equal(loaded, 'loaded; 1 hole — fill it and remesh?');
  assert.equal(await page.getByTestId('holes-prompt').isVisible(), true);
  assert.equal(await page.getByTestId('holes-text').textContent(), '1 hole — fill it and remesh?');
  assert.match(await page.locator('#input-caption').textContent(), /open_cube\.obj/);
  // The previous model's output is not shown (nor downloadable) beside the open mesh.
  assert.equal(await page.locator('#output-caption').textContent(), 'Output (none yet)');
  assert.equal(await page.getByTestId('download').isDisabled(), true);
  assert.ok(Number.isNaN((await outputRows()).vertices[1]), 'no output figures before the fill');
  assert.equal(await settledAfter(() => page.getByTestId('fill-holes').click()), 'done');
  assert.match(await page.getByTestId('holes-text').textContent(), /^filled 1 hole \(4 boundary edges, 2 patch triangles\)/);
  assert.equal(await page.getByTestId('fill-holes').isVisible(), false);
  const rows = await outputRows();
  assert.equal(rows.genus[1], 0);
  assert.equal(rows['Euler characteristic'][1], 2);
  assert.equal(rows['Euler characteristic'][0], 1, 'the input column keeps the open cube\'s own χ');
  assert.match(await page.getByTestId('stats').innerText(), /Topology preserved: yes \(of the input with its hole filled\)/);
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download').click()]);
  const obj = checkClosedTriangleObj(await readFile(await download.path(), 'utf8'));
  assert.deepEqual(obj.problems, []);
  assert.equal(obj.euler, 2);
});

test('a torus with two holes: "2 holes — fill them and remesh?", the output keeps genus 1', async () => {
  const loaded = await settledAfter(() => page.getByTestId('file-input').setInputFiles(file('holed_torus.obj', holedTorusObj())));
  assert.equal(loaded, 'loaded; 2 holes — fill them and remesh?');
  assert.equal(await settledAfter(() => page.getByTestId('fill-holes').click()), 'done');
  assert.match(await page.getByTestId('holes-text').textContent(), /^filled 2 holes \(8 boundary edges/);
  const rows = await outputRows();
  assert.equal(rows.genus[1], 1);
  assert.equal(rows['Euler characteristic'][1], 0);
  // Loading a closed model again hides the prompt.
  const closed = await settledAfter(() => page.getByTestId('example-genus2').click());
  assert.equal(closed, 'done');
  assert.equal(await page.getByTestId('holes-prompt').isVisible(), false);
  assert.deepEqual(pageErrors, []);
});
