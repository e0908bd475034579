// The live page: replays the probe volume recorded in live.json and
// live.bin (tests/src/webgpu/live.rs writes them) update after update
// through WebGPU, and draws the camera kernel's picture. The page's own
// parts are only the params the controls change and the camera.
//
// ?check runs the recorded settings for the recorded number of updates
// and posts each irradiance atlas and the picture, for Rust to judge
// against the recording (tests/src/webgpu/live/check.rs). ?bench=N&warmup=W
// times each dispatch of N updates and N gathers after W untimed ones with
// timestamp queries and posts them (`cargo xtask bench`'s browser column).

import { BUFFER_USAGE, adapterAndLimits, bindGroup, createKernel, dispatch, readBack } from './replay.js';

const $ = (id) => document.getElementById(id);
const query = new URLSearchParams(location.search);
const checkMode = query.has('check');
const benchMode = query.has('bench');
const posting = checkMode || benchMode;
const post = (name, body) => fetch(`/result/${name}`, { method: 'POST', body });
// As backend::groups_2d: a dispatch wider than one axis allows wraps.
const MAX_GROUPS_PER_AXIS = 65535;
const groups2d = (n) => (n <= MAX_GROUPS_PER_AXIS ? [Math.max(n, 1), 1, 1] : [MAX_GROUPS_PER_AXIS, Math.ceil(n / MAX_GROUPS_PER_AXIS), 1]);

async function loadPack() {
  const get = async (name) => {
    const response = await fetch(name);
    if (!response.ok) throw new Error(`${name}: HTTP ${response.status}`);
    return response;
  };
  const manifest = await (await get('live.json')).json();
  const bin = new Uint8Array(await (await get('live.bin')).arrayBuffer());
  const blob = (i) => {
    const [offset, length] = manifest.blobs[i];
    return bin.subarray(offset, offset + length);
  };
  return { manifest, blob };
}

// Every buffer, upload and kernel of the recording, once.
async function build(gpu, pack) {
  const requiredFeatures = gpu.adapter.features.has('timestamp-query') ? ['timestamp-query'] : [];
  const device = await gpu.adapter.requestDevice({ requiredLimits: gpu.requiredLimits, requiredFeatures });
  const buffers = [], kernels = [], notes = new Set();
  device.pushErrorScope('validation');
  for (const op of pack.manifest.setup) {
    switch (op.op) {
      case 'buffer':
        buffers[op.id] = device.createBuffer({ size: op.size, usage: BUFFER_USAGE[op.uniform ? 'uniform' : 'storage'] });
        break;
      case 'write':
        device.queue.writeBuffer(buffers[op.buffer], 0, pack.blob(op.blob));
        break;
      case 'kernel':
        kernels[op.id] = { ...(await createKernel(device, op.kernel, pack.blob, notes, 'kernels/')), name: op.kernel.name };
        break;
      default:
        throw new Error(`unexpected setup op ${op.op}`);
    }
  }
  const error = await device.popErrorScope();
  if (error) throw new Error(`setup: ${error.message}`);
  return { device, buffers, kernels, notes };
}

class Volume {
  constructor(gpu, pack) {
    Object.assign(this, gpu, { pack, m: pack.manifest });
    this.rays = this.m.params.max_rays;
    this.hysteresis = this.m.params.hysteresis_default;
    this.updates = 0;
    this.previous = null;
  }

  // One compute pass; with a `timer`, one per dispatch, each with its two
  // timestamps, resolved into the timer's buffer.
  dispatch(passes, timer = null) {
    const encoder = this.device.createCommandEncoder();
    let pass = null;
    passes.forEach((p, i) => {
      if (timer || !pass) {
        pass?.end();
        const timestampWrites = timer && { querySet: timer.set, beginningOfPassWriteIndex: 2 * i, endOfPassWriteIndex: 2 * i + 1 };
        pass = encoder.beginComputePass(timer ? { timestampWrites } : {});
      }
      const kernel = this.kernels[p.kernel];
      pass.setPipeline(kernel.pipeline);
      pass.setBindGroup(0, bindGroup(this.device, kernel, p.bindings, this.buffers));
      for (let r = 0; r < p.repeat; r++) dispatch(pass, p, this.buffers);
    });
    pass?.end();
    if (timer) encoder.resolveQuerySet(timer.set, 0, 2 * passes.length, timer.resolved, 0);
    this.device.queue.submit([encoder.finish()]);
  }

