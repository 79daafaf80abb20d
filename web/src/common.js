// What both pages share: reading the data polyform embedded in the page, the robots' colours.

/** The JSON document polyform wrote into the page (element #polyform-data). */
export function readData() {
  return JSON.parse(document.getElementById('polyform-data').textContent);
}

/** Bytes of a base64 string. */
export function decodeBytes(text) {
  const raw = atob(text);
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
  return out;
}

/** Float32 values of a base64 string (little-endian, as polyform writes them). */
export function decodeFloats(text) {
  const bytes = decodeBytes(text);
  return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
}

// src/render/colours.cpp: ten hand-picked colours, then golden-angle hues; grey means failed.
const PALETTE = [
  [31, 119, 180], [255, 127, 14], [44, 160, 44], [214, 39, 40], [148, 103, 189],
  [23, 190, 207], [227, 119, 194], [188, 189, 34], [140, 86, 75], [0, 0, 139],
];
export const FAILED_RGB = [128, 128, 128];

function toByte(v) { return Math.round(Math.min(Math.max(v, 0), 1) * 255); }

function fromHsv(h, s, v) {
  const c = v * s;
  const hp = (h % 1) * 6;
  const x = c * (1 - Math.abs((hp % 2) - 1));
  let r = 0, g = 0, b = 0;
  if (hp < 1) { r = c; g = x; } else if (hp < 2) { r = x; g = c; } else if (hp < 3) { g = c; b = x; }
  else if (hp < 4) { g = x; b = c; } else if (hp < 5) { r = x; b = c; } else { r = c; b = x; }
  const m = v - c;
  return [toByte(r + m), toByte(g + m), toByte(b + m)];
}

/** The robot's colour in the frames, as [r, g, b]. */
export function robotRgb(id) {
  if (id >= 0 && id < PALETTE.length) return PALETTE[id];
  const golden = 0.6180339887498949;
  const h = (0.13 + golden * Math.abs(id)) % 1;
  const v = id % 3 === 0 ? 0.75 : 0.92;
  return fromHsv(h, 0.8, v);
}

export function css([r, g, b], alpha = 1) {
  return alpha === 1 ? `rgb(${r},${g},${b})` : `rgba(${r},${g},${b},${alpha})`;
}

/** An element with attributes and children. */
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v; else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

/** A number for the page: 3 significant digits, or a dash when undefined. */
export function fmt(v, digits = 3) {
  if (v === null || v === undefined || Number.isNaN(v)) return '-';
  if (typeof v !== 'number') return String(v);
  if (v !== 0 && (Math.abs(v) >= 1e5 || Math.abs(v) < 1e-3)) return v.toExponential(2);
  return Number(v.toPrecision(digits)).toString();
}
