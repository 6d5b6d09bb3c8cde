// End-to-end tests of the page with every file format (issue 13): one fixture of each format
// of tests/data/formats/ loaded through the file input and remeshed, a truncated STL refused
// with its code and byte offset (the previous model stays), a GLB dropped onto the page, and
// the output downloaded as STL and PLY (checked here by parsing the bytes).
import assert from 'node:assert/strict';
import { readFile, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';
import { ROOT, buildPage, launch, serve, statusHelpers } from './harness.mjs';

const RUN_TIMEOUT = 240_000;
const FIXTURES = join(ROOT, 'tests', 'data', 'formats');
let server, browser, page, built;
const pageErrors = [];

before(async () => {
  built = await buildPage();
  server = await serve(built);
  browser = await launch();
  page = await browser.context.newPage();
  page.on('pageerror', (error) => pageErrors.push(error.message));
  // A small example at a coarse λ, so the page's first run is short.
  await page.goto(`${server.url}?verify&example=genus2&lambda=0.05`);
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=status]').dataset.settled ?? 0) > 0,
    null, { timeout: RUN_TIMEOUT });
});

after(async () => {
  await browser?.close();
  await server?.close();
  if (built) await rm(built, { recursive: true, force: true });
});

const { settledAfter } = statusHelpers(() => page, RUN_TIMEOUT);

/** The stats table rows as { name: [input, output] } and the panel text. */
async function stats() {
  return page.getByTestId('stats').evaluate((panel) => {
    const rows = {};
    for (const tr of panel.querySelectorAll('tbody tr')) {
      const [name, ...cells] = [...tr.children].map((c) => c.textContent.trim());
      rows[name] = cells.map((c) => (/^-?[\d,]+(\.\d+)?$/.test(c) ? Number(c.replaceAll(',', '')) : c));
    }
    return { rows, text: panel.innerText };
  });
}

async function fixture(name) {
  return { name, mimeType: 'application/octet-stream', buffer: await readFile(join(FIXTURES, name)) };
}

const caption = () => page.locator('#input-caption').textContent();

describe('the page reads every format', () => {
  for (const name of ['torus_binary.stl', 'torus_ascii.stl', 'torus_ascii.ply', 'torus_le.ply', 'torus_be.ply',
    'torus.off', 'torus_colour.off', 'torus_nodes.gltf', 'torus_mirrored.glb', 'torus.obj']) {
    test(`loads and remeshes ${name}`, async () => {
      const file = await fixture(name);
      assert.equal(await settledAfter(() => page.getByTestId('file-input').setInputFiles(file)), 'done');
      const s = await stats();
      assert.equal(s.rows.vertices[0], 60, s.text);
      assert.equal(s.rows.genus[0], 1, s.text);
      assert.equal(s.rows.genus[1], 1, s.text);
      assert.match(s.text, /Topology preserved: yes/);
      assert.match(await caption(), new RegExp(name.replace('.', '\\.')));
    });
  }

  test('a truncated STL is refused with its code and byte offset; the previous model stays', async () => {
    const before = await stats();
    const file = await fixture('broken_truncated.stl');
    const text = await settledAfter(() => page.getByTestId('file-input').setInputFiles(file));
    assert.match(text, /^error: broken_truncated\.stl: STL: byte 584: .*\[StlTruncated\]$/);
    assert.match(await page.getByRole('alert').textContent(), /ends after 10 of the 12 triangles/);
    assert.doesNotMatch(text, /broken_truncated\.stl: broken_truncated\.stl/, 'the name once');
    assert.deepEqual((await stats()).rows, before.rows);
    assert.match(await caption(), /torus\.obj/);
  });

  test('a GLB dropped onto the page is read', async () => {
    const bytes = [...(await readFile(join(FIXTURES, 'torus_mirrored.glb')))];
    const text = await settledAfter(() => page.evaluate((data) => {
      const transfer = new DataTransfer();
      transfer.items.add(new File([new Uint8Array(data)], 'dropped.glb', { type: 'model/gltf-binary' }));
      document.body.dispatchEvent(new DragEvent('dragenter', { bubbles: true, dataTransfer: transfer }));
      document.body.dispatchEvent(new DragEvent('drop', { bubbles: true, cancelable: true, dataTransfer: transfer }));
    }, bytes));
    assert.equal(text, 'done');
    assert.match(await caption(), /dropped\.glb/);
  });

  test('the output downloads as binary STL and binary PLY', async () => {
    const s = await stats();
    const [vertices, faces] = [s.rows.vertices[1], s.rows.faces[1]];
    const select = page.getByTestId('download-format');
    assert.deepEqual(await select.locator('option').allTextContents(), ['OBJ', 'STL', 'PLY']);
    await select.selectOption('stl');
    assert.equal(await page.getByTestId('download').textContent(), 'Download STL');
    let [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download').click()]);
    assert.equal(download.suggestedFilename(), 'dropped-remeshed.stl');
    const stl = await readFile(await download.path());
    assert.equal(stl.readUInt32LE(80), faces);
    assert.equal(stl.length, 84 + 50 * faces);
    await select.selectOption('ply');
    [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download').click()]);
    assert.equal(download.suggestedFilename(), 'dropped-remeshed.ply');
    const ply = await readFile(await download.path());
    const header = ply.subarray(0, ply.indexOf('end_header\n') + 11).toString('latin1');
    assert.match(header, /^ply\nformat binary_little_endian 1\.0\n/);
    assert.match(header, new RegExp(`element vertex ${vertices}\n`));
    assert.match(header, new RegExp(`element face ${faces}\n`));
    // Doubles for the positions, then a count byte and three uint32 per triangle.
    assert.equal(ply.length, header.length + 24 * vertices + 13 * faces);
    await select.selectOption('obj');
    assert.equal(await page.getByTestId('download').textContent(), 'Download OBJ');
  });

  test('no uncaught page errors', () => {
    assert.deepEqual(pageErrors, []);
  });
});
