// One 3D view of the review panel: its canvas, camera and orbit controls, the mesh (or cloud) of the
// selected algorithm and the trajectories. Every view draws with the panel's one WebGL renderer (an
// offscreen canvas) and copies the picture into its own canvas: one context compiles each shader once,
// where a context per view compiled them once per view (SwiftShader compiles slowly) and browsers cap a
// page's contexts at 16. The panel (review.js) links the cameras and sets the modes.
import {
  BufferAttribute, BufferGeometry, Color, DirectionalLight, DoubleSide, FrontSide, HemisphereLight, InterleavedBuffer,
  InterleavedBufferAttribute, Line, LineBasicMaterial,
  Mesh, MeshLambertMaterial, PerspectiveCamera, Points, PointsMaterial, Scene, Vector2, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { heatColours, vertexColours } from './colours.js';
import { errorsOf } from './decode.js';

/// Area-weighted vertex normals from the 16-bit positions, in the object's frame: the object's scale then
/// turns them as the renderer's normal matrix does (inverse transpose), so they come out right in the world.
function vertexNormals(d) {
  const q = d.quantised, idx = d.indices, n = new Float32Array(d.vertices * 3);
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 4, b = idx[t + 1] * 4, c = idx[t + 2] * 4;
    const ux = q[b] - q[a], uy = q[b + 1] - q[a + 1], uz = q[b + 2] - q[a + 2];
    const vx = q[c] - q[a], vy = q[c + 1] - q[a + 1], vz = q[c + 2] - q[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const v of [idx[t], idx[t + 1], idx[t + 2]]) n[v * 3] += nx, n[v * 3 + 1] += ny, n[v * 3 + 2] += nz;
  }
  for (let i = 0; i < n.length; i += 3) {
    const l = Math.hypot(n[i], n[i + 1], n[i + 2]) || 1;
    n[i] /= l, n[i + 1] /= l, n[i + 2] /= l;
  }
  return n;
}

const TRAJECTORY_COLOURS = { estimate: 0xe8710a, groundtruth: 0x111111 };
const SHADED = 0xc8c8c8;

export class View {
  constructor(figure, canvas, spec, onChange) {
    this.figure = figure;
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.spec = spec;
    this.scene = new Scene();
    this.camera = new PerspectiveCamera(50, 1, 0.01, 1000);
    this.scene.add(this.camera);
    this.scene.add(new HemisphereLight(0xffffff, 0x404040, 1.6));
    const headlight = new DirectionalLight(0xffffff, 2.2);  // from the viewer: every face the view sees is lit
    headlight.position.set(0.3, 0.5, 1);
    this.camera.add(headlight);
    this.onChange = onChange;
    this.controls = null;
    this.object = null;
    this.lines = [];
    for (const t of spec.trajectories || []) this.addTrajectory(t);
  }

  /// New orbit controls about `up` (OrbitControls fixes its up axis when made).
  orbit(up) {
    if (this.controls) this.controls.dispose();
    this.camera.up.set(up[0], up[1], up[2]);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enableDamping = false;
    this.controls.zoomToCursor = false;
    this.controls.addEventListener('change', () => this.onChange(this));
  }

