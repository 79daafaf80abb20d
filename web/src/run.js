// The replay page of one run (polyform view RUN_DIR): the scene top-down and to scale on a 2-D
// canvas (pan and zoom by d3-zoom), a timeline with the run's contacts and events, and uPlot
// plots whose cursor follows the time. window.polyformView exposes the state for the tests.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { select } from 'd3-selection';
import { zoom, zoomIdentity } from 'd3-zoom';
import './view.css';
import { readData, decodeBytes, decodeFloats, css, el, fmt } from './common.js';

const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50, 100];

const data = readData();
const N = data.robots;
const F = data.frames.t.length;
const frameT = Float64Array.from(data.frames.t);
const pose = decodeFloats(data.frames.pose);
const activeAt = decodeBytes(data.frames.active);
const agents = data.frames.agents ? decodeFloats(data.frames.agents) : null;
const series = data.series;
const t0 = frameT[0];
const t1 = frameT[F - 1];
const body = data.body;
// The frames' palette and rules of size, as the run data carries them (src/view/run_data.cpp).
const palette = decodeBytes(data.palette.robots);
const robotRgb = (i) => [palette[3 * i], palette[3 * i + 1], palette[3 * i + 2]];
const {
  min_robot_pixels: MIN_ROBOT_PIXELS, detailed_robot_pixels: DETAILED_ROBOT_PIXELS,
  trail_step_pixels: TRAIL_STEP_PIXELS, robot_extent: extent,
} = data.drawing;

// Each robot's colour as CSS, made once (setting a style parses it).
const robotCss = Array.from({ length: N }, (_, i) => css(robotRgb(i)));
const trailCss = Array.from({ length: N }, (_, i) => css(robotRgb(i), 0.55));
const trailDimCss = Array.from({ length: N }, (_, i) => css(robotRgb(i), 0.15));
const failedCss = css(data.palette.failed);

// ---- state -------------------------------------------------------------------------------
const state = { t: t0, playing: false, speed: 1, selected: -1, drawn: 0, drawMs: 0 };
let transform = zoomIdentity;
let dirty = true;
let drawnRobots = [];  // the poses drawn last, for hit tests and the tests

