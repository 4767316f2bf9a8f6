// The browser test's results folder, made afresh each time and cheaply: a real run of two methods on a
// 6-frame synthetic room (rgbd-bench run: runs.csv, summary.json, trajectories), then planted meshes in the
// form `rgbd-bench mesh` lists them (meshes/index.json, docs/review-page.md), so that the test depends on
// no meshing and on no other branch: the room's box as the reference, and per method the same box with
// what a registration error does to a map. Method 0 is the reference plus 3 mm of noise; every further
// method has its -x wall (the one the cameras face) pushed in by 3 cm per method index (a doubled wall's
// error) and its estimated trajectory drifting by 1 cm per frame; each has a float vertex property
// `error_m`, the distance to the reference. Then `rgbd-bench report` writes the page.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const ROOM = [4, 5, 3];  // room-4x5: [0, 4] x [0, 5] x [0, 3] m in the scene frame (harness/synth/scene.cpp)

/// A random number generator with a seed (the fixture is the same every time).
function lcg(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

/// Quads of a rectangle origin + u*a + v*b at `step` m, appended to the mesh, facing a x b (into the room,
/// towards the cameras, as `rgbd-bench mesh` orients its surfaces).
function rectangle(mesh, origin, a, b, lengthA, lengthB, step, tone) {
  const nu = Math.max(1, Math.round(lengthA / step)), nv = Math.max(1, Math.round(lengthB / step));
  const first = mesh.xyz.length / 3;
  for (let j = 0; j <= nv; j++)
    for (let i = 0; i <= nu; i++) {
      const u = (i / nu) * lengthA, v = (j / nv) * lengthB;
      for (let k = 0; k < 3; k++) mesh.xyz.push(origin[k] + u * a[k] + v * b[k]);
      const check = (Math.floor(u / 0.5) + Math.floor(v / 0.5)) % 2;
      mesh.rgb.push(...tone.map((c) => Math.round(c * (check ? 1 : 0.8))));
    }
  for (let j = 0; j < nv; j++)
    for (let i = 0; i < nu; i++) {
      const p = first + j * (nu + 1) + i;
      mesh.faces.push(p, p + 1, p + nu + 2, p, p + nu + 2, p + nu + 1);
    }
}

/// The room without its ceiling (a scan rarely sees it) and a table top; `wallShift` pushes the -x wall
/// (the one the fixture's cameras face) in by that much.
export function roomMesh(step, wallShift = 0) {
  const [w, l, h] = ROOM;
  const m = { xyz: [], rgb: [], faces: [] };
  rectangle(m, [0, 0, 0], [1, 0, 0], [0, 1, 0], w, l, step, [190, 170, 140]);      // floor
  rectangle(m, [wallShift, 0, 0], [0, 1, 0], [0, 0, 1], l, h, step, [120, 160, 200]);  // -x wall
  rectangle(m, [w, 0, 0], [0, 0, 1], [0, 1, 0], h, l, step, [200, 120, 120]);      // +x wall
  rectangle(m, [0, 0, 0], [0, 0, 1], [1, 0, 0], h, w, step, [130, 190, 130]);      // -y wall
  rectangle(m, [0, l, 0], [1, 0, 0], [0, 0, 1], w, h, step, [200, 190, 110]);      // +y wall
  rectangle(m, [1.5, 2.2, 0.8], [1, 0, 0], [0, 1, 0], 1.0, 0.6, step, [90, 90, 90]);  // a table top
  return m;
}

/// Binary PLY: float x y z, uchar red green blue, [float error_m], faces as uchar count + int indices.
export function writePly(path, mesh, error) {
  const n = mesh.xyz.length / 3, f = mesh.faces.length / 3;
  const header = 'ply\nformat binary_little_endian 1.0\ncomment rgbd-bench review page fixture\n' +
    `element vertex ${n}\nproperty float x\nproperty float y\nproperty float z\n` +
    'property uchar red\nproperty uchar green\nproperty uchar blue\n' +
    (error ? 'property float error_m\n' : '') +
    `element face ${f}\nproperty list uchar int vertex_indices\nend_header\n`;
  const stride = 15 + (error ? 4 : 0);
  const body = Buffer.alloc(n * stride + f * 13);
  for (let i = 0; i < n; i++) {
    const o = i * stride;
    for (let k = 0; k < 3; k++) body.writeFloatLE(mesh.xyz[i * 3 + k], o + k * 4);
    for (let k = 0; k < 3; k++) body.writeUInt8(mesh.rgb[i * 3 + k], o + 12 + k);
    if (error) body.writeFloatLE(error[i], o + 15);
  }
  for (let i = 0; i < f; i++) {
    const o = n * stride + i * 13;
    body.writeUInt8(3, o);
    for (let k = 0; k < 3; k++) body.writeInt32LE(mesh.faces[i * 3 + k], o + 1 + k * 4);
  }
  writeFileSync(path, Buffer.concat([Buffer.from(header), body]));
}

/// A method's mesh: the room with its -x wall pushed in by `shift`, 3 mm of noise across each surface and
/// a sensor's noise in the colours, and each vertex's distance to the reference surface it stands for.
function methodMesh(step, shift, seed) {
  const m = roomMesh(step, shift);
  const random = lcg(seed);
  const [w, l] = ROOM;
  const error = [];
  for (let i = 0; i < m.xyz.length / 3; i++) {
    const [x, y] = m.xyz.slice(i * 3, i * 3 + 2);
    const near = (a, b) => Math.abs(a - b) < 1e-6;
    const axis = near(x, shift) || near(x, w) ? 0 : near(y, 0) || near(y, l) ? 1 : 2;
    const noise = (random() - 0.5) * 0.006;
    m.xyz[i * 3 + axis] += noise;
    for (let k = 0; k < 3; k++)
      m.rgb[i * 3 + k] = Math.min(255, Math.max(0, m.rgb[i * 3 + k] + Math.round((random() - 0.5) * 24)));
    error.push(Math.abs(noise + (axis === 0 && x < w / 2 ? shift : 0)));
  }
  return { mesh: m, error };
}

function tum(poses) {
  return '# timestamp tx ty tz qx qy qz qw\n' + poses.map((p) => p.join(' ')).join('\n') + '\n';
}

function experiment(methods) {
  const entries = methods.map((m) =>
    `  - {method: ${m.method}, label: ${m.label}${m.params ? `, params: ${m.params}` : ''}}`);
  return ['name: review_page_fixture', 'seed: 1', 'threads: [1, 2]', 'repeats: 1', 'datasets:',
    '  - name: synthetic_room', '    synthetic: {scene: room-4x5, trajectory: handheld, frames: 6, seed: 2}',
    'methods:', ...entries, ''].join('\n');
}

export const RUN_METHODS = [
  { method: 'sift_projection', label: 'sift_projection_rigid', params: '{estimator: rigid}' },
  { method: 'template_centroid_icp', label: 'template_centroid_icp' },
];

/// Makes the folder and its page; returns its paths. `meshes`: how many methods' meshes to plant (the
/// first two are the two methods run; more are labelled method_2, ...); `step`: the meshes' grid spacing.
export function makeFixture(bench, dir, { meshes = 2, step = 0.05, faces = null } = {}) {
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  const results = join(dir, 'results');
  writeFileSync(join(dir, 'experiment.yaml'), experiment(RUN_METHODS));
  const run = ['run', join(dir, 'experiment.yaml'), '--output', results, '--quiet', '--force'];
  execFileSync(bench, run, { stdio: 'pipe' });
  const data = readdirSync(join(results, 'data'))[0];
  const gtFile = join('data', data, 'groundtruth.txt');
  const gt = readFileSync(join(results, gtFile), 'utf8').split('\n').filter((l) => l && !l.startsWith('#'))
    .map((l) => l.trim().split(/\s+/).map(Number));
  mkdirSync(join(results, 'meshes'), { recursive: true });
  writePly(join(results, 'meshes', 'reference__synthetic_room__advancing_front.ply'), roomMesh(step));
  const index = {
    datasets: {
      synthetic_room: {
        references: [{
          label: 'reference', meshes: { advancing_front: 'meshes/reference__synthetic_room__advancing_front.ply' },
          trajectory: gtFile,
        }],
        methods: {}, heatmap: { lo_m: 0, hi_m: 0.03 * Math.max(1, meshes - 1) },
      },
    },
  };
  for (let i = 0; i < meshes; i++) {
    const label = i < RUN_METHODS.length ? RUN_METHODS[i].label : `method_${i}`;
    const { mesh, error } = methodMesh(step, 0.03 * i, 17 + i);
    const ply = `meshes/${label}__synthetic_room__advancing_front.ply`;
    writePly(join(results, ply), mesh, error);
    const estimate = `meshes/${label}__synthetic_room__estimate.txt`;
    writeFileSync(join(results, estimate), tum(gt.map((p, k) => [p[0], p[1] + 0.01 * i * k, ...p.slice(2)])));
    index.datasets.synthetic_room.methods[label] = {
      meshes: { advancing_front: { ply, error: { property: 'error_m' } } }, trajectory: estimate, groundtruth: gtFile,
    };
  }
  writeFileSync(join(results, 'meshes', 'index.json'), JSON.stringify(index, null, 1));
  const args = ['report', results, '--no-plots', ...(faces ? ['--review-faces', String(faces)] : [])];
  const out = execFileSync(bench, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  return { results, page: join(results, 'report.html'), summary: join(results, 'summary.json'), report: out };
}
