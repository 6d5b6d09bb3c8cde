// End-to-end test of the input's features on the page (issue 14): a creased model (fandisk)
// shows its sharp edges as lines over the input view with their count, the feature-angle
// slider detects them again, and an open box shows its boundary loop in the boundary colour;
// the holes prompt offers "tick keep sharp edges" only while it is not ticked; a file's own
// feature edges (OBJ l lines) are kept by the remesh with the sharp ones.
import assert from 'node:assert/strict';
import { readFile, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { ROOT, buildPage, launch, serve, statusHelpers } from './harness.mjs';
import { boxWithLineObj, keepsTopLine, openCubeObj } from './meshes.mjs';

const RUN_TIMEOUT = 240_000;
let server, browser, page, built;
const pageErrors = [];

before(async () => {
  built = await buildPage();
  server = await serve(built);
  browser = await launch();
  page = await browser.context.newPage();
  page.on('pageerror', (error) => pageErrors.push(error.message));
  // A coarse λ keeps the runs short.
  await page.goto(`${server.url}?verify&lambda=0.1`);
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=status]').dataset.settled ?? 0) > 0,
    null, { timeout: RUN_TIMEOUT });
});

after(async () => {
  await browser?.close();
  await server?.close();
  if (built) await rm(built, { recursive: true, force: true });
});

const { settledAfter } = statusHelpers(() => page, RUN_TIMEOUT);
const summary = () => page.getByTestId('feature-summary').textContent();

/** Waits until the summary is of `angle` degrees; returns its text. */
async function summaryAt(angle) {
  await page.waitForFunction((a) => document.querySelector('[data-testid=feature-summary]').dataset.angle === a,
    String(angle), { timeout: RUN_TIMEOUT });
  return summary();
}

/** Pixels of the input view close to `rgb` (the feature line colours are drawn unlit). */
function pixelsNear(rgb) {
  return page.getByTestId('input-view').evaluate((canvas, [r, g, b]) => {
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0);
    const data = context.getImageData(0, 0, copy.width, copy.height).data;
    let count = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - r) + Math.abs(data[i + 1] - g) + Math.abs(data[i + 2] - b) < 60) count++;
    }
    return count;
  }, rgb);
}
const RED = [0xd6, 0x28, 0x28];
const BLUE = [0x15, 0x65, 0xc0];

test('fandisk: its sharp edges are counted and drawn; the slider detects them again', async () => {
  const fandisk = { name: 'fandisk.obj', mimeType: 'text/plain', buffer: await readFile(join(ROOT, 'tests/data/fandisk.obj')) };
  assert.equal(await settledAfter(() => page.getByTestId('file-input').setInputFiles(fandisk)), 'done');
  // The counts `remesh info tests/data/fandisk.obj` prints.
  assert.equal(await summaryAt(60), 'features at 60°: 700 sharp edges, 34 polylines, 24 corners');
  assert.ok(await pixelsNear(RED) > 500, 'red feature lines over the input');
  await page.getByTestId('feature-angle').fill('20');
  assert.match(await summaryAt(20), /^features at 20°: (\d+) sharp edges/);
  const at20 = Number((await summary()).match(/(\d+) sharp/)[1]);
  assert.ok(at20 > 700, `more sharp edges at 20° (${at20})`);
  await page.getByTestId('feature-angle').fill('179');
  assert.match(await summaryAt(179), /^features at 179°: 0 sharp edges, 0 polylines, 0 corners$/);
  await page.waitForTimeout(300); // the next frame
  assert.equal(await pixelsNear(RED), 0, 'no feature lines left');
  await page.getByTestId('feature-angle').fill('60');
  await summaryAt(60);
  // Hiding them is a view setting only.
  await page.getByTestId('show-features').uncheck();
  await page.waitForTimeout(300);
  assert.equal(await pixelsNear(RED), 0);
  await page.getByTestId('show-features').check();
  await page.waitForTimeout(300);
  assert.ok(await pixelsNear(RED) > 500);
});

