// The page: loads a model (example, file picker or drop), shows it, remeshes it in a worker,
// shows the result beside it with stats, and lets the user download it. State lives here; the
// views, the worker protocol, the figures and the panel are in their own modules.
import { RemeshClient } from './client.js';
import { featureSummary } from './features.js';
import { drawHistogram } from './histogram.js';
import { humanize, statsHtml } from './stats.js';
import { Viewer } from './viewer.js';

const EXAMPLES = [
  { id: 'bunny', name: 'bunny.obj', label: 'Bunny (scanned)', url: new URL('../models/bunny.obj', import.meta.url) },
  {
    id: 'spot', name: 'spot_quadrangulated.obj', label: 'Spot (quads)',
    url: new URL('../models/spot_quadrangulated.obj', import.meta.url),
  },
  { id: 'genus2', name: 'genus2.obj', label: 'Genus 2', url: new URL('../models/genus2.obj', import.meta.url) },
];
const PHASES = ['manifold', 'topology', 'geometry'];
// Error codes of the input itself: after such a failure the page goes back to the previous model.
const INPUT_ERRORS = new Set(['Empty', 'NonFiniteCoordinate', 'IndexOutOfRange', 'TooFewVertices', 'ZeroAreaFace',
  'NonManifoldEdge', 'NonManifoldVertex', 'BoundaryEdges', 'NonOrientable', 'TooManyVertices', 'InvalidMesh',
  'CoordinateRange', 'AllFacesCollapsed', 'DegenerateComponent', 'SelfIntersection', 'TooManyOverlaps',
  'HoleNotSimple', 'HoleTooLarge', 'HoleNoPatch', 'HoleEnclosesNothing', 'ThinComponent']);

// What the page adds to an error's message where its advice names an option the page lacks.
const PAGE_HINTS = {
  ThinComponent: 'the page remeshes at the default size floor (1e-4 of the diagonal); a thinner '
    + 'part needs the CLI (--size-floor) or the package (sizeFloor)',
};

// A browser tab holds a few million vertices comfortably; beyond that the page says so instead
// of stalling (`?maxInputVertices=N` lowers the limit, e.g. for tests).
const requested = new URLSearchParams(location.search);
const MAX_INPUT_VERTICES = Number(requested.get('maxInputVertices')) || 2_000_000;
// `?verify` checks every output with the package's invariant checker (`verify: true`: the
// restricted Delaunay triangulation rebuilt from scratch, topology, bounds, the report's honesty)
// and turns a failed check into an error; the page tests run this way. Each passed check bumps
// `data-verified` on the output caption.
const VERIFY = requested.has('verify');

const $ = (id) => document.getElementById(id);
const ui = {
  status: $('status'), progress: $('progress'), error: $('error'), stats: $('stats'),
  lambda: $('lambda'), slider: $('lambda-slider'), maxVertices: $('max-vertices'),
  remesh: $('remesh'), cancel: $('cancel'), download: $('download'), fit: $('fit'),
  downloadFormat: $('download-format'),
  wireframe: $('wireframe'), angleColours: $('angle-colours'), legend: $('legend'),
  fileInput: $('file-input'), overlay: $('drop-overlay'), histogram: $('histogram'),
  inputCaption: $('input-caption'), outputCaption: $('output-caption'),
  holesPrompt: $('holes-prompt'), holesText: $('holes-text'), fillHoles: $('fill-holes'), holesOpenHint: $('holes-open-hint'),
  densityMode: $('density-mode'), densityValue: $('density-value'), densityUnit: $('density-unit'),
  keepFeatures: $('keep-features'), showFeatures: $('show-features'), featureAngle: $('feature-angle'), featureAngleValue: $('feature-angle-value'),
  featureSummary: $('feature-summary'),
};
const viewer = new Viewer($('input-view'), $('output-view'));
const client = new RemeshClient();
const state = { input: null, output: null, previous: null, serial: 0, featuresPending: false };

// Status texts that end a step: "done", "error: …", "loaded; …" (no remesher), "cancelled…".
// Each ending bumps data-settled, so a test can wait for the next one, not the previous.
const SETTLED = /^(done|error: |loaded; |cancelled)/;
function setStatus(text) {
  ui.status.textContent = text;
  if (SETTLED.test(text)) ui.status.dataset.settled = String(Number(ui.status.dataset.settled ?? 0) + 1);
}

