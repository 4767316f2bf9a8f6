// Colours of the views: the vertex colours (sRGB bytes, turned linear as three.js expects), and the error
// heatmap: viridis (perceptually uniform, readable in grey), clamped to the dataset's range, grey where a
// vertex has no error.

// viridis at 0, 1/8, ..., 1 (matplotlib's table, sampled).
const VIRIDIS = [
  [0.267, 0.005, 0.329], [0.283, 0.141, 0.458], [0.254, 0.265, 0.530], [0.207, 0.372, 0.553],
  [0.164, 0.471, 0.558], [0.128, 0.567, 0.551], [0.135, 0.659, 0.518], [0.267, 0.749, 0.441],
  [0.478, 0.821, 0.318], [0.741, 0.873, 0.150], [0.993, 0.906, 0.144],
];
export const NO_ERROR = [0.55, 0.55, 0.55];

export function viridis(t) {
  const x = Math.min(1, Math.max(0, t)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(x));
  const f = x - i;
  return VIRIDIS[i].map((c, k) => c + f * (VIRIDIS[i + 1][k] - c));
}

const toLinear = (c) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
const LINEAR = Float32Array.from({ length: 256 }, (_, i) => toLinear(i / 255));

/// RGBA bytes (sRGB) -> linear RGB floats.
export function vertexColours(rgba, n) {
  const out = new Float32Array(n * 3);
  for (let i = 0; i < n; i++) for (let k = 0; k < 3; k++) out[i * 3 + k] = LINEAR[rgba[i * 4 + k]];
  return out;
}

/// Errors [m] -> linear RGB floats over [lo, hi].
export function heatColours(error, lo, hi) {
  const out = new Float32Array(error.length * 3);
  for (let i = 0; i < error.length; i++) {
    const c = Number.isNaN(error[i]) ? NO_ERROR : viridis((error[i] - lo) / (hi - lo));
    for (let k = 0; k < 3; k++) out[i * 3 + k] = toLinear(c[k]);
  }
  return out;
}

/// The legend: a bar of the map with its range in cm; what grey means.
export function legend(heat) {
  const el = document.createElement('div');
  el.className = 'legend';
  if (!heat) {
    el.textContent = 'No per-vertex error in these meshes: the heatmap needs meshes measured against a reference.';
    return el;
  }
  const stops = Array.from({ length: 11 }, (_, i) => {
    const [r, g, b] = viridis(i / 10).map((c) => Math.round(c * 255));
    return `rgb(${r},${g},${b}) ${i * 10}%`;
  });
  const cm = (m) => `${(m * 100).toFixed(1)} cm`;
  el.innerHTML = `<span>distance to the reference:</span> <span class="lo">${cm(heat.lo_m)}</span>
    <span class="bar" style="background: linear-gradient(to right, ${stops.join(', ')})"></span>
    <span class="hi">≥ ${cm(heat.hi_m)}</span> <span class="grey"></span> <span>no error at that vertex</span>`;
  el.title = `range: ${heat.source}`;
  return el;
}
