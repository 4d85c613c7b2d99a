// SPDX-License-Identifier: MIT
//
// Opens one example page in Debian's chromium, headless, with WebGL2 on SwiftShader (a CPU
// Vulkan under ANGLE), and writes the canvas the page drew as a PNG:
//   node render_page.mjs --root DIR --page PATH?QUERY --out FILE.png [--timeout SECONDS]
// DIR is served over http on 127.0.0.1 (ES modules and fetch do not work from file://); the
// page sets window.illumStatus to 'done' (and illumFrame to a PNG data URL) or 'error'.
// Every step is bounded; a failure says which step, with the page's console and errors.
import { createServer } from 'node:http';
import { readFile, writeFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import puppeteer from 'puppeteer-core';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, value, i, all) =>
    (i % 2 === 0 ? [...pairs, [value.replace(/^--/, ''), all[i + 1]]] : pairs), []));
const timeout = 1000 * Number(args.timeout ?? 60);
const chromium = process.env.ILLUM_CHROMIUM ?? '/usr/bin/chromium';
const kTypes = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript',
                 '.json': 'application/json', '.gltf': 'model/gltf+json', '.bin': 'application/octet-stream' };

function fail(step, detail) {
  console.error(`render_page: ${step} failed: ${detail}`);
  process.exit(1);
}
// The whole run is bounded, whatever hangs.
const watchdog = setTimeout(() => fail('the run', `not finished after ${timeout / 1000} s`), timeout + 15000);

const server = createServer(async (request, response) => {
  const path = normalize(decodeURIComponent(new URL(request.url, 'http://x').pathname));
  try {
    const body = await readFile(join(args.root, path));
    response.writeHead(200, { 'Content-Type': kTypes[extname(path)] ?? 'text/plain' });
    response.end(body);
  } catch {
    response.writeHead(404);
    response.end();
  }
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const url = `http://127.0.0.1:${server.address().port}/${args.page.replace(/^\//, '')}`;

let browser;
const log = [];
try {
  browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    timeout,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
           '--ignore-gpu-blocklist', '--disable-gpu-driver-bug-workarounds',
           '--force-color-profile=srgb', '--window-size=1024,768'],
  });
} catch (error) {
  fail('starting chromium', `${chromium}: ${error.message}`);
}
try {
  const page = await browser.newPage();
  page.on('console', (message) => log.push(`console.${message.type()}: ${message.text()}`));
  page.on('pageerror', (error) => log.push(`page error: ${error.message}`));
  page.on('requestfailed', (request) => log.push(`request failed: ${request.url()}`));
  page.on('response', (r) => r.status() >= 400 && log.push(`http ${r.status()}: ${r.url()}`));
  await page.goto(url, { timeout, waitUntil: 'load' });
  try {
    await page.waitForFunction('window.illumStatus !== undefined', { timeout });
  } catch {
    throw new Error(`the page did not finish drawing within ${timeout / 1000} s`);
  }
  const outcome = await page.evaluate(() => ({ status: window.illumStatus, error: window.illumError,
                                               frame: window.illumFrame, renderer: window.illumRenderer }));
  if (outcome.status !== 'done') throw new Error(`the page reported: ${outcome.error}`);
  const prefix = 'data:image/png;base64,';
  if (!outcome.frame?.startsWith(prefix)) throw new Error('the page gave no PNG');
  await writeFile(args.out, Buffer.from(outcome.frame.slice(prefix.length), 'base64'));
  console.log(`render_page: ${args.page}: WebGL renderer ${outcome.renderer}; wrote ${args.out}`);
} catch (error) {
  await browser.close().catch(() => {});
  fail(`rendering ${url}`, `${error.message}${log.length ? '\n  ' + log.join('\n  ') : ''}`);
}
await browser.close();
server.close();
clearTimeout(watchdog);
