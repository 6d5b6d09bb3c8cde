// End-to-end tests of the page (issue 7): a vite build of www/ served locally, driven in Debian's
// headless Chromium by playwright-core. The tests share one tab and run in order, as a person
// would use the page: default model, quad mesh by file input and by drop, λ changes, bad input,
// cancel, download. UI-only steps use a small quad torus and a coarse λ to stay fast.
import assert from 'node:assert/strict';
import { mkdir, readFile, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';
import { ROOT, buildPage, launch, serve } from './harness.mjs';
import { checkClosedTriangleObj, pinchedCubeObj, quadTorusObj } from './meshes.mjs';

// The default run (bunny, λ = 0.02) is the one long run; the UI steps use a coarse λ on a
// 300-quad torus (about 2 s) and FINER (about 3 s).
const RUN_TIMEOUT = 240_000;
const COARSE = '0.05';
const FINER = '0.035';
let server, browser, page, built;
const pageErrors = [];

before(async () => {
  built = await buildPage();
  server = await serve(built);
  browser = await launch();
  page = await browser.context.newPage();
  page.on('pageerror', (error) => pageErrors.push(error.message));
  await page.goto(`${server.url}?verify`);
});

after(async () => {
  await browser?.close();
  await server?.close();
  if (built) await rm(built, { recursive: true, force: true });
});

const status = () => page.getByTestId('status').textContent();

const settledCount = () => page.getByTestId('status').evaluate((s) => Number(s.dataset.settled ?? 0));

/** Runs `action`, then waits for the page's next settled status (done, error, …) and returns it. */
async function settledAfter(action) {
  const before = await settledCount();
  await action();
  await page.waitForFunction(
    (n) => Number(document.querySelector('[data-testid=status]').dataset.settled ?? 0) > n,
    before,
    { timeout: RUN_TIMEOUT },
  );
  return status();
}

/** Waits until the status has settled at least once (the page's first run) and returns it. */
async function settled() {
  await page.waitForFunction(() => Number(document.querySelector('[data-testid=status]').dataset.settled ?? 0) > 0,
    null, { timeout: RUN_TIMEOUT });
  return status();
}

/** The stats table as { rowName: [input, output] } (numbers without thousands separators) and its text. */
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

/** Whether a canvas shows a model: polls, since views redraw on the next animation frame. */
async function drawn(testid, share = 0.02) {
  for (let attempt = 0; attempt < 20; attempt++) {
    if ((await drawnShare(testid)) > share) return true;
    await page.waitForTimeout(100);
  }
  return false;
}

/** Share of a canvas' pixels that differ from its background (the top-left pixel). */
function drawnShare(testid) {
  return page.getByTestId(testid).evaluate((canvas) => {
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
    let differing = 0;
    for (let i = 0; i < data.length; i += 4) {
      const d = Math.abs(data[i] - data[0]) + Math.abs(data[i + 1] - data[1]) + Math.abs(data[i + 2] - data[2]);
      if (d > 24) differing++;
    }
    return differing / (data.length / 4);
  });
}

async function setLambda(value) {
  await page.getByTestId('lambda').fill(value);
}

async function remeshAt(value) {
  await setLambda(value);
  return settledAfter(() => page.getByTestId('remesh').click());
}

function torusFile(name = 'quad_torus_24x12.obj') {
  return { name, mimeType: 'text/plain', buffer: Buffer.from(quadTorusObj(24, 12)) };
}

/** The stats of a successful run of a closed genus-g input: counts agree and topology is kept. */
function assertPreserved(s, { vertices, faces, genus }) {
  assert.equal(s.rows.vertices[0], vertices, s.text);
  assert.equal(s.rows.faces[0], faces, s.text);
  assert.equal(s.rows.genus[0], genus, s.text);
  assert.equal(s.rows.genus[1], genus, s.text);
  assert.equal(s.rows.components[1], s.rows.components[0], s.text);
  assert.equal(s.rows['Euler characteristic'][1], 2 - 2 * genus, s.text);
  // A closed triangle mesh has F = 2V − 2χ.
  assert.equal(s.rows.faces[1], 2 * s.rows.vertices[1] - 2 * (2 - 2 * genus), s.text);
  assert.match(s.text, /Topology preserved: yes/);
  const distance = s.text.match(/Hausdorff estimate\): ([0-9.]+)% of the box diagonal/);
  assert.ok(distance && Number(distance[1]) > 0 && Number(distance[1]) < 20, s.text);
}

