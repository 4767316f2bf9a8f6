// The 3D review panel of report.html: per dataset (a tab each), every method's mesh beside the reference, in
// views whose cameras move together. It reads the manifest the harness wrote (harness/report/
// review_panel.hpp) and computes nothing that is reported: it decodes the display copies, colours them by
// the mode, and draws. window.rgbdReview exposes the views' state (camera matrices, what each shows, the
// time to the first drawn frame) for the browser test (web/tests/review_page.mjs) and for a reader's console.
import { legend } from './colours.js';
import { decodeMesh, loadScript } from './decode.js';
import { sharedRenderer, View } from './view.js';

const state = {
  datasets: [], active: -1, views: [], algorithm: null, mode: 'shaded', wireframe: false, backFaces: false,
  trajectories: true, linked: true, firstFrameMs: null, frames: 0, pending: false, syncing: false, loads: null,
  loaded: false,
};
let ui = null;

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'text') e.textContent = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function requestRender() {
  if (state.pending) return;
  state.pending = true;
  requestAnimationFrame(() => {
    state.pending = false;
    const renderer = sharedRenderer();
    const drawn = state.views.map((v) => v.render(renderer));
    state.frames += 1;
    if (state.frames === 1 || state.loaded) performance.mark(`rgbd-review:frame ${state.frames}`);
    // The first frame in which every view that has a mesh to show draws it: stamped once the browser has
    // presented it (the next animation frame).
    if (state.firstFrameMs === null && state.loaded && drawn.every(Boolean))
      requestAnimationFrame(() => {
        if (state.firstFrameMs !== null) return;
        state.firstFrameMs = performance.now();
        performance.mark('rgbd-review:first-frame');
      });
  });
}

function onCameraChange(view) {
  if (state.syncing) return;
  if (state.linked) {
    state.syncing = true;
    for (const other of state.views) if (other !== view) other.copyCameraFrom(view);
    state.syncing = false;
  }
  requestRender();
}

function dataset() {
  return state.datasets[state.active];
}

/// The distance from the box's centre, looking along `dir` (unit, from the target to the eye), at which
/// every corner of the box is inside the view: a corner's offset across the view over the half-angle's
/// tangent, plus how far it stands towards the eye.
function fitDistance(camera, dir, lo, hi, centre) {
  const forward = dir.clone().negate();
  const right = forward.clone().cross(camera.up).normalize();
  const up = right.clone().cross(forward);
  const tanV = Math.tan((camera.fov * Math.PI) / 360), tanH = tanV * (camera.aspect || 1);
  let distance = 0;
  for (let i = 0; i < 8; i++) {
    const c = [i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]].map((v, k) => v - centre[k]);
    const dot = (u) => c[0] * u.x + c[1] * u.y + c[2] * u.z;
    distance = Math.max(distance, Math.max(Math.abs(dot(right)) / tanH, Math.abs(dot(up)) / tanV) - dot(forward));
  }
  return 1.05 * distance;
}

/// Frames the dataset's box in every view, keeping each view's direction (the first view's when linked).
function fit() {
  const d = dataset();
  if (!d.bounds || !state.views.length) return;
  const lo = d.bounds.min, hi = d.bounds.max;
  const centre = lo.map((v, k) => (v + hi[k]) / 2);
  const radius = Math.max(1e-3, Math.hypot(...lo.map((v, k) => hi[k] - v)) / 2);
  for (const v of state.views) {
    const from = state.linked ? state.views[0] : v;
    const dir = from.camera.position.clone().sub(from.controls.target).normalize();
    const distance = Math.max(radius / 10, fitDistance(v.camera, dir, lo, hi, centre));
    const eye = centre.map((c, k) => c + dir.getComponent(k) * distance);
    v.look(eye, centre, radius / 100, distance + radius * 10);
  }
  onCameraChange(state.views[0]);
}

