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
    fixed(q.maxRadiusEdge ?? d.maxRadiusEdge, 2),
    percent(q.below30Fraction),
  ];
}

const ROWS = ['vertices', 'faces', 'components', 'Euler characteristic', 'genus', 'min angle',
  'max radius-edge ratio', 'faces below 30°'];

/** HTML of the panel. `input`: { name, description }; `output`: worker result or null. */
export function statsHtml(input, output) {
  const sameInput = output && input && output.inputName === input.name && output.inputSerial === input.serial;
  const report = output?.report;
  const inputTopology = sameInput ? report?.topology?.input : null;
  const left = column(input?.description, inputTopology, null);
  const right = output ? column(output.description, report?.topology?.output, report?.quality) : ROWS.map(() => '—');
  const rows = ROWS.map((name, i) => `<tr><th scope="row">${name}</th><td>${left[i]}</td><td>${right[i]}</td></tr>`);
  const head = `<thead><tr><th></th><th scope="col">Input</th><th scope="col">Output</th></tr></thead>`;
  return `<table>${head}<tbody>${rows.join('')}</tbody></table>${runLines(output, sameInput)}`;
}

function runLines(output, sameInput) {
  if (!output) return '<p>No output yet.</p>';
  const report = output.report ?? {};
  const lines = [];
  if (!sameInput) lines.push(`<p>The output shown is of ${escape(output.inputName)}.</p>`);
  const preserved = report.topology?.preserved;
  const word = preserved === true ? 'yes' : preserved === false ? 'no' : '—';
  lines.push(`<p>Topology preserved: <span class="${word}">${word}</span></p>`);
  lines.push(`<p>λ = ${output.lambda}, time: ${fixed(output.seconds, 2)} s${phaseTimes(report.phaseSeconds)}</p>`);
  const converged = report.converged === true ? 'yes' : report.converged === false ? 'no' : '—';
  const reason = report.stopReason ? ` (${escape(humanize(report.stopReason))})` : '';
  lines.push(`<p>Converged: <span class="${converged}">${converged}</span>${reason}</p>`);
  return lines.join('');
}

function phaseTimes(phaseSeconds) {
  if (!phaseSeconds || typeof phaseSeconds !== 'object') return '';
  const parts = Object.entries(phaseSeconds)
    .filter(([, s]) => Number.isFinite(s))
    .map(([phase, s]) => `${humanize(phase)} ${s.toFixed(2)} s`);
  return parts.length ? ` (${parts.join(', ')})` : '';
}

/** "maxVertices" → "max vertices". */
export function humanize(name) {
  return String(name).replace(/([a-z])([A-Z])/g, '$1 $2').toLowerCase();
}