function showError(message) {
  setStatus(`error: ${message}`);
  ui.error.textContent = message;
  ui.error.hidden = false;
}

function clearError() {
  ui.error.hidden = true;
  ui.error.textContent = '';
}

function setRunning(running) {
  ui.remesh.disabled = running || !state.input?.canRemesh;
  ui.cancel.disabled = !running;
  ui.download.disabled = running || !state.output;
  if (!running) ui.progress.value = 0;
  if (!running) setTimeout(afterJob, 0);
}

function refreshPanel() {
  ui.stats.innerHTML = statsHtml(state.input, state.output);
  drawHistogram(ui.histogram, state.input?.description.histogram, state.output?.description.histogram);
  ui.inputCaption.textContent = state.input ? `Input — ${state.input.name}` : 'Input';
  ui.outputCaption.textContent = state.output
    ? `Output — λ = ${state.output.lambda}${state.output.densityLabel ?? ''}` : 'Output (none yet)';
}

function showInput(input) {
  state.input = input;
  viewer.setMesh(0, { positions: input.vertices, faces: input.faces, minAngles: input.description.minAngles });
  showFeatures(input);
  viewer.fit();
  refreshPanel();
}

/** The input's features over its view and in the summary (data-angle: the angle they are of). */
function showFeatures(input) {
  viewer.setFeatures(input.vertices, input.features ?? null);
  ui.featureSummary.textContent = featureSummary(input.features);
  ui.featureSummary.dataset.angle = input.features ? String(input.features.featureAngle) : '';
}

/** Detects the input's features again at the slider's angle (after a running job, if one runs). */
async function refreshFeatures() {
  const input = state.input;
  if (!input?.features) return;
  const angle = Number(ui.featureAngle.value);
  if (input.features.featureAngle === angle) return;
  if (client.busy) {
    state.featuresPending = true;
    return;
  }
  state.featuresPending = false;
  try {
    const { features } = await client.features(input.vertices, input.faces, angle, input.featureEdges);
    if (state.input !== input) return;
    input.features = features;
    showFeatures(input);
  } catch (error) {
    if (error.code === 'Busy' || error.code === 'Cancelled') state.featuresPending = true;
    else showError(`features: ${error.message}`);
  }
  // The slider may have moved on meanwhile.
  if (state.input === input && input.features.featureAngle !== Number(ui.featureAngle.value)) refreshFeatures();
}

/** A features request that waited for a run goes now. */
function afterJob() {
  if (state.featuresPending) refreshFeatures();
}

function showOutput(output) {
  state.output = output;
  if (output) {
    viewer.setMesh(1, { positions: output.vertices, faces: output.faces, minAngles: output.description.minAngles });
  } else {
    viewer.clearMesh(1);
  }
  refreshPanel();
}

/** Loads mesh file bytes (any format the package reads); on success shows the model and remeshes it, on failure keeps what was shown. */
async function loadModel(name, bytes) {
  client.cancel();
  clearError();
  setStatus(`loading ${name}`);
  setRunning(true);
  let loaded;
  try {
    loaded = await client.load(name, bytes, MAX_INPUT_VERTICES, Number(ui.featureAngle.value));
  } catch (error) {
    setRunning(false);
    // Read errors already start with the file name.
    const message = error.message.startsWith(`${name}: `) ? error.message : `${name}: ${error.message}`;
    if (error.code !== 'Cancelled') showError(message);
    return;
  }
  state.previous = { input: state.input, output: state.output };
  showInput({ name, serial: ++state.serial, ...loaded });
  showHolesPrompt(loaded.holes ?? 0);
  if (loaded.canRemesh && loaded.holes > 0 && !ui.keepFeatures.checked) {
    // An open mesh: the remesher needs it closed; one click fills the holes and remeshes. The
    // previous output would only mislead beside it (and share its camera), so it goes; a failed
    // fill brings it back (state.previous).
    showOutput(null);
    setRunning(false);
    setStatus(`loaded; ${ui.holesText.textContent}`);
  } else if (loaded.canRemesh) {
    await runRemesh();
  } else {
    setRunning(false);
    setStatus('loaded; this build of the package has no remesh function yet');
  }
}

/** "N holes — fill them and remesh?" for an open input (hidden for a closed one). */
function showHolesPrompt(holes) {
  ui.holesPrompt.hidden = holes === 0;
  ui.fillHoles.hidden = false;
  showHolesOpenHint();
  ui.holesText.textContent = holes === 1 ? '1 hole — fill it and remesh?' : `${holes} holes — fill them and remesh?`;
}