function applyCamera(index) {
  const cam = (dataset().cameras || [])[index];
  if (!cam) return;
  for (const v of state.views) {
    v.orbit(cam.up);
    v.look(cam.eye, cam.target, 0.01, 1000);
  }
  for (const v of state.views) v.fitAspect();  // the fit needs each view's aspect
  fit();
}

function applyMode() {
  for (const v of state.views) {
    const lacks = v.setMode(state.mode, state.wireframe, state.backFaces);
    v.figure.querySelector('.lacks').textContent = lacks;
    v.showTrajectories(state.trajectories);
  }
  ui.legend.hidden = state.mode !== 'heatmap';
  requestRender();
}

function caption(v, item) {
  const info = v.figure.querySelector('.info');
  const overlay = v.figure.querySelector('.overlay');
  info.textContent = '';
  overlay.textContent = '';
  if (!item) {
    overlay.textContent = `no ${state.algorithm} mesh for ${v.spec.label}`;
    return;
  }
  if (item.problem) {
    overlay.textContent = item.problem;
    return;
  }
  const count = item.faces ? `${item.faces.toLocaleString('en')} of ${item.full_faces.toLocaleString('en')} faces`
    : `${item.points.toLocaleString('en')} of ${item.full_vertices.toLocaleString('en')} points`;
  info.append(`${count} · `, el('a', { href: item.ply, text: 'full PLY' }), ` (${item.ply_mib} MiB)`);
  overlay.textContent = 'loading…';
}

/// Shows `algorithm` in every view; resolves when every copy is drawn or has said why not.
function showAlgorithm(algorithm) {
  state.algorithm = algorithm;
  state.loaded = false;
  const heat = dataset().heatmap;
  const loads = state.views.map(async (v) => {
    const item = v.spec.items[algorithm];
    caption(v, item);
    v.clear();
    if (!item || !item.script) return;
    try {
      const record = await loadScript(item.script, item.key);
      performance.mark(`rgbd-review:loaded ${item.key}`);
      v.show(await decodeMesh(record), heat);
      performance.mark(`rgbd-review:decoded ${item.key}`);
      v.figure.querySelector('.overlay').textContent = '';
    } catch (e) {
      v.figure.querySelector('.overlay').textContent = `could not show ${item.script}: ${e.message}`;
      console.warn(`rgbd-bench review: ${e.message}`);
    }
  });
  state.loads = Promise.all(loads).then(() => {
    state.loaded = true;
    applyMode();
  });
  return state.loads;
}

function makeView(spec) {
  const canvas = el('canvas');
  const title = spec.reference && !/reference/i.test(spec.label) ? `${spec.label} (reference)` : spec.label;
  const figure = el('figure', { class: 'view', 'data-label': spec.label },
    el('figcaption', {}, el('b', { text: title }), ' ', el('span', { class: 'info' })),
    el('div', { class: 'canvas-box' }, canvas, el('div', { class: 'overlay' })),
    el('p', { class: 'lacks' }), el('p', { class: 'note', text: spec.note || '' }));
  ui.grid.append(figure);
  return new View(figure, canvas, spec, onCameraChange);
}

function activate(index) {
  for (const v of state.views) v.dispose();
  state.views = [];
  state.active = index;
  state.firstFrameMs = null;
  ui.grid.textContent = '';
  const d = dataset();
  [...ui.tabs.children].forEach((b, i) => b.setAttribute('aria-pressed', String(i === index)));
  const best = d.default_algorithm || d.algorithms[0];
  for (const v of d.views) {  // the copies load while the views are set up
    const item = v.items[best];
    if (item && item.script) loadScript(item.script, item.key).catch(() => {});
  }
  try {
    sharedRenderer();
    state.views = d.views.map(makeView);
    performance.mark('rgbd-review:views');
  } catch (e) {
    console.error(`rgbd-bench review: WebGL is not available, the 3D views cannot be drawn: ${e.message}`);
    ui.grid.textContent = `The 3D views need WebGL, which this browser does not offer: ${e.message}`;
    return Promise.resolve();
  }
  ui.algorithm.replaceChildren(...d.algorithms.map((a) => el('option', { value: a, text: a })));
  ui.algorithm.parentElement.hidden = d.algorithms.length < 2;
  ui.algorithm.value = best;
  ui.camera.replaceChildren(...(d.cameras || []).map((c, i) => el('option', { value: String(i), text: c.name })));
  ui.legend.replaceChildren(legend(d.heatmap));
  for (const v of state.views) v.orbit(((d.cameras || [])[0] || {}).up || [0, 0, 1]);
  applyCamera(0);
  if (state.views.length) state.views[0].warmUp(sharedRenderer());
  performance.mark('rgbd-review:framed');
  return showAlgorithm(best);
}