  // ProbeVolume::update's params (live.rs, page_params): this update's
  // rotation, whether it starts over, the controls' rays and hysteresis.
  paramsFor(update) {
    const P = this.m.params;
    const bytes = new Uint8Array(this.pack.blob(P.blob));
    const view = new DataView(bytes.buffer);
    const r = update % P.rotation_count;
    bytes.set(this.pack.blob(P.rotations).subarray(r * 48, r * 48 + 48), P.rotation);
    const fresh = update === 0;
    view.setUint32(P.rays_per_probe, this.rays, true);
    view.setFloat32(P.hysteresis, this.hysteresis, true);
    view.setUint32(P.first_update, fresh ? 1 : 0, true);
    view.setUint32(P.bounce, fresh ? 0 : 1, true);
    view.setUint32(P.frame, update >>> 0, true);
    return bytes;
  }

  update(timer = null) {
    this.device.queue.writeBuffer(this.buffers[this.m.params.buffer], 0, this.paramsFor(this.updates));
    const threads = this.m.params.probe_count * this.rays;
    const trace = groups2d(Math.ceil(threads / this.m.trace_workgroup));
    this.dispatch(this.m.update.map((p, i) => (i === 0 ? { ...p, groups: trace } : p)), timer);
    this.updates += 1;
  }

  // The recorded gather over its recorded points, its output reset first.
  gather(timer = null) {
    const g = this.m.gather;
    for (const [buffer, blob] of g.writes) this.device.queue.writeBuffer(this.buffers[buffer], 0, this.pack.blob(blob));
    this.dispatch(g.passes, timer);
  }

  async atlas() {
    return readBack(this.device, this.buffers[this.m.irradiance]);
  }

  // The relative L1 change of the irradiance atlas since the last call.
  async change() {
    const now = new Float32Array((await this.atlas()).buffer);
    let diff = 0, sum = 0;
    if (this.previous) {
      for (let i = 0; i < now.length; i++) {
        diff += Math.abs(now[i] - this.previous[i]);
        sum += Math.abs(now[i]);
      }
    }
    this.previous = now;
    return sum > 0 ? diff / sum : null;
  }

  async picture(cameraBytes) {
    const C = this.m.camera;
    this.device.queue.writeBuffer(this.buffers[C.uniform], 0, cameraBytes);
    this.dispatch(C.passes);
    return readBack(this.device, this.buffers[C.out]);
  }
}

// The orbit camera: CameraParams::look_at's basis, written over the
// recorded camera's bytes.
class Orbit {
  constructor(camera) {
    this.c = camera;
    const v = camera.view;
    const d = v.eye.map((e, k) => e - v.target[k]);
    this.radius = Math.hypot(...d);
    this.yaw = Math.atan2(d[0], d[2]);
    this.pitch = Math.asin(d[1] / this.radius);
    this.probes = false;
  }

  bytes(base) {
    const v = this.c.view;
    const cp = Math.cos(this.pitch);
    const eye = [cp * Math.sin(this.yaw), Math.sin(this.pitch), cp * Math.cos(this.yaw)].map((x, k) => v.target[k] + this.radius * x);
    const norm = (a) => { const l = Math.hypot(...a); return a.map((x) => x / l); };
    const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    const forward = norm(v.target.map((t, k) => t - eye[k]));
    const right = norm(cross(forward, v.up));
    const up = cross(right, forward);
    const half = Math.tan((v.fov_degrees * Math.PI) / 360);
    const aspect = v.width / v.height;
    const bytes = new Uint8Array(base);
    const view = new DataView(bytes.buffer);
    const put = (at, xs) => xs.forEach((x, k) => view.setFloat32(at + 4 * k, x, true));
    put(this.c.origin, eye);
    put(this.c.right, right.map((x) => x * half * aspect));
    put(this.c.up, up.map((x) => x * half));
    put(this.c.forward, forward);
    view.setFloat32(this.c.probe_radius_at, this.probes ? this.c.probe_radius : 0, true);
    return bytes;
  }
}

function draw(canvas, out, width, height) {
  // Five words a pixel; the fifth is RGBA8, red in the low byte.
  const rgba = new Uint8ClampedArray(width * height * 4);
  for (let i = 0; i < width * height; i++) rgba.set(out.subarray(i * 20 + 16, i * 20 + 20), i * 4);
  canvas.getContext('2d').putImageData(new ImageData(rgba, width, height), 0, 0);
}