  addTrajectory(t) {
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(new Float32Array(t.points.flat()), 3));
    const line = new Line(g, new LineBasicMaterial({ color: TRAJECTORY_COLOURS[t.kind] || 0x3366cc }));
    line.userData.kind = t.kind;
    this.lines.push(line);
    this.scene.add(line);
  }

  /// Shows a decoded copy (decode.js), replacing what was shown: 16-bit positions scaled into place by the
  /// object's transform, smooth normals (scans are noisy: flat faces read as grain), colours made on first use.
  show(decoded, heat) {
    this.clear();
    const g = new BufferGeometry();
    g.setAttribute('position', new InterleavedBufferAttribute(new InterleavedBuffer(decoded.quantised, 4), 3, 0, true));
    this.decoded = decoded;
    this.heat = heat;
    this.colours = {};
    if (decoded.indices) {
      g.setIndex(new BufferAttribute(decoded.indices, 1));
      g.setAttribute('normal', new BufferAttribute(vertexNormals(decoded), 3));
      this.material = new MeshLambertMaterial();
      this.object = new Mesh(g, this.material);
    } else {
      this.material = new PointsMaterial({ size: 2, sizeAttenuation: false });
      this.object = new Points(g, this.material);
    }
    this.object.position.set(...decoded.offset);
    this.object.scale.set(...decoded.step.map((s) => s * 65535));
    this.object.frustumCulled = false;  // no bounding sphere to compute: every view frames the whole box
    this.scene.add(this.object);
  }

  /// The colour attribute of a mode, made once: null where the copy has no such colours.
  colourAttribute(mode) {
    if (!(mode in this.colours)) {
      const d = this.decoded;
      let rgb = null;
      if (mode === 'colour' && d.colours) rgb = vertexColours(d.colours, d.vertices);
      if (mode === 'heatmap' && d.error && this.heat)
        rgb = heatColours(errorsOf(d.error, d.vertices), this.heat.lo_m, this.heat.hi_m);
      this.colours[mode] = rgb ? new BufferAttribute(rgb, 3) : null;
    }
    return this.colours[mode];
  }

  clear() {
    if (!this.object) return;
    this.scene.remove(this.object);
    this.object.geometry.dispose();
    this.material.dispose();
    this.object = null;
    this.decoded = null;
  }

  /// mode: 'shaded' | 'colour' | 'heatmap'; backFaces: draw a surface's far side too (the meshes face the
  /// cameras that saw them, so without it a room is seen into from outside its walls). Returns what the
  /// view lacks for the mode ('' when nothing).
  setMode(mode, wireframe, backFaces) {
    if (!this.object) return '';
    const attribute = mode === 'shaded' ? null : this.colourAttribute(mode);
    if (attribute) this.object.geometry.setAttribute('color', attribute);
    else this.object.geometry.deleteAttribute('color');
    this.material.vertexColors = Boolean(attribute);
    this.material.color = new Color(attribute ? 0xffffff : SHADED);
    if ('wireframe' in this.material) this.material.wireframe = wireframe;
    this.material.side = backFaces ? DoubleSide : FrontSide;
    this.material.needsUpdate = true;
    if (mode !== 'shaded' && !attribute)
      return mode === 'heatmap' ? 'no per-vertex error in this mesh: drawn grey' : 'no vertex colours: drawn grey';
    return '';
  }

  showTrajectories(on) {
    for (const l of this.lines) l.visible = on;
  }

  look(eye, target, near, far) {
    this.camera.position.set(eye[0], eye[1], eye[2]);
    this.controls.target.set(target[0], target[1], target[2]);
    this.camera.near = near;
    this.camera.far = far;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  copyCameraFrom(other) {
    this.camera.position.copy(other.camera.position);
    this.camera.quaternion.copy(other.camera.quaternion);
    this.camera.up.copy(other.camera.up);
    this.camera.near = other.camera.near;
    this.camera.far = other.camera.far;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(other.controls.target);
    this.camera.updateMatrixWorld();
  }

  /// Draws a one-triangle mesh in the copies' form (16-bit positions, 32-bit indices, Lambert) while
  /// they load: the first draw of a form compiles its shaders and, under SwiftShader, generates its
  /// rasteriser's code, which the first frame with meshes would otherwise wait for.
  warmUp(renderer) {
    const g = new BufferGeometry();
    const corners = new Uint16Array([0, 0, 0, 0, 65535, 0, 0, 0, 0, 65535, 0, 0]);
    g.setAttribute('position', new InterleavedBufferAttribute(new InterleavedBuffer(corners, 4), 3, 0, true));
    g.setIndex(new BufferAttribute(new Uint32Array([0, 1, 2]), 1));
    g.setAttribute('normal', new BufferAttribute(new Float32Array(9), 3));
    const probe = new Mesh(g, new MeshLambertMaterial());
    probe.frustumCulled = false;
    this.scene.add(probe);
    this.render(renderer);
    this.scene.remove(probe);
    g.dispose();
    probe.material.dispose();
  }

  /// The camera's aspect from the canvas's size on the page; false while it has none (not laid out).
  fitAspect() {
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    if (!w || !h) return false;
    if (this.camera.aspect !== w / h) {
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
    }
    return true;
  }

  /// Draws with the shared renderer (sharedRenderer()) and copies the picture into this view's canvas.
  render(renderer) {
    if (!this.fitAspect()) return false;
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight, ratio = renderer.getPixelRatio();
    const pw = Math.round(w * ratio), ph = Math.round(h * ratio);
    if (this.canvas.width !== pw || this.canvas.height !== ph) [this.canvas.width, this.canvas.height] = [pw, ph];
    const size = renderer.getDrawingBufferSize(new Vector2());
    if (size.x < pw || size.y < ph) renderer.setSize(Math.max(size.x / ratio, w), Math.max(size.y / ratio, h), false);
    renderer.setViewport(0, 0, w, h);
    renderer.setScissor(0, 0, w, h);
    renderer.setScissorTest(true);
    renderer.render(this.scene, this.camera);
    // WebGL's origin is the bottom left: the viewport is the buffer's bottom rows.
    const bufferHeight = renderer.domElement.height;
    this.context.drawImage(renderer.domElement, 0, bufferHeight - ph, pw, ph, 0, 0, pw, ph);
    return true;
  }

  dispose() {
    this.clear();
    for (const l of this.lines) l.geometry.dispose();
    if (this.controls) this.controls.dispose();
  }
}

let shared = null;

/// The panel's one renderer, on a canvas that is not on the page. Throws where WebGL is not available.
export function sharedRenderer() {
  if (!shared) {
    const canvas = document.createElement('canvas');
    shared = new WebGLRenderer({ canvas, antialias: false, powerPreference: 'low-power' });
    shared.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    shared.setClearColor(0xffffff);
    shared.setSize(1, 1, false);
  }
  return shared;
}