/** The prompt's "or tick keep sharp edges" hint: only while the box is not ticked (ticked, an
 * open mesh is remeshed open already), and not after a fill (the fill button is gone then). */
function showHolesOpenHint() {
  ui.holesOpenHint.hidden = ui.keepFeatures.checked || ui.fillHoles.hidden;
}

/** After a run that filled holes: what was filled, in the prompt's place. */
function showHolesFilled(report) {
  const filled = report?.holesFilled ?? [];
  if (filled.length === 0) return;
  const edges = filled.reduce((sum, h) => sum + h.boundaryEdges, 0);
  const added = filled.reduce((sum, h) => sum + h.addedTriangles, 0);
  ui.holesText.textContent = `filled ${filled.length} hole${filled.length === 1 ? '' : 's'} `
    + `(${edges} boundary edges, ${added.toLocaleString('en')} patch triangles) before remeshing`;
  ui.fillHoles.hidden = true;
  ui.holesOpenHint.hidden = true;
  ui.holesPrompt.hidden = false;
}

/** Remeshes the input. An open input is filled first (`fillHoles`) when `fill` is asked for
 * (the prompt's button) or when sharp edges are not kept; with them kept it is remeshed open,
 * its boundary loops protected like any other feature. */
async function runRemesh({ fill = false } = {}) {
  if (!state.input?.canRemesh) return;
  client.cancel();
  clearError();
  const input = state.input;
  const lambda = Number(ui.lambda.value);
  const maxVertices = Number(ui.maxVertices.value);
  const density = { ...densityOptions(), ...featureOptions(input) };
  setRunning(true);
  setStatus(`remeshing ${input.name} at λ = ${lambda}${densityText(density)}`);
  const started = performance.now();
  const onProgress = ({ phase, vertices, inserted }) => {
    const step = Math.max(0, PHASES.indexOf(String(phase).toLowerCase()));
    const seconds = ((performance.now() - started) / 1000).toFixed(1);
    ui.progress.value = step + 0.5; // within phase step + 1 of 3
    setStatus(`${humanize(phase)} phase (${step + 1}/3) · ${vertices.toLocaleString('en')} vertices · `
      + `${inserted.toLocaleString('en')} inserted · ${seconds} s`);
  };
  try {
    const fillHoles = (input.holes ?? 0) > 0 && (fill === true || !ui.keepFeatures.checked);
    const result = await client.remesh(input.vertices, input.faces, lambda, maxVertices, onProgress, density, fillHoles, VERIFY);
    if (VERIFY) checkVerification(result.verification);
    state.previous = null;
    showOutput({ ...result, lambda, densityLabel: densityText(density), inputName: input.name, inputSerial: input.serial });
    showHolesFilled(result.report);
    setRunning(false);
    setStatus('done');
  } catch (error) {
    if (error.code === 'Unavailable') input.canRemesh = false;
    setRunning(false);
    if (error.code === 'Cancelled') return;
    if (error.code === 'Unavailable') {
      setStatus('loaded; this build of the package has no remesh function yet');
      return;
    }
    if (INPUT_ERRORS.has(error.code) && state.previous) restorePrevious();
    const hint = PAGE_HINTS[error.code];
    showError(`${input.name}: ${error.message}${hint ? ` (${hint})` : ''}`);
  }
}

/** Throws (code 'VerifyFailed') unless the output passed the package's invariant checker. */
function checkVerification(verification) {
  if (verification?.ok !== true) {
    const message = `the output failed verification: ${verification?.message ?? 'no verdict'}`;
    throw Object.assign(new Error(message), { code: 'VerifyFailed' });
  }
  ui.outputCaption.dataset.verified = String(Number(ui.outputCaption.dataset.verified ?? 0) + 1);
}

/** After a new model failed its first run for a reason of its own, show the one before again. */
function restorePrevious() {
  const { input, output } = state.previous;
  state.previous = null;
  showHolesPrompt(0);
  if (input) showInput(input);
  else viewer.clearMesh(0);
  showOutput(output);
}

function cancelRun() {
  if (!client.busy) return;
  client.cancel();
  if (state.previous) restorePrevious();
  setRunning(false);
  setStatus(state.output ? 'cancelled; showing the previous result' : 'cancelled');
}