// Check mode: the recorded settings and view; every atlas and the picture
// go back to the server that opened the page.
async function check(volume, about) {
  const times = [];
  for (let u = 0; u < volume.m.check.updates; u++) {
    const t0 = performance.now();
    volume.update();
    const atlas = await volume.atlas();
    times.push(performance.now() - t0);
    await post(`atlas-${u}.bin`, atlas);
  }
  const out = await volume.picture(volume.pack.blob(volume.m.camera.blob));
  await post('image.bin', out);
  const median = times.sort((a, b) => a - b)[times.length >> 1];
  await post('live.json', JSON.stringify({ adapter: about, ms_per_update: median, notes: [...volume.notes] }));
}

// Timestamps for up to `passes` dispatches.
function timer(device, passes) {
  const size = 16 * passes;
  return {
    set: device.createQuerySet({ type: 'timestamp', count: 2 * passes }),
    resolved: device.createBuffer({ size, usage: GPUBufferUsage.QUERY_RESOLVE | GPUBufferUsage.COPY_SRC }),
  };
}

// Nanoseconds of each of the last timed run's `count` dispatches.
async function elapsed(device, t, count) {
  const ticks = new BigInt64Array((await readBack(device, t.resolved)).buffer);
  return Array.from({ length: count }, (_, i) => Number(ticks[2 * i + 1] - ticks[2 * i]));
}

// Bench mode: the update's and the gather's dispatches, each timed.
async function bench(volume, about) {
  if (!volume.device.features.has('timestamp-query')) throw new Error('the adapter grants no timestamp-query');
  if (!volume.m.gather) throw new Error('the pack recorded no gather');
  const samples = Number(query.get('bench')), warmUp = Number(query.get('warmup') ?? 3);
  const name = (p) => volume.kernels[p.kernel].name;
  const t = timer(volume.device, Math.max(volume.m.update.length, volume.m.gather.passes.length));
  const result = { adapter: about, update: volume.m.update.map(name), gather: volume.m.gather.passes.map(name), update_ns: [], gather_ns: [] };
  for (let i = 0; i < warmUp + samples; i++) {
    volume.update(t);
    const ns = await elapsed(volume.device, t, volume.m.update.length);
    if (i >= warmUp) result.update_ns.push(ns);
  }
  for (let i = 0; i < warmUp + samples; i++) {
    volume.gather(t);
    const ns = await elapsed(volume.device, t, volume.m.gather.passes.length);
    if (i >= warmUp) result.gather_ns.push(ns);
  }
  await post('bench.json', JSON.stringify(result));
}

function controls(volume, orbit, canvas, state) {
  const h = $('hysteresis'), hv = $('hysteresis-value'), rays = $('rays');
  h.value = volume.hysteresis;
  hv.textContent = volume.hysteresis.toFixed(2);
  h.oninput = () => { volume.hysteresis = Number(h.value); hv.textContent = volume.hysteresis.toFixed(2); };
  const P = volume.m.params;
  for (let r = P.max_rays; r > P.fixed_rays; r >>= 1) rays.add(new Option(String(r), String(r)));
  rays.value = String(volume.rays);
  rays.onchange = () => { volume.rays = Number(rays.value); };
  $('probes').onchange = (e) => { orbit.probes = e.target.checked; state.moved = true; };
  $('restart').onclick = () => { volume.updates = 0; volume.previous = null; state.history = []; };
  $('pause').onclick = (e) => { state.paused = !state.paused; e.target.textContent = state.paused ? 'resume' : 'pause'; };
  let drag = null;
  canvas.onpointerdown = (e) => { drag = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); };
  canvas.onpointerup = () => { drag = null; };
  canvas.onpointermove = (e) => {
    if (!drag) return;
    orbit.yaw -= 0.01 * (e.clientX - drag[0]);
    orbit.pitch = Math.max(-1.4, Math.min(1.4, orbit.pitch + 0.01 * (e.clientY - drag[1])));
    drag = [e.clientX, e.clientY];
    state.moved = true;
  };
  canvas.onwheel = (e) => { e.preventDefault(); orbit.radius *= Math.exp(0.001 * e.deltaY); state.moved = true; };
}