test('keep sharp edges: fandisk remeshed with its creases protected; the stats say so; the choice is remembered', async () => {
  // fandisk is the model of the test before; the page runs with ?verify, so the protected
  // output is checked too (the rebuilt regular triangulation, its features kept).
  assert.equal(await page.getByTestId('keep-features').isChecked(), false, 'off by default');
  await page.getByTestId('keep-features').check();
  assert.equal(await settledAfter(() => page.getByTestId('remesh').click()), 'done');
  const kept = await page.getByTestId('features-kept').textContent();
  const m = kept.match(/^Features kept at 60°: 34 polylines, 24 corners \(([\d,]+) protecting balls\); smallest angle away from them ([\d.]+)°, at them ([\d.]+)°$/);
  assert.ok(m, kept);
  assert.ok(Number(m[1].replaceAll(',', '')) > 24, kept);
  // λ = 0.1 bounds the radius-edge ratio by 1.8 away from the features: angles of at least 16.1°.
  assert.ok(Number(m[2]) >= 16.1, kept);
  assert.match(await page.getByTestId('status').textContent(), /^done/);
  await page.reload();
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=status]').dataset.settled ?? 0) > 0,
    null, { timeout: RUN_TIMEOUT });
  assert.equal(await page.getByTestId('keep-features').isChecked(), true, 'remembered across a reload');
  await page.getByTestId('keep-features').uncheck();
  assert.deepEqual(pageErrors, []);
});

test('an open box: its rim is a boundary loop, drawn in the boundary colour', async () => {
  const box = { name: 'open_cube.obj', mimeType: 'text/plain', buffer: Buffer.from(openCubeObj()) };
  assert.equal(await settledAfter(() => page.getByTestId('file-input').setInputFiles(box)), 'loaded; 1 hole — fill it and remesh?');
  // The slider stays at 60°: the new model is detected at the page's angle.
  assert.equal(await summaryAt(60), 'features at 60°: 8 sharp edges, 1 boundary loop (4 edges), 12 polylines, 8 corners');
  await page.waitForTimeout(300);
  assert.ok(await pixelsNear(BLUE) > 50, 'blue boundary lines');
  // The prompt names the other way, keeping the boundary, only while it is not taken.
  const hint = page.locator('#holes-open-hint');
  assert.equal(await hint.isVisible(), true, 'the hint while keep sharp edges is off');
  await page.getByTestId('keep-features').check();
  assert.equal(await hint.isVisible(), false, 'no hint once keep sharp edges is ticked');
  await page.getByTestId('keep-features').uncheck();
  assert.equal(await hint.isVisible(), true, 'the hint again once unticked');
  assert.deepEqual(pageErrors, []);
});

test('an open box with sharp edges kept: remeshed open, its rim kept, no hole filled', async () => {
  await page.getByTestId('keep-features').check();
  const box = { name: 'open_cube_kept.obj', mimeType: 'text/plain', buffer: Buffer.from(openCubeObj()) };
  // Loaded and remeshed at once (no prompt to wait for); ?verify checks the open output too.
  assert.equal(await settledAfter(() => page.getByTestId('file-input').setInputFiles(box)), 'done');
  const stats = (await page.getByTestId('stats').innerText()).replace(/\s+/g, ' ');
  assert.match(stats, /Topology preserved: yes/, stats);
  assert.doesNotMatch(stats, /hole filled|holes filled|with its/, stats);
  assert.match(await page.getByTestId('features-kept').textContent(), /^Features kept at 60°: 12 polylines, 8 corners/);
  // The fill button still offers the other way; the hint to tick the box, ticked, is gone.
  assert.equal(await page.getByTestId('fill-holes').isVisible(), true);
  assert.equal(await page.locator('#holes-open-hint').isVisible(), false, 'no "tick keep sharp edges" hint');
  await page.getByTestId('keep-features').uncheck();
  assert.deepEqual(pageErrors, []);
});

test('a box with an l line across a flat face: kept sharp edges keep the line too', async () => {
  await page.getByTestId('keep-features').check();
  const box = { name: 'box_line.obj', mimeType: 'text/plain', buffer: Buffer.from(boxWithLineObj()) };
  // ?verify: the output is checked against the same edges (a mismatch shows an error).
  assert.equal(await settledAfter(() => page.getByTestId('file-input').setInputFiles(box)), 'done');
  assert.equal(await summaryAt(60), 'features at 60°: 48 sharp edges, 4 given edges, 15 polylines, 10 corners');
  assert.match(await page.getByTestId('features-kept').textContent(), /^Features kept at 60°: 15 polylines \(4 given edges\), 10 corners/);
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download').click()]);
  assert.ok(keepsTopLine(await readFile(await download.path(), 'utf8')), 'the l line is a chain of output edges');
  // Without keeping features the line is not kept (the plain run).
  await page.getByTestId('keep-features').uncheck();
  assert.equal(await settledAfter(() => page.getByTestId('remesh').click()), 'done');
  const [plain] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download').click()]);
  assert.equal(keepsTopLine(await readFile(await plain.path(), 'utf8')), false, 'kept without features');
  assert.deepEqual(pageErrors, []);
});
