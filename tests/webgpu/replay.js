// What the conformance harness (harness.js) and the live page (live/) share:
// the adapter at its limits, kernels built from the recorded ops, bind
// groups and read-back. Plain ES module; the live page gets a copy.

// Storage buffers may also hold an indirect dispatch's grid (PassOp.indirect).
export const BUFFER_USAGE = {
  storage: GPUBufferUsage.STORAGE | GPUBufferUsage.INDIRECT | GPUBufferUsage.COPY_DST | GPUBufferUsage.COPY_SRC,
  uniform: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST | GPUBufferUsage.COPY_SRC,
};
// One recorded dispatch: its grid, or an earlier pass's words (indirect).
export function dispatch(pass, p, buffers) {
  if (p.indirect != null) pass.dispatchWorkgroupsIndirect(buffers[p.indirect], 0);
  else pass.dispatchWorkgroups(...p.groups);
}

const BINDING_TYPE = { uniform: 'uniform', read: 'read-only-storage', read_write: 'storage' };

export async function adapterAndLimits() {
  const adapter = await navigator.gpu?.requestAdapter();
  if (!adapter) throw new Error(navigator.gpu ? 'requestAdapter() gave none' : 'no navigator.gpu');
  // Every limit at the adapter's maximum: the kernels bind up to 10 storage
  // buffers, above WebGPU's default of 8.
  const requiredLimits = {};
  for (const key in adapter.limits) requiredLimits[key] = adapter.limits[key];
  const info = adapter.info;
  const about = {
    vendor: info.vendor,
    architecture: info.architecture,
    device: info.device,
    description: info.description,
    features: [...adapter.features].sort(),
    limits: requiredLimits,
    user_agent: navigator.userAgent,
  };
  return { adapter, requiredLimits, about };
}

// A kernel's WGSL: the checked-in composed file, or the bundle's own copy
// where the case compiled other text.
const sources = new Map();
async function wgslOf(kernel, blob, base) {
  if (kernel.source_blob !== null) return new TextDecoder().decode(blob(kernel.source_blob));
  if (!sources.has(kernel.path)) {
    const response = await fetch(`${base}${kernel.path}`);
    if (!response.ok) throw new Error(`${base}${kernel.path}: HTTP ${response.status}`);
    sources.set(kernel.path, await response.text());
  }
  return sources.get(kernel.path);
}

export async function createKernel(device, kernel, blob, notes, base = '/kernels/') {
  const code = await wgslOf(kernel, blob, base);
  device.pushErrorScope('validation');
  const module = device.createShaderModule({ label: kernel.name, code });
  const info = await module.getCompilationInfo();
  for (const m of info.messages) {
    const text = `${kernel.name}:${m.lineNum}:${m.linePos}: ${m.type}: ${m.message}`;
    if (m.type === 'error') throw new Error(`Tint rejected ${text}`);
    notes.add(text);
  }
  const layout = device.createBindGroupLayout({
    label: kernel.name,
    entries: kernel.bindings.map(([binding, kind]) => ({
      binding,
      visibility: GPUShaderStage.COMPUTE,
      buffer: { type: BINDING_TYPE[kind] },
    })),
  });
  const constants = Object.fromEntries(kernel.constants);
  const pipeline = device.createComputePipeline({
    label: kernel.name,
    layout: device.createPipelineLayout({ bindGroupLayouts: [layout] }),
    compute: { module, entryPoint: kernel.entry, constants },
  });
  const error = await device.popErrorScope();
  if (error) throw new Error(`pipeline ${kernel.name}: ${error.message}`);
  return { pipeline, layout, used: new Set(kernel.bindings.map(([b]) => b)), groups: new Map() };
}

// One bind group per (kernel, buffers), made once: a pass names only
// bindings, and those the kernel does not use are dropped as on every backend.
export function bindGroup(device, kernel, bindings, buffers) {
  const used = bindings.filter(([b]) => kernel.used.has(b));
  const key = used.map(([b, id]) => `${b}:${id}`).join(',');
  if (!kernel.groups.has(key)) {
    const entries = used.map(([binding, id]) => ({ binding, resource: { buffer: buffers[id] } }));
    kernel.groups.set(key, device.createBindGroup({ layout: kernel.layout, entries }));
  }
  return kernel.groups.get(key);
}

export async function readBack(device, buffer) {
  const staging = device.createBuffer({
    size: buffer.size,
    usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST,
  });
  const encoder = device.createCommandEncoder();
  encoder.copyBufferToBuffer(buffer, 0, staging, 0, buffer.size);
  device.queue.submit([encoder.finish()]);
  await staging.mapAsync(GPUMapMode.READ);
  const bytes = new Uint8Array(staging.getMappedRange().slice(0));
  staging.destroy();
  return bytes;
}
