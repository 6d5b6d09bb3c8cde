// Renders the stats panel: a table of input and output figures and a few lines about the run.
// The remesher's report is authoritative for the output (and for the input's topology once a
// run exists); the page's own figures (quality.js) fill in the rest.

const count = (n) => (Number.isFinite(n) ? Math.round(n).toLocaleString('en') : '—');
const fixed = (n, digits) => (Number.isFinite(n) ? n.toFixed(digits) : '—');
const percent = (n) => (Number.isFinite(n) ? `${(100 * n).toFixed(1)}%` : '—');
const degrees = (n) => (Number.isFinite(n) ? `${n.toFixed(1)}°` : '—');
const escape = (text) => String(text).replace(/[&<>"]/g, (c) => `&#${c.charCodeAt(0)};`);

function column(description, topology, quality) {
  const d = description ?? {};
  const t = topology ?? d;
  const q = quality ?? d;
  return [
    count(d.vertices),
    count(d.faces),
    count(t.components),
    count(t.euler),
    Number.isFinite(t.genus) ? String(t.genus) : '—',
    degrees(q.minAngleDeg),
    degrees(q.meanMinAngleDeg),
    fixed(q.maxRadiusEdge ?? d.maxRadiusEdge, 2),
    percent(q.below30Fraction),
  ];
}

const ROWS = ['vertices', 'faces', 'components', 'Euler characteristic', 'genus', 'min angle',
  'mean smallest angle', 'max radius-edge ratio', 'faces below 30°'];
const PHASE_ORDER = ['setup', 'manifold', 'topology', 'geometry', 'output'];
// The paper's names of the tests, for the insertion counts, in the paper's order.
const TEST_NAMES = { initial: 'initial', vedge: 'VEdge', disk: 'Disk', fcycle: 'FCycle', vcell: 'VCell',
  radiusEdge: 'radius-edge', poleRatio: 'pole ratio', maxRadius: 'max radius' };

/** HTML of the panel. `input`: { name, description }; `output`: worker result or null. */
export function statsHtml(input, output) {
  const sameInput = output && input && output.inputName === input.name && output.inputSerial === input.serial;
  const report = output?.report;
  // After a hole fill the report's input topology is that of the filled mesh; the input
  // column keeps the open mesh's own figures (the filled holes are named above the views).
  const filled = (report?.holesFilled?.length ?? 0) > 0;
  const inputTopology = sameInput && !filled ? report?.topology?.input : null;
  const left = column(input?.description, inputTopology, null);
  const right = output ? column(output.description, report?.topology?.output, report?.quality) : ROWS.map(() => '—');
  const rows = ROWS.map((name, i) => `<tr><th scope="row">${name}</th><td>${left[i]}</td><td>${right[i]}</td></tr>`);
  const head = `<thead><tr><th></th><th scope="col">Input</th><th scope="col">Output</th></tr></thead>`;
  return `<table>${head}<tbody>${rows.join('')}</tbody></table>${runLines(output, sameInput, sameInput ? input.description?.diagonal : undefined)}`;
}

function runLines(output, sameInput, diagonal) {
  if (!output) return '<p>No output yet.</p>';
  const report = output.report ?? {};
  const lines = [];
  if (!sameInput) lines.push(`<p>The output shown is of ${escape(output.inputName)}.</p>`);
  const preserved = report.topology?.preserved;
  const word = preserved === true ? 'yes' : preserved === false ? 'no' : '—';
  const filled = report.holesFilled?.length ?? 0;
  const of = filled > 0 ? ` (of the input with its ${filled === 1 ? 'hole' : `${filled} holes`} filled)` : '';
  lines.push(`<p>Topology preserved: <span class="${word}">${word}</span>${of}</p>`);
  const h = report.quality?.hausdorffRelative;
  if (Number.isFinite(h)) {
    // Two significant digits below 0.01 % (a creased part kept at 2.6e-5 of the diagonal read
    // as "0.00%"), never an exponent.
    const pct = 100 * h;
    const digits = pct > 0 && pct < 0.01 ? Math.min(8, 1 - Math.floor(Math.log10(pct))) : 2;
    lines.push(`<p>Distance to the input (Hausdorff estimate): ${pct.toFixed(digits)}% of the box diagonal</p>`);
  }
  const control = densityControl(report.density, diagonal);
  if (control) lines.push(`<p data-testid="density-control">Density set by ${control}</p>`);
  const total = report.phaseSeconds?.total ?? output.seconds;
  lines.push(`<p>λ = ${output.lambda}, time: ${fixed(total, 2)} s${phaseTimes(report.phaseSeconds)}</p>`);
  const converged = report.converged === true ? 'yes' : report.converged === false ? 'no' : '—';
  const stopped = report.stopReason && report.stopReason !== 'converged';
  const reason = stopped ? ` (${escape(report.stopReason)}${leftBad(report.skipped)})` : '';
  lines.push(`<p>Converged: <span class="${converged}">${converged}</span>${reason}</p>`);
  const features = featuresLine(report.features, report.converged === true);
  if (features) lines.push(`<p data-testid="features-kept">${features}</p>`);
  const insertions = countsOf(report.insertions);
  if (insertions) lines.push(`<p>Insertions: ${insertions}</p>`);
  return lines.join('');
}

// Known keys first, in the order of the run (the report's objects may come sorted by name).
function ordered(record, known) {
  const keys = Object.keys(record);
  return [...known.filter((k) => keys.includes(k)), ...keys.filter((k) => !known.includes(k))]
    .map((k) => [k, record[k]]);
}

function phaseTimes(phaseSeconds) {
  if (!phaseSeconds || typeof phaseSeconds !== 'object') return '';
  const parts = ordered(phaseSeconds, PHASE_ORDER)
    .filter(([phase, s]) => phase !== 'total' && Number.isFinite(s))
    .map(([phase, s]) => `${humanize(phase)} ${s.toFixed(2)} s`);
  return parts.length ? ` (${parts.join(', ')})` : '';
}

function countsOf(insertions) {
  if (!insertions || typeof insertions !== 'object') return '';
  return ordered(insertions, Object.keys(TEST_NAMES))
    .filter(([, n]) => Number.isFinite(n))
    .map(([test, n]) => `${TEST_NAMES[test] ?? humanize(test)} ${count(n)}`)
    .join(', ');
}

// Which tests still failed at the end, when the run left bad elements: "; left bad: Disk 2".
function leftBad(skipped) {
  const byTest = skipped?.leftBadByTest;
  if (!Array.isArray(byTest) || byTest.length === 0) return '';
  return `; left bad: ${byTest.map(([test, n]) => `${escape(test)} ${count(n)}`).join(', ')}`;
}

/** A protected run's features (report.features), e.g. "Features kept at 60°: 34 polylines,
 * 24 corners (251 protecting balls); smallest angle away from them 26.3°, at them 13.3°". */
function featuresLine(f, converged) {
  if (!f || typeof f !== 'object') return '';
  // Only a converged run keeps them (verified); an unconverged one says what it protected.
  const what = converged ? 'Features kept' : 'Features protected (the run did not converge: not all may be kept)';
  const balls = Number.isFinite(f.protectingBalls) ? ` (${count(f.protectingBalls)} protecting balls)` : '';
  const angle = (x) => (Number.isFinite(x) ? `${x.toFixed(1)}°` : '—');
  // Edges the file gave (OBJ l lines), kept with the detected ones.
  const given = f.userEdges > 0 ? ` (${count(f.userEdges)} given edge${f.userEdges === 1 ? '' : 's'})` : '';
  return `${what} at ${escape(f.featureAngle)}°: ${count(f.polylines)} polylines${given}, ${count(f.corners)} corners${balls}; `
    + `smallest angle away from them ${angle(f.minAngleAwayDeg)}, at them ${angle(f.minAngleAtFeaturesDeg)}`;
}

/** "maxVertices" → "max vertices". */
export function humanize(name) {
  return String(name).replace(/([a-z])([A-Z])/g, '$1 $2').toLowerCase();
}

/** Which control set the density, in words, with what it measured (report.density). */
function densityControl(d, diagonal) {
  if (!d?.control) return '';
  if (d.control === 'targetVertices') {
    const runs = (d.targetRuns ?? []).map((n) => n.toLocaleString('en')).join(' → ');
    return `target vertices: ${Number(d.targetVertices).toLocaleString('en')} (runs: ${runs}; size scale ${fixed(d.sizeScale, 3)})`;
  }
  if (d.control === 'maxDistance') {
    // The bound and the deviation are absolute (the model's units); the page asked in % of the
    // diagonal, so both are shown that way too when the diagonal is known.
    const share = (x) => (diagonal > 0 ? ` = ${(100 * x / diagonal).toPrecision(2)}% of the diagonal` : '');
    const bound = Number(d.maxDistance);
    const deviation = Number(d.maxDeviation);
    return `max distance: ${bound.toPrecision(3)}${share(bound)} (largest deviation ${deviation.toPrecision(3)}${share(deviation)})`;
  }
  return 'λ';
}
