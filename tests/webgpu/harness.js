// Replays the conformance bundle (tests/src/webgpu/bundle.rs writes it)
// through WebGPU, case by case, and posts what each read returned. It
// judges nothing: Rust replays each case against these reads and compares
// them with the CPU twin by the same code as every other row.

import { BUFFER_USAGE, adapterAndLimits, bindGroup, createKernel, dispatch, readBack } from './replay.js';

const post = (name, body) => fetch(`/result/${name}`, { method: 'POST', body });
const log = (line) => console.log(line);

function sameBytes(a, b) {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

// One device for every case, so a pipeline is compiled once per kernel and
// constants (SwiftShader takes seconds for the trace kernel); a new one
// after a loss.
let shared = null;
async function deviceFor(gpu) {
  if (shared && shared.lost === null) return shared;
  // An adapter makes one device: a fresh one for each.
  const adapter = shared ? await navigator.gpu.requestAdapter() : gpu.adapter;
  const device = await adapter.requestDevice({ requiredLimits: gpu.requiredLimits });
  shared = { device, lost: null, pipelines: new Map() };
  const mine = shared;
  device.lost.then((l) => { mine.lost = l.message; });
  return shared;
}

// Runs one case's ops; stops at its first error (the op index says where,
// so Rust fails the case at that call).
async function runCase(gpu, c, blob) {
  const state = await deviceFor(gpu);
  const device = state.device;
  const buffers = [], kernels = [], reads = [], notes = new Set();
  const result = { name: c.name, error: null, reads: [], naga_differs: [], notes: [] };
  let opIndex = 0;
  const scopes = ['validation', 'out-of-memory', 'internal'];
  const openScopes = () => scopes.forEach((s) => device.pushErrorScope(s));
  const closeScopes = async () => {
    const errors = [];
    for (const _ of scopes) {
      const e = await device.popErrorScope();
      if (e) errors.push(e.message);
    }
    if (state.lost !== null) errors.push(`device lost: ${state.lost}`);
    if (errors.length) throw new Error(errors.join(' | '));
  };
  openScopes();
  try {
    for (; opIndex < c.ops.length; opIndex++) {
      const op = c.ops[opIndex];
      switch (op.op) {
        case 'buffer':
          buffers[op.id] = device.createBuffer({ size: op.size, usage: BUFFER_USAGE[op.uniform ? 'uniform' : 'storage'] });
          break;
        case 'write':
          device.queue.writeBuffer(buffers[op.buffer], 0, blob(op.blob));
          break;
        case 'write_read':
          device.queue.writeBuffer(buffers[op.buffer], 0, reads[op.read]);
          break;
        case 'kernel': {
          const key = JSON.stringify(op.kernel);
          if (!state.pipelines.has(key)) {
            state.pipelines.set(key, await createKernel(device, op.kernel, blob, notes));
          }
          // Bind groups name this case's buffers: a fresh map per case.
          kernels[op.id] = { ...state.pipelines.get(key), groups: new Map() };
          break;
        }
        case 'run':
          for (let t = 0; t < op.times; t++) {
            const encoder = device.createCommandEncoder();
            const pass = encoder.beginComputePass();
            for (const p of op.passes) {
              const kernel = kernels[p.kernel];
              pass.setPipeline(kernel.pipeline);
              pass.setBindGroup(0, bindGroup(device, kernel, p.bindings, buffers));
              for (let r = 0; r < p.repeat; r++) dispatch(pass, p, buffers);
            }
            pass.end();
            device.queue.submit([encoder.finish()]);
          }
          break;
        case 'read': {
          const bytes = await readBack(device, buffers[op.buffer]);
          await closeScopes();
          openScopes();
          reads.push(bytes);
          result.naga_differs.push(!sameBytes(bytes, blob(op.expected)));
          break;
        }
        default:
          throw new Error(`unknown op ${op.op}`);
      }
    }
    await closeScopes();
  } catch (e) {
    result.error = { op: opIndex, message: String(e.message ?? e) };
    // Its error scopes are left unbalanced: the next case starts afresh.
    state.device.destroy();
    state.lost = 'destroyed after an error';
  }
  result.reads = reads.map((r) => r.length);
  result.notes = [...notes];
  for (const b of buffers) b?.destroy();
  return { result, reads };
}

async function main() {
  const manifest = await (await fetch('/bundle/bundle.json')).json();
  const bin = new Uint8Array(await (await fetch('/bundle/bundle.bin')).arrayBuffer());
  const blob = (i) => {
    const [offset, length] = manifest.blobs[i];
    return bin.subarray(offset, offset + length);
  };
  const gpu = await adapterAndLimits();
  await post('adapter.json', JSON.stringify(gpu.about));
  const only = new URLSearchParams(location.search).get('case');
  for (const c of manifest.cases) {
    if (only && c.name !== only) continue;
    const t0 = performance.now();
    const { result, reads } = await runCase(gpu, c, blob);
    result.ms = performance.now() - t0;
    const total = reads.reduce((n, r) => n + r.length, 0);
    const all = new Uint8Array(total);
    let at = 0;
    for (const r of reads) { all.set(r, at); at += r.length; }
    await post(`${c.name}.bin`, all);
    await post(`${c.name}.json`, JSON.stringify(result));
    const differs = result.naga_differs.filter(Boolean).length;
    log(`case ${c.name}: ${result.ms.toFixed(0)} ms, ${reads.length} reads (${differs} differ from naga's bits)${result.error ? `, error at op ${result.error.op}: ${result.error.message}` : ''}`);
  }
}

main().then(
  () => post('done.json', JSON.stringify({ ok: true })),
  (e) => post('done.json', JSON.stringify({ ok: false, error: String(e.stack ?? e) })),
);