describe('the page', () => {
  test('opens with the built-in bunny remeshed at λ = 0.02, both views drawn', async () => {
    assert.equal(await settled(), 'done');
    // The tests open the page with ?verify: every output is checked by the package's invariant
    // checker, and a failed check would have settled as an error instead of 'done'.
    const verified = await page.locator('#output-caption').evaluate((c) => Number(c.dataset.verified ?? 0));
    assert.equal(verified, 1, 'the first output was verified');
    assert.equal(await page.getByTestId('lambda').inputValue(), '0.02');
    const s = await stats();
    assert.equal(s.rows.vertices[0], 1839, s.text);
    assert.ok(await drawn('input-view', 0.05), 'the input view shows the model');
    assert.match(s.text, /Topology preserved: yes/);
    assert.equal(s.rows.genus[1], 0, s.text);
    assert.ok(await drawn('output-view', 0.05), 'the output view shows the result');
  });

  test('loads a quad mesh through the file input and remeshes it', async () => {
    await setLambda(COARSE);
    const text = await settledAfter(() => page.getByTestId('file-input').setInputFiles(torusFile()));
    assert.equal(text, 'done');
    const s = await stats();
    assertPreserved(s, { vertices: 288, faces: 288, genus: 1 });
    assert.match(await page.locator('#input-caption').textContent(), /quad_torus_24x12\.obj/);
  });

  test('loads a quad mesh dropped onto the page', async () => {
    const text = await settledAfter(() => page.evaluate((obj) => {
      const transfer = new DataTransfer();
      transfer.items.add(new File([obj], 'dropped_torus.obj', { type: 'text/plain' }));
      document.body.dispatchEvent(new DragEvent('dragenter', { bubbles: true, dataTransfer: transfer }));
      document.body.dispatchEvent(new DragEvent('drop', { bubbles: true, cancelable: true, dataTransfer: transfer }));
    }, quadTorusObj(30, 10)));
    assert.equal(text, 'done');
    assertPreserved(await stats(), { vertices: 300, faces: 300, genus: 1 });
    assert.match(await page.locator('#input-caption').textContent(), /dropped_torus\.obj/);
    assert.equal(await page.locator('#drop-overlay').isVisible(), false);
  });

  test('a smaller λ typed with the keyboard gives a finer mesh', async () => {
    const coarse = (await stats()).rows.vertices[1];
    const field = page.getByRole('spinbutton', { name: 'λ value' });
    await field.focus();
    await field.fill(FINER);
    assert.equal(await settledAfter(() => field.press('Enter')), 'done');
    const s = await stats();
    assert.match(s.text, /Topology preserved: yes/);
    assert.ok(s.rows.vertices[1] > coarse, `λ = ${FINER} gives ${s.rows.vertices[1]} vertices, λ = ${COARSE} gave ${coarse}`);
    const slider = Number(await page.getByRole('slider', { name: 'λ (log scale)' }).inputValue());
    assert.equal(slider.toFixed(2), Math.log10(Number(FINER)).toFixed(2));
  });

  test('the density mode switch: target vertices, max distance, remembered, named in the stats', async () => {
    const mode = page.getByTestId('density-mode');
    await mode.selectOption('targetVertices');
    const target = page.getByRole('spinbutton', { name: 'target vertices' });
    await target.fill('1200');
    assert.equal(await settledAfter(() => target.press('Enter')), 'done');
    let s = await stats();
    assert.match(s.text, /Density set by target vertices: 1,200/);
    assert.match(s.text, /Topology preserved: yes/);
    assert.ok(Math.abs(s.rows.vertices[1] / 1200 - 1) <= 0.05, `${s.rows.vertices[1]} vertices for a target of 1200`);
    // A second tab of the same origin opens in the mode chosen here.
    const other = await browser.context.newPage();
    await other.goto(`${server.url}?verify`);
    assert.equal(await other.getByTestId('density-mode').inputValue(), 'targetVertices');
    assert.equal(await other.getByTestId('density-value').inputValue(), '1200');
    await other.close();
    await mode.selectOption('maxDistance');
    const distance = page.getByRole('spinbutton', { name: 'max distance (% of diagonal)' });
    await distance.fill('0.5');
    assert.equal(await settledAfter(() => distance.press('Enter')), 'done');
    s = await stats();
    assert.match(s.text, /Density set by max distance/);
    const h = Number(s.text.match(/Hausdorff estimate\): ([0-9.]+)%/)[1]);
    assert.ok(h <= 0.5 * 1.5, `Hausdorff estimate ${h}% for a bound of 0.5%`);
    await mode.selectOption('lambda');
    assert.equal(await page.getByTestId('density-value').isVisible(), false);
  });

  test('controls are labelled', async () => {
    for (const name of ['Remesh', 'Cancel', 'Download OBJ', 'Fit view']) {
      assert.equal(await page.getByRole('button', { name }).count(), 1, name);
    }
    for (const name of ['λ value', 'max vertices']) assert.equal(await page.getByRole('spinbutton', { name }).count(), 1);
    for (const name of ['wireframe', 'colour by smallest angle']) assert.equal(await page.getByRole('checkbox', { name }).count(), 1);
    assert.equal(await page.getByRole('slider', { name: 'λ (log scale)' }).count(), 1);
  });

  test('every control is reachable with the Tab key', async () => {
    await page.locator('body').focus();
    const reached = new Set();
    for (let i = 0; i < 30; i++) {
      await page.keyboard.press('Tab');
      reached.add(await page.evaluate(() => document.activeElement?.dataset.testid ?? document.activeElement?.id));
    }
    for (const id of ['file-input', 'example-bunny', 'lambda-slider', 'lambda', 'density-mode', 'max-vertices', 'remesh', 'wireframe',
      'angle-colours', 'fit', 'download', 'input-view', 'output-view']) {
      assert.ok(reached.has(id), `${id} is not reached by Tab (reached: ${[...reached].join(', ')})`);
    }
  });

  test('a narrow window stacks the two views', async () => {
    await page.setViewportSize({ width: 700, height: 900 });
    await page.waitForTimeout(200);
    const input = await page.getByTestId('input-view').boundingBox();
    const output = await page.getByTestId('output-view').boundingBox();
    assert.ok(output.y >= input.y + input.height - 1, `input ${JSON.stringify(input)}, output ${JSON.stringify(output)}`);
    assert.ok(await drawn('output-view'), 'the output view redraws at its new size');
    await page.setViewportSize({ width: 1280, height: 860 });
  });

  // (An open mesh whose holes can be filled is offered a fill instead: tests/e2e/holes.test.mjs.)
  test('an open mesh whose holes cannot be filled gives a clear error and the previous result stays', async () => {
    assert.equal(await remeshAt(COARSE), 'done');
    const before = await stats();
    const cube = { name: 'open_cube.obj', mimeType: 'text/plain', buffer: Buffer.from(pinchedCubeObj()) };
    const text = await settledAfter(() => page.getByTestId('file-input').setInputFiles(cube));
    assert.match(text, /^error: .*open_cube\.obj.*non-manifold vertex/i);
    assert.match(await page.getByRole('alert').textContent(), /non-manifold vertex/i);
    assert.deepEqual((await stats()).rows, before.rows);
    assert.match(await page.locator('#input-caption').textContent(), /dropped_torus\.obj/);
    assert.ok(await drawn('output-view'));
  });

  test('a malformed OBJ names its line and keeps the previous result', async () => {
    const before = await stats();
    const bad = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 oops\nf 1 2 3\n';
    const file = { name: 'broken.obj', mimeType: 'text/plain', buffer: Buffer.from(bad) };
    assert.match(await settledAfter(() => page.getByTestId('file-input').setInputFiles(file)), /^error: broken\.obj: .*line 4/i);
    assert.deepEqual((await stats()).rows, before.rows);
  });

  test('crossing faces are refused naming the pair and the previous result stays', async () => {
    const before = await stats();
    const tetra = (o) => [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
      .map(([x, y, z]) => `v ${x + o} ${y + o} ${z + o}\n`).join('');
    const faces = (k) => [[1, 3, 2], [1, 2, 4], [1, 4, 3], [2, 3, 4]]
      .map((f) => `f ${f.map((i) => i + k).join(' ')}\n`).join('');
    const text = tetra(0) + faces(0) + tetra(0.2) + faces(4);
    const file = { name: 'crossing.obj', mimeType: 'text/plain', buffer: Buffer.from(text) };
    const status = await settledAfter(() => page.getByTestId('file-input').setInputFiles(file));
    assert.match(status, /^error: crossing\.obj: .*intersects itself.*line \d+.*line \d+/i);
    assert.deepEqual((await stats()).rows, before.rows);
  });

  test('a part thinner than the size floor is refused with the page\'s hint and the previous result stays', async () => {
    await settled();
    const before = await stats();
    // A unit cube beside a plate 1e-5 thick (below the default size floor of 1e-4 of the diagonal).
    const box = (x0, x1, z1) => [0, 1].flatMap((i) => [0, 1].flatMap((j) => [0, 1]
      .map((k) => `v ${i ? x1 : x0} ${j} ${k ? z1 : 0}\n`))).join('');
    const quads = (o) => [[1, 3, 7, 5], [2, 6, 8, 4], [1, 5, 6, 2], [3, 4, 8, 7], [1, 2, 4, 3], [5, 7, 8, 6]]
      .map((f) => `f ${f.map((i) => i + o).join(' ')}\n`).join('');
    const text = box(0, 1, 1) + quads(0) + box(2, 3, 1e-5) + quads(8);
    const file = { name: 'thin_plate.obj', mimeType: 'text/plain', buffer: Buffer.from(text) };
    const status = await settledAfter(() => page.getByTestId('file-input').setInputFiles(file));
    assert.match(status, /^error: thin_plate\.obj: component 2, .*too thin for the size floor/);
    assert.match(status, /the page remeshes at the default size floor/);
    assert.deepEqual((await stats()).rows, before.rows);
    assert.doesNotMatch(await page.locator('#input-caption').textContent(), /thin_plate\.obj/);
  });

  test('max vertices beyond what wasm32 memory holds is refused with the estimate', async () => {
    const before = await stats();
    await page.getByTestId('max-vertices').fill('5000000');
    const status = await remeshAt(COARSE);
    assert.match(status, /^error: .*maxVertices 5000000 would need about 8\.0 GB/);
    assert.deepEqual((await stats()).rows, before.rows);
    await page.getByTestId('max-vertices').fill('200000');
  });

  test('an invalid λ is refused with a message', async () => {
    const before = await stats();
    assert.match(await remeshAt('-1'), /^error: .*(λ|lambda)/i);
    assert.deepEqual((await stats()).rows, before.rows);
  });

  test('a long run can be cancelled and the previous result stays', async () => {
    assert.equal(await remeshAt(COARSE), 'done');
    const before = await stats();
    // 2,500,000: just under what wasm32's 4 GiB holds (more is refused as InvalidMaxVertices).
    await page.getByTestId('max-vertices').fill('2500000');
    await setLambda('0.001');
    await page.getByTestId('remesh').click();
    await page.waitForFunction(() => /vertices/.test(document.querySelector('[data-testid=status]').textContent), null, {
      timeout: 30_000,
    });
    assert.equal(await page.getByTestId('cancel').isEnabled(), true);
    assert.match(await settledAfter(() => page.getByTestId('cancel').click()), /^cancelled/);
    assert.deepEqual((await stats()).rows, before.rows);
    assert.equal(await page.getByTestId('download').isEnabled(), true);
    // The restarted worker takes the next job.
    await page.getByTestId('max-vertices').fill('200000');
    assert.equal(await remeshAt(COARSE), 'done');
    assert.deepEqual((await stats()).rows, before.rows, 'the same λ gives the same mesh again');
  });

  test('downloads the output as an OBJ named after the input', async () => {
    const s = await stats();
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download').click()]);
    assert.equal(download.suggestedFilename(), 'dropped_torus-remeshed.obj');
    const obj = checkClosedTriangleObj(await readFile(await download.path(), 'utf8'));
    assert.deepEqual(obj.problems.slice(0, 5), []);
    assert.equal(obj.vertices, s.rows.vertices[1]);
    assert.equal(obj.faces, s.rows.faces[1]);
    assert.equal(obj.euler, s.rows['Euler characteristic'][1]);
  });

  test('orbiting the input view moves the output view too; the wireframe toggles', async () => {
    const snapshot = (testid) => page.getByTestId(testid).evaluate((canvas) => canvas.toDataURL());
    const before = await snapshot('output-view');
    const box = await page.getByTestId('input-view').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 150, box.y + box.height / 2 + 40, { steps: 10 });
    await page.mouse.up();
    await page.waitForTimeout(200);
    const orbited = await snapshot('output-view');
    assert.notEqual(orbited, before, 'the output view follows the input view');
    await page.getByRole('checkbox', { name: 'wireframe' }).uncheck();
    await page.waitForTimeout(200);
    assert.notEqual(await snapshot('output-view'), orbited, 'the wireframe is gone');
    await page.getByRole('checkbox', { name: 'wireframe' }).check();
    await page.getByRole('button', { name: 'Fit view' }).click();
  });

  test('colour mode shows the legend; a screenshot is saved', async () => {
    await page.getByRole('checkbox', { name: 'colour by smallest angle' }).check();
    assert.equal(await page.locator('#legend').isVisible(), true);
    assert.ok(await drawn('output-view'));
    await page.getByRole('checkbox', { name: 'colour by smallest angle' }).uncheck();
    const dir = join(ROOT, 'test-results');
    await mkdir(dir, { recursive: true });
    await page.screenshot({ path: join(dir, 'page.png'), fullPage: true });
    assert.deepEqual(pageErrors, []);
  });

  test('a model with more vertices than the page takes is refused', async () => {
    // The default model (bunny, 1,839 vertices) over a lowered limit; then a small one is fine.
    await page.goto(`${server.url}?verify&maxInputVertices=1000&lambda=${COARSE}`);
    assert.match(await settled(), /^error: bunny\.obj: too many vertices: 1,839 \(the page takes at most 1,000\)/);
    assert.equal(await page.locator('#input-caption').textContent(), 'Input');
    const text = await settledAfter(() => page.getByTestId('file-input').setInputFiles(torusFile()));
    assert.equal(text, 'done');
    assert.equal((await stats()).rows.vertices[0], 288);
  });
});