// Download formats: OBJ is written with the result; STL and PLY (binary) on demand by the worker.
const DOWNLOAD_TYPES = { obj: 'text/plain', stl: 'model/stl', ply: 'application/octet-stream' };

async function download() {
  const output = state.output;
  if (!output) return;
  const format = ui.downloadFormat?.value ?? 'obj';
  let data = output.obj;
  if (format !== 'obj') {
    try {
      ({ bytes: data } = await client.write(output.vertices64 ?? output.vertices, output.faces, format));
    } catch (error) {
      showError(`download as ${format.toUpperCase()}: ${error.message}`);
      return;
    }
  }
  const base = output.inputName.replace(/\.(obj|stl|ply|off|gltf|glb)$/i, '') || 'mesh';
  const link = document.createElement('a');
  link.href = URL.createObjectURL(new Blob([data], { type: DOWNLOAD_TYPES[format] }));
  link.download = `${base}-remeshed.${format}`;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
}

async function loadFile(file) {
  await loadModel(file.name, await file.arrayBuffer());
}

async function loadExample(example) {
  clearError();
  setStatus(`fetching ${example.label}`);
  try {
    const response = await fetch(example.url);
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    await loadModel(example.name, await response.arrayBuffer());
  } catch (error) {
    showError(`could not fetch ${example.label}: ${error.message}`);
  }
}

// The density mode: λ alone, a target vertex count, or a distance bound (% of the diagonal).
// The choice and its value are remembered in localStorage.
const DENSITY_KEY = 'delaunay-remesh.density';
const DENSITY_DEFAULTS = { targetVertices: 5000, maxDistance: 0.2 };
const DENSITY_LABELS = { targetVertices: 'target vertices', maxDistance: 'max distance (% of diagonal)' };
const densityValues = { ...DENSITY_DEFAULTS };

function densityOptions() {
  const mode = ui.densityMode.value;
  const value = Number(ui.densityValue.value);
  if (mode === 'targetVertices') return { targetVertices: Math.round(value) };
  if (mode === 'maxDistance') return { maxDistanceRelative: value / 100 };
  return {};
}

function densityText(density) {
  const kept = density.features === 'auto' ? `, keeping sharp edges at ${density.featureAngle}°` : '';
  if (density.targetVertices !== undefined) return `, target ${density.targetVertices.toLocaleString('en')} vertices${kept}`;
  if (density.maxDistanceRelative !== undefined) return `, max distance ${Number((100 * density.maxDistanceRelative).toPrecision(6))}% of the diagonal${kept}`;
  return kept;
}

// "Keep sharp edges": feature protection (the package's `features: 'auto'`) at the slider's
// feature angle, the angle the drawn features are of. The choice is remembered in localStorage.
const FEATURES_KEY = 'delaunay-remesh.keepFeatures';

function featureOptions(input) {
  if (!ui.keepFeatures.checked) return {};
  // The file's own feature edges (OBJ l lines) are kept too, with their lines for messages.
  const given = input?.featureEdges?.length
    ? { featureEdges: input.featureEdges, ...(input.featureEdgeLines ? { featureEdgeLines: input.featureEdgeLines } : {}) }
    : {};
  return { features: 'auto', featureAngle: Number(ui.featureAngle.value), ...given };
}

function saveKeepFeatures() {
  try {
    localStorage.setItem(FEATURES_KEY, ui.keepFeatures.checked ? '1' : '0');
  } catch {
    // Storage may be unavailable (private mode); the choice then lasts for this visit.
  }
}

function restoreKeepFeatures() {
  try {
    ui.keepFeatures.checked = localStorage.getItem(FEATURES_KEY) === '1';
  } catch {
    // Keep the default (off).
  }
}

function showDensityMode() {
  const mode = ui.densityMode.value;
  ui.densityValue.hidden = mode === 'lambda';
  ui.densityUnit.hidden = mode !== 'maxDistance';
  if (mode !== 'lambda') {
    ui.densityValue.value = densityValues[mode];
    ui.densityValue.setAttribute('aria-label', DENSITY_LABELS[mode]);
    ui.densityValue.step = mode === 'targetVertices' ? '1000' : 'any';
  }
}

function saveDensity() {
  const mode = ui.densityMode.value;
  if (mode !== 'lambda' && Number(ui.densityValue.value) > 0) densityValues[mode] = Number(ui.densityValue.value);
  try {
    localStorage.setItem(DENSITY_KEY, JSON.stringify({ mode, values: densityValues }));
  } catch {
    // Storage may be unavailable (private mode); the choice then lasts for this visit.
  }
}

