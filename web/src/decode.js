// The display copies beside the page (harness/report/display_mesh.hpp): each is a classic script, since a
// page opened from file:// may load <script src> but not fetch() a file. Loaded once per key, decoded with
// meshoptimizer's decoder (WebAssembly inlined in the bundle). The positions stay 16-bit (the view scales
// them on the GPU by the header's offsets and steps: the positions the harness wrote, to the quantisation's
// step), which halves what is uploaded and spares a pass over every vertex before the first frame.
import { MeshoptDecoder } from 'meshoptimizer/decoder';

const loading = new Map();

export function loadScript(src, key) {
  if (!loading.has(key)) {
    loading.set(key, new Promise((resolve, reject) => {
      const store = window.rgbdReviewData || {};
      if (store[key]) return resolve(store[key]);
      // The page's <head> may have started it already (async, data-review-key): wait for that one.
      const started = document.querySelector(`script[data-review-key="${key}"]`);
      const s = started && !started.dataset.failed ? started : document.createElement('script');
      if (s !== started) s.src = src;
      s.onload = () => {
        const record = (window.rgbdReviewData || {})[key];
        if (record) resolve(record);
        else reject(new Error(`${src} does not hold the display mesh ${key}`));
      };
      const missing = `${src} not found beside the page (copy report.html with its review/ folder)`;
      s.onerror = () => reject(new Error(missing));
      if (s !== started) document.head.appendChild(s);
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

/// The streams as the harness quantised them, decoded but not converted (the view converts what a mode needs,
/// when it needs it): { vertices, quantised: Uint16Array (x y z and padding per vertex), offset, step,
/// colours: Uint8Array RGBA | null, error: { codes: Uint16Array (code and padding per vertex; 65535: none),
/// lo, step } | null, indices: Uint32Array | null (a cloud) }.
export async function decodeMesh(record) {
  await MeshoptDecoder.ready;
  const head = record.head;
  const bin = bytesOf(record.data);
  let at = 0;
  const take = (n) => bin.subarray(at, (at += n));
  const n = head.vertices;
  const decode = (bytes, size) => {
    const out = new Uint8Array(n * size);
    MeshoptDecoder.decodeVertexBuffer(out, n, size, take(bytes));
    return out;
  };
  const quantised = new Uint16Array(decode(head.position.bytes, 8).buffer);
  const colours = head.colour ? decode(head.colour.bytes, 4) : null;
  const error = head.error
    ? { codes: new Uint16Array(decode(head.error.bytes, 4).buffer), lo: head.error.lo, step: head.error.step }
    : null;
  let indices = null;
  if (head.index) {
    const raw = new Uint8Array(head.indices * 4);
    MeshoptDecoder.decodeIndexBuffer(raw, head.indices, 4, take(head.index.bytes));
    indices = new Uint32Array(raw.buffer);
  }
  return { vertices: n, quantised, offset: head.position.offset, step: head.position.step, colours, error, indices };
}

/// Errors [m] from their codes (NaN: none at that vertex).
export function errorsOf(error, n) {
  const out = new Float32Array(n);
  for (let i = 0; i < n; i++) out[i] = error.codes[i * 2] === 65535 ? NaN : error.lo + error.codes[i * 2] * error.step;
  return out;
}