// The atlas's change per update on a log scale, 1e-4 to 1: a line that
// falls and then flattens at the noise of one update is a converged volume.
function plot(canvas, history) {
  const g = canvas.getContext('2d'), w = canvas.width, h = canvas.height;
  g.clearRect(0, 0, w, h);
  g.strokeStyle = '#444';
  for (let d = 0; d <= 4; d++) {
    g.beginPath();
    g.moveTo(0, (d * h) / 4);
    g.lineTo(w, (d * h) / 4);
    g.stroke();
  }
  // At least 64 updates across, at most one per pixel.
  const shown = history.slice(-w);
  const step = w / Math.max(shown.length - 1, 63);
  g.strokeStyle = '#8cf';
  g.beginPath();
  shown.forEach((c, i) => {
    const y = Math.min(h, Math.max(0, (-Math.log10(Math.max(c, 1e-4)) * h) / 4));
    i ? g.lineTo(i * step, y) : g.moveTo(0, y);
  });
  g.stroke();
}

async function live(volume, adapterName) {
  const C = volume.m.camera, v = C.view;
  const canvas = $('view');
  canvas.width = v.width;
  canvas.height = v.height;
  const orbit = new Orbit(C);
  orbit.probes = $('probes').checked = new URLSearchParams(location.search).has('probes');
  const state = { paused: false, moved: true, ms: null, cameraMs: null, since: 0, history: [] };
  controls(volume, orbit, canvas, state);
  const base = volume.pack.blob(C.blob);
  const ema = (old, x) => (old === null ? x : 0.8 * old + 0.2 * x);
  for (;;) {
    if (!state.paused) {
      const t0 = performance.now();
      volume.update();
      await volume.device.queue.onSubmittedWorkDone();
      state.ms = ema(state.ms, performance.now() - t0);
      state.since += 1;
      const change = await volume.change();
      if (change !== null) state.history.push(change);
    }
    // A picture once the updates since the last took as long as one
    // picture does: a slow device (SwiftShader) spends half its time on
    // each, a fast one draws every update.
    if (state.moved || (!state.paused && state.since * state.ms >= (state.cameraMs ?? 0))) {
      const t0 = performance.now();
      draw(canvas, await volume.picture(orbit.bytes(base)), v.width, v.height);
      state.cameraMs = ema(state.cameraMs, performance.now() - t0);
      state.moved = false;
      state.since = 0;
    }
    const last = state.history.at(-1);
    $('stats').textContent = [
      `${volume.m.scene}: ${volume.m.params.probe_count} probes x ${volume.rays} rays on ${adapterName}`,
      `update ${volume.updates}: ${state.ms?.toFixed(1) ?? '-'} ms per update, ${state.cameraMs?.toFixed(1) ?? '-'} ms per picture (wall, to the queue's end)`,
      `irradiance change at the last update: ${last === undefined ? '-' : (100 * last).toFixed(3) + '%'} (plotted below, 1e-4 to 1)`,
    ].join('\n');
    plot($('history'), state.history);
    await new Promise(requestAnimationFrame);
  }
}

// The reason and the demo's static pictures; in check mode also posted,
// for the suite to see what a browser without WebGPU is shown.
function fallback(reason) {
  $('reason').textContent = reason;
  // Loaded only now: a page with WebGPU never asks for them.
  const images = [...document.querySelectorAll('#fallback img')];
  for (const img of images) img.src = img.dataset.src;
  $('fallback').hidden = false;
  $('live').hidden = true;
  if (!posting) return Promise.resolve();
  const shown = { reason, images: images.map((img) => img.dataset.src), visible: $('fallback').checkVisibility() };
  return post('fallback.json', JSON.stringify(shown));
}

async function main() {
  if (!navigator.gpu) {
    await fallback('This browser has no WebGPU (navigator.gpu is missing).');
    if (posting) throw new Error('no navigator.gpu');
    return;
  }
  const pack = await loadPack();
  $('title').textContent = `ddgi live: ${pack.manifest.scene}`;
  const gpu = await adapterAndLimits();
  const volume = new Volume(await build(gpu, pack), pack);
  volume.device.lost.then((l) => fallback(`The WebGPU device was lost: ${l.message}`));
  if (checkMode) return check(volume, gpu.about);
  if (benchMode) return bench(volume, gpu.about);
  $('live').hidden = false;
  const name = gpu.about.description || gpu.about.device || gpu.about.vendor || 'WebGPU';
  return live(volume, name);
}

main().then(
  () => posting && post('done.json', JSON.stringify({ ok: true })),
  async (e) => {
    if ($('fallback').hidden) await fallback(`WebGPU could not run the volume: ${e.message ?? e}`);
    if (posting) await post('done.json', JSON.stringify({ ok: false, error: String(e.stack ?? e) }));
  },
);