function restoreDensity() {
  try {
    const saved = JSON.parse(localStorage.getItem(DENSITY_KEY) ?? 'null');
    if (saved && [...ui.densityMode.options].some((o) => o.value === saved.mode)) {
      ui.densityMode.value = saved.mode;
      for (const key of Object.keys(DENSITY_DEFAULTS)) {
        if (Number(saved.values?.[key]) > 0) densityValues[key] = Number(saved.values[key]);
      }
    }
  } catch {
    // A damaged entry: keep the defaults.
  }
  showDensityMode();
}

// λ: the slider works on log10 λ, the number field on λ itself; each follows the other.
function syncLambdaFromSlider() {
  ui.lambda.value = Number((10 ** Number(ui.slider.value)).toPrecision(2));
}
function syncSliderFromLambda() {
  const lambda = Number(ui.lambda.value);
  if (lambda > 0) ui.slider.value = Math.log10(lambda);
}

function wireControls() {
  ui.slider.addEventListener('input', syncLambdaFromSlider);
  ui.lambda.addEventListener('input', syncSliderFromLambda);
  ui.densityMode.addEventListener('change', () => {
    showDensityMode();
    saveDensity();
  });
  ui.densityValue.addEventListener('change', saveDensity);
  ui.keepFeatures.addEventListener('change', saveKeepFeatures);
  ui.keepFeatures.addEventListener('change', showHolesOpenHint);
  for (const field of [ui.lambda, ui.maxVertices, ui.densityValue]) {
    field.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') runRemesh();
    });
  }
  ui.remesh.addEventListener('click', () => runRemesh());
  ui.fillHoles.addEventListener('click', () => runRemesh({ fill: true }));
  ui.cancel.addEventListener('click', cancelRun);
  ui.download.addEventListener('click', download);
  ui.downloadFormat?.addEventListener('change', () => {
    ui.download.textContent = `Download ${ui.downloadFormat.value.toUpperCase()}`;
  });
  ui.fit.addEventListener('click', () => viewer.fit());
  ui.showFeatures.addEventListener('change', () => viewer.setFeaturesVisible(ui.showFeatures.checked));
  let featureTimer = 0;
  ui.featureAngle.addEventListener('input', () => {
    ui.featureAngleValue.textContent = `${ui.featureAngle.value}°`;
    clearTimeout(featureTimer);
    featureTimer = setTimeout(refreshFeatures, 120);
  });
  ui.wireframe.addEventListener('change', () => viewer.setWireframe(ui.wireframe.checked));
  ui.angleColours.addEventListener('change', () => {
    viewer.setAngleColours(ui.angleColours.checked);
    ui.legend.hidden = !ui.angleColours.checked;
  });
  document.addEventListener('keydown', (event) => {
    if (event.key === 'Escape') cancelRun();
  });
  ui.fileInput.addEventListener('change', () => {
    const [file] = ui.fileInput.files;
    if (file) loadFile(file);
    ui.fileInput.value = '';
  });
  const examples = $('examples');
  for (const example of EXAMPLES) {
    const button = document.createElement('button');
    button.type = 'button';
    button.textContent = example.label;
    button.dataset.testid = `example-${example.id}`;
    button.addEventListener('click', () => loadExample(example));
    examples.append(button);
  }
}

// Drop anywhere: the overlay shows while a file is dragged over the window.
function wireDrop() {
  let depth = 0;
  const hasFiles = (event) => [...(event.dataTransfer?.types ?? [])].includes('Files');
  window.addEventListener('dragenter', (event) => {
    if (!hasFiles(event)) return;
    depth++;
    ui.overlay.hidden = false;
  });
  window.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) ui.overlay.hidden = true;
  });
  window.addEventListener('dragover', (event) => event.preventDefault());
  window.addEventListener('drop', (event) => {
    event.preventDefault();
    depth = 0;
    ui.overlay.hidden = true;
    const [file] = event.dataTransfer?.files ?? [];
    if (file) loadFile(file);
  });
}

wireControls();
wireDrop();
restoreDensity();
restoreKeepFeatures();
syncSliderFromLambda();
refreshPanel();
if (requested.has('lambda')) {
  ui.lambda.value = requested.get('lambda');
  syncSliderFromLambda();
}
loadExample(EXAMPLES.find((e) => e.id === requested.get('example')) ?? EXAMPLES[0]);
