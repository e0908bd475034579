// node run.mjs --root REPO --bundle DIR --out DIR --chromium PATH [--timeout S] [--case NAME]
// node run.mjs --site DIR --page PATH --out DIR --chromium PATH [--timeout S]
//              [--screenshot FILE --after S] [--no-webgpu]
//
// Serves the harness, kernels/out/ and the bundle (or, with --site, one
// folder: the live page) from 127.0.0.1 (WebGPU needs a secure context;
// localhost is one), opens the page in headless Chromium and writes what
// it posts under --out. Exits 0 once the page says it is done; what it
// posted is for Rust to judge. With --screenshot, it waits --after
// seconds instead, saves the page as a PNG and exits 0. --no-webgpu
// starts Chromium without WebGPU (for the page's fallback).

import { createServer } from 'node:http';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, normalize, resolve, sep } from 'node:path';
import { chromium } from 'playwright-core';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, a, i, all) => (a.startsWith('--') ? [...pairs, [a.slice(2), all[i + 1]]] : pairs), []),
);
for (const need of args.site ? ['page', 'out', 'chromium'] : ['root', 'bundle', 'out', 'chromium']) {
  if (!args[need]) {
    console.error(`run.mjs: --${need} is required`);
    process.exit(2);
  }
}
const here = resolve(import.meta.dirname);
const roots = args.site
  ? { '/': resolve(args.site) }
  : {
    '/kernels/': resolve(args.root, 'kernels/out'),
    '/bundle/': resolve(args.bundle),
    '/': here,
  };
const out = resolve(args.out);
mkdirSync(out, { recursive: true });
const TYPES = { '.js': 'text/javascript', '.html': 'text/html', '.json': 'application/json', '.wgsl': 'text/plain', '.png': 'image/png' };

let finished;
const done = new Promise((r) => { finished = r; });

// Only files under the roots, and only their plain names: the page
// is ours, but a path is still checked before it is opened.
function fileFor(url) {
  const path = decodeURIComponent(new URL(url, 'http://x').pathname);
  for (const [prefix, dir] of Object.entries(roots)) {
    if (!path.startsWith(prefix)) continue;
    const file = normalize(join(dir, path.slice(prefix.length) || 'index.html'));
    return file.startsWith(dir + sep) ? file : null;
  }
  return null;
}

const server = createServer((req, res) => {
  if (req.method === 'POST' && req.url.startsWith('/result/')) {
    const name = req.url.slice('/result/'.length);
    if (!/^[A-Za-z0-9_.-]+$/.test(name)) return res.writeHead(400).end();
    const chunks = [];
    req.on('data', (c) => chunks.push(c));
    req.on('end', () => {
      writeFileSync(join(out, name), Buffer.concat(chunks));
      res.writeHead(204).end();
      if (name === 'done.json') finished(JSON.parse(Buffer.concat(chunks)));
    });
    return;
  }
  const file = fileFor(req.url);
  try {
    const body = readFileSync(file);
    const type = TYPES[file.slice(file.lastIndexOf('.'))] ?? 'application/octet-stream';
    res.writeHead(200, { 'content-type': type, 'cache-control': 'no-store' }).end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const port = server.address().port;

// playwright gives each launch a fresh profile; the networking flags keep
// Chromium from calling out (a closed network refuses it, and it waits).
const browser = await chromium.launch({
  executablePath: args.chromium,
  headless: true,
  args: [
    '--no-sandbox',
    ...('no-webgpu' in args ? ['--disable-webgpu'] : ['--enable-unsafe-webgpu']),
    '--disable-quic',
    '--no-first-run',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    // Timestamps at full resolution (Chromium rounds them to 100 us otherwise).
    '--enable-webgpu-developer-features',
  ],
});
const timeout = Number(args.timeout ?? 600) * 1000;
let status = 1;
try {
  const page = await browser.newPage();
  page.on('console', (m) => console.log(`[page] ${m.text()}`));
  page.on('pageerror', (e) => console.log(`[page error] ${e.message}`));
  const query = args.case ? `?case=${encodeURIComponent(args.case)}` : '';
  await page.goto(`http://127.0.0.1:${port}/${args.page ?? 'index.html'}${query}`);
  if (args.screenshot) {
    await page.setViewportSize({ width: 1100, height: 900 });
    await new Promise((r) => setTimeout(r, Number(args.after ?? 30) * 1000));
    await page.screenshot({ path: resolve(args.screenshot), fullPage: true });
    finished({ ok: true });
  }
  const timer = new Promise((r) => setTimeout(() => r({ ok: false, error: `timed out after ${timeout / 1000} s` }), timeout));
  const verdict = await Promise.race([done, timer]);
  writeFileSync(join(out, 'browser.json'), JSON.stringify({ version: browser.version(), ...verdict }));
  if (!verdict.ok) console.error(`harness: ${verdict.error}`);
  status = verdict.ok ? 0 : 1;
} finally {
  await browser.close();
  server.close();
}
process.exit(status);
