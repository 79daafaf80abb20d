// The page of a sweep (polyform view SWEEP_DIR): summary.csv as a sortable, filterable table
// (Tabulator; every column has a filter: text, or a comparison such as ">0.5") and a histogram
// or scatter of its columns (uPlot) over the rows the filters keep. Each run id links to its
// replay page. window.polyformSweep exposes the state for the tests.
import Papa from 'papaparse';
import { TabulatorFull as Tabulator } from 'tabulator-tables';
import 'tabulator-tables/dist/css/tabulator_simple.min.css';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './view.css';
import { readData, el } from './common.js';

const data = readData();
const parsed = Papa.parse(data.summary_csv.trim(), { header: true, dynamicTyping: (field) => field !== 'run_id', skipEmptyLines: true });
const columns = parsed.meta.fields;
const rows = parsed.data;
const numeric = columns.filter((c) => c !== 'run_id' && rows.some((r) => typeof r[c] === 'number'));

// A filter: "<0.5", ">=3", "=2", "!=ok" compare; anything else matches as text.
function matches(filter, value) {
  const m = /^\s*(<=|>=|!=|<|>|=)\s*(.+)$/.exec(filter);
  if (!m) return String(value ?? '').toLowerCase().includes(filter.toLowerCase());
  const [, op, rhsText] = m;
  const rhs = Number(rhsText);
  const both = typeof value === 'number' && !Number.isNaN(rhs);
  const [a, b] = both ? [value, rhs] : [String(value ?? ''), rhsText.trim()];
  switch (op) {
    case '<': return a < b;
    case '>': return a > b;
    case '<=': return a <= b;
    case '>=': return a >= b;
    case '=': return a === b;
    default: return a !== b;
  }
}

const app = document.getElementById('app');
const xSelect = el('select', { id: 'chart-x' });
const ySelect = el('select', { id: 'chart-y' });
const kindSelect = el('select', { id: 'chart-kind' }, el('option', { value: 'histogram' }, 'histogram of X'),
  el('option', { value: 'scatter' }, 'scatter of Y against X'));
for (const c of numeric) { xSelect.append(el('option', { value: c }, c)); ySelect.append(el('option', { value: c }, c)); }
if (numeric.includes('polygon_error_final')) xSelect.value = 'polygon_error_final';
if (numeric.includes('min_robot_distance_m')) ySelect.value = 'min_robot_distance_m';
else if (numeric.length > 1) ySelect.value = numeric[1];
const chartBox = el('div', { id: 'chart' });
const tableBox = el('div', { id: 'table' });
const missing = Object.values(data.links).filter((l) => l === null).length;
app.append(
  el('header', {}, el('h1', {}, `sweep ${data.name}`),
    el('span', { class: 'summary' }, `${rows.length} runs` + (missing ? ` (${missing} without outputs: no replay)` : ''))),
  el('div', { class: 'sweep' },
    el('div', { class: 'chart-controls' }, kindSelect, 'X', xSelect, 'Y', ySelect), chartBox,
    el('p', { class: 'note' }, 'Click a column title to sort; type in the box under it to filter (text, or <, >, <=, >=, =, != and a value). The chart shows the rows kept. A run id opens its replay.'),
    tableBox));

let chart = null;
function drawChart(visible) {
  if (chart) { chart.destroy(); chart = null; }
  chartBox.replaceChildren();
  const xName = xSelect.value;
  if (!xName) { chartBox.append(el('p', { class: 'note' }, 'No numeric column to chart.')); return; }
  const width = Math.max(400, chartBox.getBoundingClientRect().width);
  const xs = visible.map((r) => r[xName]).filter((v) => typeof v === 'number' && Number.isFinite(v));
  if (kindSelect.value === 'histogram') {
    ySelect.disabled = true;
    const lo = Math.min(...xs), hi = Math.max(...xs);
    const bins = Math.max(1, Math.min(30, Math.ceil(Math.sqrt(xs.length))));
    const w = hi > lo ? (hi - lo) / bins : 1;
    const centres = Array.from({ length: bins }, (_, b) => lo + (b + 0.5) * w);
    const counts = new Array(bins).fill(0);
    for (const v of xs) counts[Math.min(bins - 1, Math.floor((v - lo) / w))]++;
    chart = new uPlot({
      title: `${xName}: ${xs.length} runs`, width, height: 240, scales: { x: { time: false } },
      axes: [{ label: xName }, { label: 'runs' }],
      series: [{ label: xName }, { label: 'runs', fill: 'rgba(31,119,180,0.5)', stroke: '#1f77b4', paths: uPlot.paths.bars({ size: [0.95, Infinity] }), points: { show: false } }],
    }, [centres, counts], chartBox);
  } else {
    ySelect.disabled = false;
    const yName = ySelect.value;
    const pts = visible.map((r) => [r[xName], r[yName]])
      .filter(([x, y]) => typeof x === 'number' && typeof y === 'number' && Number.isFinite(x) && Number.isFinite(y))
      .sort((p, q) => p[0] - q[0]);
    chart = new uPlot({
      title: `${yName} against ${xName}: ${pts.length} runs`, width, height: 240, scales: { x: { time: false } },
      axes: [{ label: xName }, { label: yName }],
      series: [{ label: xName }, { label: yName, stroke: '#1f77b4', paths: () => null, points: { show: true, size: 6, fill: '#1f77b4' } }],
    }, [pts.map((p) => p[0]), pts.map((p) => p[1])], chartBox);
  }
  chart.root.dataset.kind = kindSelect.value;
  chart.root.dataset.points = String(kindSelect.value === 'histogram' ? xs.length : chart.data[0].length);
}

const table = new Tabulator(tableBox, {
  data: rows.map((r, i) => ({ ...r, _index: i })),
  layout: 'fitDataStretch',
  height: '60vh',
  index: 'run_id',
  columns: columns.map((c) => ({
    title: c, field: c, headerFilter: 'input', headerFilterPlaceholder: 'filter',
    headerFilterFunc: (filter, value) => matches(filter, value),
    sorter: numeric.includes(c) ? 'number' : 'string',
    ...(c === 'run_id' ? {
      formatter: (cell) => {
        const link = data.links[cell.getValue()];
        return link ? `<a href="${link}">${cell.getValue()}</a>` : `${cell.getValue()}`;
      },
    } : {}),
  })),
});
let shown = rows;
table.on('dataFiltered', (filters, kept) => { shown = kept.map((r) => r.getData()); drawChart(shown); });
table.on('tableBuilt', () => { shown = table.getData('active'); drawChart(shown); });
for (const s of [xSelect, ySelect, kindSelect]) s.addEventListener('change', () => drawChart(shown));

window.polyformSweep = {
  /** Run ids in the order shown, after sorting and filtering. */
  rows: () => table.getData('active').map((r) => String(r.run_id)),
  columns: () => columns,
  links: () => data.links,
  chart: () => (chart ? { kind: chart.root.dataset.kind, points: Number(chart.root.dataset.points) } : null),
  table,
};