function lowerIndex(arr, t) {  // largest k with arr[k] <= t (0 if none)
  let lo = 0, hi = arr.length - 1;
  if (t <= arr[0]) return 0;
  if (t >= arr[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (arr[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/** Robot i's pose at time t, interpolated between the frames either side; null if absent. */
function poseAt(i, t, k, a) {
  const b = (k * N + i) * 3;
  const x = pose[b];
  if (Number.isNaN(x)) return null;
  let px = x, py = pose[b + 1], th = pose[b + 2];
  if (a > 0 && k + 1 < F) {
    const c = ((k + 1) * N + i) * 3;
    if (!Number.isNaN(pose[c])) {
      px += (pose[c] - px) * a;
      py += (pose[c + 1] - py) * a;
      let d = pose[c + 2] - th;
      d = Math.atan2(Math.sin(d), Math.cos(d));
      th += d * a;
    }
  }
  return { id: i, x: px, y: py, theta: th, active: activeAt[k * N + i] === 1 };
}

function frameAt(t) {
  const k = lowerIndex(frameT, t);
  const a = k + 1 < F && frameT[k + 1] > frameT[k] ? Math.min(1, Math.max(0, (t - frameT[k]) / (frameT[k + 1] - frameT[k]))) : 0;
  return { k, a };
}

function seriesValue(name, t) {
  const arr = series[name];
  const v = arr ? arr[lowerIndex(series.t, t)] : null;
  return v === null || v === undefined ? NaN : v;
}

// Tracking error: each robot against its ideal agent, at the frames (virtual feed only).
function trackingError(i, k) {
  if (!agents || activeAt[k * N + i] !== 1) return null;
  const b = (k * N + i) * 3;
  const c = (k * N + i) * 2;
  if (Number.isNaN(pose[b]) || Number.isNaN(agents[c])) return null;
  return Math.hypot(pose[b] - agents[c], pose[b + 1] - agents[c + 1]);
}
const trackingMax = new Array(F).fill(null);
if (agents) {
  for (let k = 0; k < F; k++) {
    let m = null;
    for (let i = 0; i < N; i++) {
      const e = trackingError(i, k);
      if (e !== null && (m === null || e > m)) m = e;
    }
    trackingMax[k] = m;
  }
}

// ---- layout ------------------------------------------------------------------------------
const app = document.getElementById('app');
const m = data.metrics || {};
const summary = [
  `${N} robot${N === 1 ? '' : 's'}, ${data.model} model`,
  `${fmt(t1 - t0)} s`,
  m.shape_final ? `shape ${m.shape_final}` : null,
  m.polygon_error_final !== undefined ? `final polygon error ${fmt(m.polygon_error_final)}` : null,
  m.formation_time_s !== undefined ? `formed at ${m.formation_time_s === null ? 'never' : fmt(m.formation_time_s) + ' s'}` : null,
  data.contact_count !== undefined ? `${data.contact_count} contacts` : null,
  data.frames.stride > 1 ? `poses every ${data.frames.stride} samples` : null,
].filter(Boolean).join(' · ');
const canvas = el('canvas', { id: 'scene' });
const info = el('div', { id: 'info' });
const playButton = el('button', { id: 'play', type: 'button', title: 'play / pause (space)' }, 'play');
const speedSelect = el('select', { id: 'speed', title: 'speed: simulated seconds per second' });
for (const s of SPEEDS) speedSelect.append(el('option', { value: String(s) }, `${s}x`));
speedSelect.value = '1';
const scrubber = el('input', { id: 'scrubber', type: 'range', min: String(t0), max: String(t1), step: 'any', value: String(t0) });
const timeLabel = el('span', { id: 'time' });
const markers = el('canvas', { id: 'markers', title: 'contacts (red: robot-robot, orange: obstacle), failures (black), joins (blue): click to seek' });
const plotsBox = el('div', { id: 'plots' });
app.append(
  el('header', {}, el('h1', {}, data.name), el('span', { class: 'summary' }, summary)),
  el('main', {},
    el('div', { id: 'stage' }, canvas, el('div', { class: 'hint' }, 'drag: pan · wheel: zoom · click a robot: its path, agent and tracking error · double-click: fit')),
    el('aside', {}, info, plotsBox)),
  el('footer', {}, el('div', { class: 'controls' }, playButton, speedSelect, timeLabel, scrubber), markers));

// ---- scene -------------------------------------------------------------------------------
const ctx = canvas.getContext('2d');
let base = { cx: 0, cy: 0, ppm: 1, w: 1, h: 1 };
const bounds = (() => {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  const grow = (x, y, r = 0) => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    x0 = Math.min(x0, x - r); y0 = Math.min(y0, y - r); x1 = Math.max(x1, x + r); y1 = Math.max(y1, y + r);
  };
  for (let j = 0; j < pose.length; j += 3) grow(pose[j], pose[j + 1]);
  for (const [x, y, r] of data.obstacles) grow(x, y, r);
  for (let j = 0; j < series.t.length; j += Math.max(1, Math.floor(series.t.length / 200))) {
    grow(series.goal_x[j], series.goal_y[j]);
    grow(series.centre_x[j], series.centre_y[j]);
  }
  if (!Number.isFinite(x0)) { x0 = -10; y0 = -10; x1 = 10; y1 = 10; }
  const pad = Math.max(2 * extent, 0.05 * Math.max(x1 - x0, y1 - y0));
  return { x0: x0 - pad, y0: y0 - pad, x1: x1 + pad, y1: y1 + pad };
})();

// Sizes a canvas' pixels to its box on screen (device pixels); returns the box.
function fitCanvas(c, context) {
  const r = c.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  c.width = Math.max(1, Math.round(r.width * dpr));
  c.height = Math.max(1, Math.round(r.height * dpr));
  context.setTransform(dpr, 0, 0, dpr, 0, 0);
  return r;
}

function resize() {
  const r = fitCanvas(canvas, ctx);
  base = {
    w: r.width, h: r.height,
    cx: (bounds.x0 + bounds.x1) / 2, cy: (bounds.y0 + bounds.y1) / 2,
    ppm: Math.min(r.width / (bounds.x1 - bounds.x0), r.height / (bounds.y1 - bounds.y0)),
  };
  markersResize();
  dirty = true;
}
const sx = (x) => transform.x + transform.k * (base.w / 2 + (x - base.cx) * base.ppm);
const sy = (y) => transform.y + transform.k * (base.h / 2 - (y - base.cy) * base.ppm);
const wx = (px) => ((px - transform.x) / transform.k - base.w / 2) / base.ppm + base.cx;
const wy = (py) => -(((py - transform.y) / transform.k - base.h / 2) / base.ppm) + base.cy;
const ppm = () => base.ppm * transform.k;

function niceStep(raw) {
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const f of [1, 2, 5, 10]) if (f * p >= raw) return f * p;
  return 10 * p;
}

function drawGrid() {
  const step = niceStep(80 / ppm());
  ctx.strokeStyle = '#e3e6ea';
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let x = Math.ceil(wx(0) / step) * step; x <= wx(base.w); x += step) { ctx.moveTo(sx(x), 0); ctx.lineTo(sx(x), base.h); }
  for (let y = Math.ceil(wy(base.h) / step) * step; y <= wy(0); y += step) { ctx.moveTo(0, sy(y)); ctx.lineTo(base.w, sy(y)); }
  ctx.stroke();
  // scale bar
  const len = step * ppm();
  ctx.strokeStyle = '#333';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(12, base.h - 14); ctx.lineTo(12 + len, base.h - 14);
  ctx.moveTo(12, base.h - 19); ctx.lineTo(12, base.h - 9);
  ctx.moveTo(12 + len, base.h - 19); ctx.lineTo(12 + len, base.h - 9);
  ctx.stroke();
  ctx.fillStyle = '#333';
  ctx.font = '12px sans-serif';
  ctx.fillText(`${fmt(step)} m`, 16 + len, base.h - 10);
}

function drawTrails(k, a) {
  const from = lowerIndex(frameT, state.t - data.trail_seconds);
  const minStep2 = (TRAIL_STEP_PIXELS) ** 2;
  ctx.lineWidth = 1.5;
  for (let i = 0; i < N; i++) {
    if (i === state.selected) continue;
    let lx = NaN, ly = NaN, started = false;
    ctx.beginPath();
    for (let f = from; f <= k; f++) {
      const b = (f * N + i) * 3;
      if (Number.isNaN(pose[b])) continue;
      const x = sx(pose[b]), y = sy(pose[b + 1]);
      if (started && (x - lx) ** 2 + (y - ly) ** 2 < minStep2 && f !== k) continue;
      if (started) ctx.lineTo(x, y); else ctx.moveTo(x, y);
      started = true; lx = x; ly = y;
    }
    if (!started) continue;
    const p = poseAt(i, state.t, k, a);
    if (p) ctx.lineTo(sx(p.x), sy(p.y));
    ctx.strokeStyle = state.selected >= 0 ? trailDimCss[i] : trailCss[i];
    ctx.stroke();
  }
}

function drawSelected(k, a) {
  const i = state.selected;
  if (i < 0) return;
  const rgb = robotRgb(i);
  const path = (arr, width, dashed, colour) => {
    ctx.beginPath();
    let started = false;
    for (let f = 0; f < F; f++) {
      const b = (f * N + i) * width;
      if (Number.isNaN(arr[b])) continue;
      const x = sx(arr[b]), y = sy(arr[b + 1]);
      if (started) ctx.lineTo(x, y); else ctx.moveTo(x, y);
      started = true;
    }
    ctx.setLineDash(dashed ? [6, 4] : []);
    ctx.strokeStyle = colour;
    ctx.lineWidth = dashed ? 1.5 : 3;
    ctx.stroke();
    ctx.setLineDash([]);
  };
  if (agents) path(agents, 2, true, '#555');
  path(pose, 3, false, css(rgb, 0.9));
  if (agents) {
    const c = (k * N + i) * 2;
    const p = poseAt(i, state.t, k, a);
    if (!Number.isNaN(agents[c]) && p) {
      let ax = agents[c], ay = agents[c + 1];
      const d = ((k + 1) * N + i) * 2;
      if (a > 0 && k + 1 < F && !Number.isNaN(agents[d])) { ax += (agents[d] - ax) * a; ay += (agents[d + 1] - ay) * a; }
      ctx.strokeStyle = '#222';
      ctx.lineWidth = 1;
      ctx.beginPath(); ctx.moveTo(sx(p.x), sy(p.y)); ctx.lineTo(sx(ax), sy(ay)); ctx.stroke();
      ctx.beginPath(); ctx.arc(sx(ax), sy(ay), 6, 0, 2 * Math.PI); ctx.stroke();
      state.agent = { x: ax, y: ay };
    }
  }
}

function drawRobots(k, a) {
  const scale = Math.max(1, MIN_ROBOT_PIXELS / (extent * ppm()));
  const s = ppm() * scale;
  state.drawPpm = s;
  const detailed = extent * s >= DETAILED_ROBOT_PIXELS;
  const hl = body.length / 2, hw = body.width / 2, off = body.offset;
  drawnRobots = [];
  const margin = extent * s;
  for (let i = 0; i < N; i++) {
    const p = poseAt(i, state.t, k, a);
    if (!p) continue;
    const px = sx(p.x), py = sy(p.y);
    p.px = px; p.py = py; p.radius = 0.5 * extent * s;
    drawnRobots.push(p);
    if (px < -margin || py < -margin || px > base.w + margin || py > base.h + margin) continue;
    const c = Math.cos(p.theta), sn = -Math.sin(p.theta);  // screen y is down
    const corner = (fx, fy) => [px + (fx * c - fy * sn) * s, py + (fx * sn + fy * c) * s];
    const rect = (ax, ay, bx, by) => {
      const q = [corner(ax, ay), corner(bx, ay), corner(bx, by), corner(ax, by)];
      ctx.moveTo(q[0][0], q[0][1]);
      for (let j = 1; j < 4; j++) ctx.lineTo(q[j][0], q[j][1]);
      ctx.closePath();
    };
    if (detailed) {
      ctx.beginPath();
      const tw = body.track_width / 2, wr = body.wheel_radius, ww = body.wheel_width / 2;
      rect(-wr, tw - ww, wr, tw + ww);
      rect(-wr, -tw - ww, wr, -tw + ww);
      ctx.fillStyle = '#333';
      ctx.fill();
    }
    ctx.beginPath();
    rect(off - hl, -hw, off + hl, hw);
    ctx.fillStyle = p.active ? robotCss[i] : failedCss;
    ctx.fill();
    if (detailed || i === state.selected) {
      ctx.lineWidth = i === state.selected ? 3 : 1;
      ctx.strokeStyle = i === state.selected ? '#000' : 'rgba(0,0,0,0.6)';
      ctx.stroke();
      // heading: a nose from the axle to the front
      ctx.beginPath();
      const [nx, ny] = corner(off + hl, 0);
      ctx.moveTo(px, py); ctx.lineTo(nx, ny);
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 1.5;
      ctx.stroke();
    }
  }
}

// Labels that fit, as in the frames (src/render/overlay.cpp): none covers another or a robot.
function drawLabels() {
  if (drawnRobots.length === 0) return;
  const onScreen = drawnRobots.filter((p) => p.px >= 0 && p.py >= 0 && p.px <= base.w && p.py <= base.h);
  if (onScreen.length > 400) return;
  ctx.font = '11px sans-serif';
  const cell = 24;
  const taken = new Map();
  const key = (cx, cy) => cx * 100003 + cy;
  const boxes = [];
  const hits = (x0, y0, x1, y1) => {
    for (let cx = Math.floor(x0 / cell); cx <= Math.floor(x1 / cell); cx++) {
      for (let cy = Math.floor(y0 / cell); cy <= Math.floor(y1 / cell); cy++) {
        for (const b of taken.get(key(cx, cy)) || []) if (x0 < b[2] && x1 > b[0] && y0 < b[3] && y1 > b[1]) return true;
      }
    }
    return false;
  };
  const add = (b) => {
    boxes.push(b);
    for (let cx = Math.floor(b[0] / cell); cx <= Math.floor(b[2] / cell); cx++) {
      for (let cy = Math.floor(b[1] / cell); cy <= Math.floor(b[3] / cell); cy++) {
        const k = key(cx, cy);
        if (!taken.has(k)) taken.set(k, []);
        taken.get(k).push(b);
      }
    }
  };
  for (const p of onScreen) add([p.px - p.radius, p.py - p.radius, p.px + p.radius, p.py + p.radius]);
  ctx.fillStyle = '#111';
  for (const p of onScreen) {
    const text = String(p.id);
    const w = ctx.measureText(text).width;
    const x0 = p.px + p.radius + 1, y1 = p.py - p.radius * 0.3, y0 = y1 - 11;
    if (hits(x0, y0, x0 + w, y1)) continue;
    add([x0, y0, x0 + w, y1]);
    ctx.fillText(text, x0, y1 - 1);
  }
}

function draw() {
  const started = performance.now();
  const { k, a } = frameAt(state.t);
  ctx.clearRect(0, 0, base.w, base.h);
  ctx.fillStyle = '#fafbfc';
  ctx.fillRect(0, 0, base.w, base.h);
  drawGrid();
  // obstacles
  ctx.fillStyle = 'rgba(90,90,100,0.55)';
  ctx.strokeStyle = '#444';
  ctx.lineWidth = 1;
  for (const [x, y, r] of data.obstacles) {
    ctx.beginPath(); ctx.arc(sx(x), sy(y), Math.max(1, r * ppm()), 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
  }
  drawTrails(k, a);
  // the polygon of the active robots, while there are few enough for one to be meant
  const ring = [];
  let activeNow = 0;
  for (let i = 0; i < N && activeNow <= data.polygon_max_robots; i++) activeNow += activeAt[k * N + i];
  for (let i = 0; i < N && activeNow <= data.polygon_max_robots; i++) {
    const p = poseAt(i, state.t, k, a);
    if (p && p.active) ring.push(p);
  }
  state.polygon = 0;
  if (ring.length >= 2 && ring.length <= data.polygon_max_robots) {
    const cx = ring.reduce((s, p) => s + p.x, 0) / ring.length;
    const cy = ring.reduce((s, p) => s + p.y, 0) / ring.length;
    ring.sort((p, q) => Math.atan2(p.y - cy, p.x - cx) - Math.atan2(q.y - cy, q.x - cx));
    ctx.beginPath();
    ring.forEach((p, j) => (j ? ctx.lineTo(sx(p.x), sy(p.y)) : ctx.moveTo(sx(p.x), sy(p.y))));
    ctx.closePath();
    ctx.strokeStyle = 'rgba(40,40,40,0.7)';
    ctx.lineWidth = 1.5;
    ctx.stroke();
    state.polygon = ring.length;
  }
  // goal: a green ring and cross
  const gx = seriesValue('goal_x', state.t), gy = seriesValue('goal_y', state.t);
  if (Number.isFinite(gx)) {
    ctx.strokeStyle = '#1a8f2e'; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(sx(gx), sy(gy), 8, 0, 2 * Math.PI);
    ctx.moveTo(sx(gx) - 12, sy(gy)); ctx.lineTo(sx(gx) + 12, sy(gy)); ctx.moveTo(sx(gx), sy(gy) - 12); ctx.lineTo(sx(gx), sy(gy) + 12);
    ctx.stroke();
  }
  state.agent = null;
  drawSelected(k, a);
  drawRobots(k, a);
  // centre point: a yellow diamond
  const cx = seriesValue('centre_x', state.t), cy = seriesValue('centre_y', state.t);
  if (Number.isFinite(cx)) {
    const x = sx(cx), y = sy(cy);
    ctx.beginPath(); ctx.moveTo(x, y - 7); ctx.lineTo(x + 7, y); ctx.lineTo(x, y + 7); ctx.lineTo(x - 7, y); ctx.closePath();
    ctx.fillStyle = '#f5c400'; ctx.fill(); ctx.strokeStyle = '#6b5600'; ctx.lineWidth = 1; ctx.stroke();
  }
  drawLabels();
  ctx.fillStyle = '#111';
  ctx.font = '13px sans-serif';
  ctx.fillText(`t = ${state.t.toFixed(2)} s`, 10, 18);
  state.drawn++;
  state.drawMs += performance.now() - started;
}

// ---- timeline ----------------------------------------------------------------------------
const mctx = markers.getContext('2d');
function markersResize() {
  fitCanvas(markers, mctx);
  drawMarkers();
}
function markerX(t) { return ((t - t0) / Math.max(t1 - t0, 1e-9)) * markers.getBoundingClientRect().width; }
function drawMarkers() {
  const r = markers.getBoundingClientRect();
  mctx.clearRect(0, 0, r.width, r.height);
  mctx.fillStyle = '#f0f1f3';
  mctx.fillRect(0, 0, r.width, r.height);
  mctx.lineWidth = 1;
  for (const [t, , w] of data.contacts) {
    mctx.strokeStyle = w === 0 ? 'rgba(214,39,40,0.6)' : 'rgba(255,127,14,0.7)';
    mctx.beginPath(); mctx.moveTo(markerX(t), 2); mctx.lineTo(markerX(t), r.height / 2); mctx.stroke();
  }
  for (const e of data.events) {
    const x = markerX(e.t);
    mctx.fillStyle = e.kind === 'failure' ? '#000' : '#1f77b4';
    mctx.beginPath(); mctx.moveTo(x - 5, r.height - 2); mctx.lineTo(x + 5, r.height - 2); mctx.lineTo(x, r.height / 2); mctx.closePath(); mctx.fill();
  }
  mctx.strokeStyle = '#000';
  mctx.lineWidth = 2;
  mctx.beginPath(); mctx.moveTo(markerX(state.t), 0); mctx.lineTo(markerX(state.t), r.height); mctx.stroke();
}
markers.addEventListener('click', (e) => {
  const r = markers.getBoundingClientRect();
  seek(t0 + ((e.clientX - r.left) / r.width) * (t1 - t0));
});

// ---- plots -------------------------------------------------------------------------------
const plots = [];
function cursorPlugin() {
  return {
    hooks: {
      ready: (u) => {
        const line = el('div', { class: 'time-cursor' });
        u.over.append(line);
        u.timeCursor = line;
        u.over.addEventListener('click', () => {
          if (u.cursor.left === undefined || u.cursor.left < 0) return;
          seek(u.posToVal(u.cursor.left, 'x'));
        });
      },
    },
  };
}
function addPlot(name, title, x, ys, unit) {
  const width = Math.max(280, plotsBox.getBoundingClientRect().width - 8);
  const opts = {
    title, width, height: 130,
    plugins: [cursorPlugin()],
    cursor: { drag: { x: false, y: false }, sync: { key: 'polyform' } },
    legend: { live: true },
    scales: { x: { time: false } },
    axes: [{ label: 't (s)', size: 30 }, { label: unit, size: 56 }],
    series: [{ label: 't' }, ...ys.map(([label, , colour]) => ({ label, stroke: colour, width: 1.5, spanGaps: false }))],
  };
  const wrap = el('div', { class: 'plot', 'data-plot': name });
  plotsBox.append(wrap);
  const u = new uPlot(opts, [x, ...ys.map(([, v]) => v)], wrap);
  plots.push({ name, u });
  return u;
}
const hasClearance = data.obstacles.length > 0;
addPlot('polygon_error', 'polygon error', series.t, [['polygon error', series.polygon_error, '#1f77b4']], '');
addPlot('distances', 'closest distances', series.t,
  [['robots (m)', series.min_robot_distance, '#2ca02c'], ...(hasClearance ? [['obstacle clearance (m)', series.min_obstacle_clearance, '#ff7f0e']] : [])], 'm');
addPlot('energy', 'energy H', series.t, [['energy', series.energy, '#9467bd']], '');
let trackingPlot = null;
if (agents) {
  trackingPlot = addPlot('tracking', 'tracking error (virtual feed)', Array.from(frameT),
    [['max over robots (m)', trackingMax, '#d62728'], ['selected robot (m)', new Array(F).fill(null), '#000']], 'm');
} else {
  plotsBox.append(el('p', { class: 'note', id: 'no-tracking' },
    'No tracking error: this run has no agents.csv (the point-mass model, physics.feed "measured", or a run from before agents.csv was written).'));
}
function selectedTracking(i) {
  if (!trackingPlot) return;
  const ys = new Array(F);
  for (let k = 0; k < F; k++) ys[k] = i >= 0 ? trackingError(i, k) : null;
  trackingPlot.setData([Array.from(frameT), trackingMax, ys]);
  trackingPlot.setSeries(2, { label: i >= 0 ? `robot ${i} (m)` : 'selected robot (m)' });
}
function placeCursors() {
  for (const { u } of plots) {
    if (!u.timeCursor) continue;
    const left = u.valToPos(state.t, 'x');
    u.timeCursor.style.left = `${left}px`;
    u.timeCursor.dataset.t = String(state.t);
  }
}

// ---- info panel --------------------------------------------------------------------------
function updateInfo() {
  const { k, a } = frameAt(state.t);
  let active = 0, present = 0;
  for (let i = 0; i < N; i++) {
    const p = poseAt(i, state.t, k, a);
    if (p) { present++; if (p.active) active++; }
  }
  const lines = [
    `t = ${state.t.toFixed(2)} s of ${fmt(t1)} s`,
    `polygon error ${fmt(seriesValue('polygon_error', state.t))}, closest robots ${fmt(seriesValue('min_robot_distance', state.t))} m`,
    `${active} active of ${present} present`,
  ];
  const i = state.selected;
  if (i >= 0) {
    const p = poseAt(i, state.t, k, a);
    lines.push(p
      ? `robot ${i}: (${fmt(p.x, 5)}, ${fmt(p.y, 5)}) m, heading ${fmt(p.theta)} rad${p.active ? '' : ', failed'}` +
        (agents ? `, tracking error ${fmt(trackingError(i, k))} m` : '')
      : `robot ${i}: not present at this time`);
  } else {
    lines.push('click a robot to follow it');
  }
  info.replaceChildren(...lines.map((l) => el('div', {}, l)));
}

// ---- control -----------------------------------------------------------------------------
function seek(t) {
  state.t = Math.min(t1, Math.max(t0, Number(t)));
  scrubber.value = String(state.t);
  dirty = true;
}
function setPlaying(on) {
  state.playing = on && t1 > t0;
  if (state.playing && state.t >= t1) state.t = t0;
  playButton.textContent = state.playing ? 'pause' : 'play';
  lastTick = performance.now();
}
function selectRobot(i) {
  state.selected = i;
  selectedTracking(i);
  dirty = true;
}
playButton.addEventListener('click', () => setPlaying(!state.playing));
speedSelect.addEventListener('change', () => { state.speed = Number(speedSelect.value); });
scrubber.addEventListener('input', () => seek(Number(scrubber.value)));
window.addEventListener('keydown', (e) => {
  if (e.code === 'Space' && e.target.tagName !== 'SELECT') { e.preventDefault(); setPlaying(!state.playing); }
});
canvas.addEventListener('click', (e) => {
  const r = canvas.getBoundingClientRect();
  const x = e.clientX - r.left, y = e.clientY - r.top;
  let best = -1, bestD = Infinity;
  for (const p of drawnRobots) {
    const d = Math.hypot(p.px - x, p.py - y);
    if (d <= Math.max(p.radius, 6) && d < bestD) { best = p.id; bestD = d; }
  }
  selectRobot(best);
});
const zoomer = zoom().scaleExtent([0.05, 5000]).on('zoom', (e) => { transform = e.transform; dirty = true; });
select(canvas).call(zoomer).on('dblclick.zoom', () => select(canvas).call(zoomer.transform, zoomIdentity));

let lastTick = performance.now();
function tick(now) {
  if (state.playing) {
    state.t += ((now - lastTick) / 1000) * state.speed;
    if (state.t >= t1) { state.t = t1; setPlaying(false); }
    scrubber.value = String(state.t);
    dirty = true;
  }
  lastTick = now;
  if (dirty) {
    dirty = false;
    draw();
    drawMarkers();
    placeCursors();
    updateInfo();
    timeLabel.textContent = `${state.t.toFixed(2)} s`;
  }
  requestAnimationFrame(tick);
}
window.addEventListener('resize', () => {
  resize();
  const width = Math.max(280, plotsBox.getBoundingClientRect().width - 8);
  for (const { u } of plots) u.setSize({ width, height: 130 });
});
resize();
requestAnimationFrame(tick);

// ---- for tests and benchmarks ------------------------------------------------------------
window.polyformView = {
  /** What is drawn now: time, robots' poses (world and screen), selection, plot cursors. */
  state() {
    return {
      t: state.t, playing: state.playing, speed: state.speed, selected: state.selected,
      robots: drawnRobots.map(({ id, x, y, theta, active, px, py, radius }) => ({ id, x, y, theta, active, px, py, radius })),
      agent: state.agent, polygon: state.polygon, drawPpm: state.drawPpm, body, drawn: state.drawn, drawMs: state.drawMs, dirty,
      frames: F, stride: data.frames.stride, robotsTotal: N,
      selectedPath: state.selected >= 0 ? { robot: state.selected, samples: F } : null,
      trackingSelected: trackingPlot ? trackingPlot.data[2].filter((v) => v !== null).length : null,
      plots: plots.map(({ name, u }) => ({ name, cursorT: u.timeCursor ? u.posToVal(parseFloat(u.timeCursor.style.left), 'x') : null, left: u.timeCursor ? parseFloat(u.timeCursor.style.left) : null })),
      events: data.events.length, contacts: data.contacts.length,
    };
  },
  seek, play: () => setPlaying(true), pause: () => setPlaying(false),
  setSpeed: (s) => { state.speed = s; }, select: selectRobot,
  /** Screen position (page px) of world point (x, y). */
  toPage(x, y) { const r = canvas.getBoundingClientRect(); return { x: r.left + sx(x), y: r.top + sy(y) }; },
};
