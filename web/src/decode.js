// The display copies beside the page (harness/report/display_mesh.hpp): each is a classic script, since a
// page opened from file:// may load <script src> but not fetch() a file. Loaded once per key, decoded with
// meshoptimizer's decoder (WebAssembly inlined in the bundle), and dequantised with the header's offsets
// and steps: the positions and errors the harness wrote, to the quantisation's step.
import { MeshoptDecoder } from 'meshoptimizer/decoder';

const loading = new Map();

export function loadScript(src, key) {
  if (!loading.has(key)) {
    loading.set(key, new Promise((resolve, reject) => {
      const store = window.rgbdReviewData || {};
      if (store[key]) return resolve(store[key]);
      const s = document.createElement('script');
      s.src = src;
      s.onload = () => {
        const record = (window.rgbdReviewData || {})[key];
        if (record) resolve(record);
        else reject(new Error(`${src} does not hold the display mesh ${key}`));
      };
      s.onerror = () => reject(new Error(`${src} not found beside the page (copy report.html with its review/ folder)`));
      document.head.appendChild(s);
    }));
  }
  return loading.get(key);
}

function bytesOf(base64) {
  const text = atob(base64);
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) out[i] = text.charCodeAt(i);
  return out;
}

/// { positions: Float32Array, colours: Uint8Array | null (RGBA), error: Float32Array | null (NaN: none),
///   indices: Uint32Array | null (a cloud) }
export async function decodeMesh(record) {
  await MeshoptDecoder.ready;
  const head = record.head;
  const bin = bytesOf(record.data);
  let at = 0;
  const take = (n) => bin.subarray(at, (at += n));
  const n = head.vertices;
  const quantised = new Uint8Array(n * 8);
  MeshoptDecoder.decodeVertexBuffer(quantised, n, 8, take(head.position.bytes));
  const q = new Uint16Array(quantised.buffer);
  const positions = new Float32Array(n * 3);
  const { offset, step } = head.position;
  for (let i = 0; i < n; i++)
    for (let k = 0; k < 3; k++) positions[i * 3 + k] = offset[k] + q[i * 4 + k] * step[k];
  let colours = null;
  if (head.colour) {
    colours = new Uint8Array(n * 4);
    MeshoptDecoder.decodeVertexBuffer(colours, n, 4, take(head.colour.bytes));
  }
  let error = null;
  if (head.error) {
    const raw = new Uint8Array(n * 4);
    MeshoptDecoder.decodeVertexBuffer(raw, n, 4, take(head.error.bytes));
    const e = new Uint16Array(raw.buffer);
    error = new Float32Array(n);
    for (let i = 0; i < n; i++) error[i] = e[i * 2] === 65535 ? NaN : head.error.lo + e[i * 2] * head.error.step;
  }
  let indices = null;
  if (head.index) {
    const raw = new Uint8Array(head.indices * 4);
    MeshoptDecoder.decodeIndexBuffer(raw, head.indices, 4, take(head.index.bytes));
    indices = new Uint32Array(raw.buffer);
  }
  return { positions, colours, error, indices };
}