function toolbar() {
  const modes = ['shaded', 'colour', 'heatmap'].map((m) => el('label', {},
    el('input', { type: 'radio', name: 'review-mode', value: m, ...(m === state.mode ? { checked: '' } : {}) }),
    ` ${m}`));
  const check = (id, on, text) =>
    el('label', {}, el('input', { type: 'checkbox', id, ...(on ? { checked: '' } : {}) }), ` ${text}`);
  const bar = el('div', { class: 'review-toolbar' },
    el('label', {}, 'mesher ', el('select', { id: 'review-algorithm' })), el('span', { class: 'modes' }, ...modes),
    check('review-wireframe', false, 'wireframe'), check('review-back-faces', false, 'back faces'),
    check('review-trajectories', true, 'trajectories'),
    check('review-link', true, 'link cameras'), el('label', {}, 'view ', el('select', { id: 'review-camera' })),
    el('button', { type: 'button', id: 'review-fit', text: 'fit' }));
  bar.addEventListener('change', (e) => {
    const t = e.target;
    if (t.name === 'review-mode') state.mode = t.value;
    else if (t.id === 'review-wireframe') state.wireframe = t.checked;
    else if (t.id === 'review-back-faces') state.backFaces = t.checked;
    else if (t.id === 'review-trajectories') state.trajectories = t.checked;
    else if (t.id === 'review-link') state.linked = t.checked;
    else if (t.id === 'review-algorithm') return void showAlgorithm(t.value);
    else if (t.id === 'review-camera') return void applyCamera(Number(t.value));
    applyMode();
  });
  bar.querySelector('#review-fit').addEventListener('click', fit);
  return bar;
}

export function startReview(root, manifestElement) {
  if (!root || !manifestElement) return;
  performance.mark('rgbd-review:start');
  const manifest = JSON.parse(manifestElement.textContent);
  state.datasets = manifest.datasets.filter((d) => d.views.some((v) => Object.values(v.items).some((i) => i.script)));
  if (!state.datasets.length) return;
  ui = { tabs: el('div', { class: 'review-tabs' }), grid: el('div', { class: 'review-grid' }) };
  ui.bar = toolbar();
  ui.algorithm = ui.bar.querySelector('#review-algorithm');
  ui.camera = ui.bar.querySelector('#review-camera');
  ui.legend = el('div', { class: 'legend-box', hidden: '' });
  state.datasets.forEach((d, i) => {
    const b = el('button', { type: 'button', text: d.name });
    b.addEventListener('click', () => activate(i));
    ui.tabs.append(b);
  });
  root.append(ui.tabs, ui.bar, ui.legend, ui.grid);
  new ResizeObserver(requestRender).observe(ui.grid);
  window.rgbdReview = {
    get firstFrameMs() { return state.firstFrameMs; },
    get loaded() { return state.loaded; },
    get frames() { return state.frames; },
    get linked() { return state.linked; },
    get mode() { return state.mode; },
    get dataset() { return dataset().name; },
    get algorithm() { return state.algorithm; },
    views: () => state.views.map((v) => ({
      label: v.spec.label, shows: Boolean(v.object), matrix: Array.from(v.camera.matrixWorld.elements),
    })),
  };
  activate(0);
}
