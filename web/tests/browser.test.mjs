// Browser test of the built page: serves web/dist with `vite preview`, drives it in headless
// Chromium (playwright-core, system /usr/bin/chromium) and checks planning, playback,
// rendering and error handling.
//
// Needs: `npm run build` done (web/dist, which includes generated/modus.*, public/mocap and
// public/scenes). Run: `npm run test:browser` in web/. Writes <repo>/build/browser/demo.png.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, writeFileSync, readdirSync } from 'node:fs';
import { createServer } from 'node:net';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { preview } from 'vite';
import { chromium } from 'playwright-core';
import { pngStats } from './png-stats.mjs';

const webDir = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const repoDir = resolve(webDir, '..');
const distDir = join(webDir, 'dist');
const shotDir = join(repoDir, 'build', 'browser');

const STARTUP_MS = 60_000;
const PLAN_MS = 30_000; // the page plans with a 10 s limit

/** Rejects if `promise` takes longer than `ms`, so a stuck page never hangs the run. */
function withTimeout(promise, ms, what) {
  let timer;
  return Promise.race([
    promise,
    new Promise((_, reject) => { timer = setTimeout(() => reject(new Error(`${what}: no answer after ${ms} ms`)), ms); }),
  ]).finally(() => clearTimeout(timer));
}

/** A TCP port that was free a moment ago on 127.0.0.1. */
function freePort() {
  return new Promise((resolvePort, reject) => {
    const server = createServer();
    server.unref();
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = /** @type {import('node:net').AddressInfo} */ (server.address());
      server.close(() => resolvePort(port));
    });
  });
}

describe('Modus page in headless Chromium', { timeout: 120_000 }, () => {
  /** @type {import('vite').PreviewServer | undefined} */
  let server;
  /** @type {import('playwright-core').Browser | undefined} */
  let browser;
  /** @type {import('playwright-core').Page} */
  let page;
  const consoleErrors = [];
  const pageErrors = [];

  const status = () => page.locator('[data-testid="status"]').textContent();

  /** Waits until the status is `wanted` or an error, and returns it. */
  async function waitForStatus(wanted, timeout) {
    const handle = await page.waitForFunction((w) => {
      const text = document.querySelector('[data-testid="status"]')?.textContent ?? '';
      return (text === w || text.startsWith('error')) && text;
    }, wanted, { timeout });
    return handle.jsonValue();
  }

  /** Runs window.modus.plan in the page; returns {summary} or {error}. */
  function plan(x, z) {
    return withTimeout(page.evaluate(async ([gx, gz]) => {
      try {
        return { summary: await window.modus.plan({ x: gx, z: gz }) };
      } catch (err) {
        return { error: String(err?.message ?? err) };
      }
    }, [x, z]), PLAN_MS, `plan(${x}, ${z})`);
  }

  function setScene(name) {
    return withTimeout(page.evaluate((n) => window.modus.setScene(n), name), STARTUP_MS, `setScene(${name})`);
  }

  function sceneJson(name) {
    return page.evaluate(async (n) => (await fetch(`scenes/${n}.json`)).json(), name);
  }

  async function assertPlansAndPlays(x, z) {
    const { summary, error } = await plan(x, z);
    assert.equal(error, undefined, `plan(${x}, ${z}) failed: ${error}`);
    assert.equal(summary.success, true, `plan(${x}, ${z}) did not succeed: ${summary.reason}`);
    assert.equal(summary.collisions, 0, 'planned motion collides');
    assert.ok(summary.frames > 0, 'planned motion has no frames');
    assert.equal(await waitForStatus('playing', 5_000), 'playing');
    return summary;
  }

  before(async () => {
    assert.ok(existsSync(join(distDir, 'index.html')), `${distDir} is missing: run \`npm run build\` in web/ first`);
    const port = await freePort();
    server = await preview({
      root: webDir,
      configFile: join(webDir, 'vite.config.js'),
      logLevel: 'warn',
      preview: { host: '127.0.0.1', port, strictPort: true, open: false },
    });
    // Launch recipe of toolchain.md §4.
    browser = await chromium.launch({
      executablePath: '/usr/bin/chromium',
      headless: true,
      args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-quic',
        '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    });
    page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    page.setDefaultTimeout(30_000);
    page.on('console', (msg) => { if (msg.type() === 'error') consoleErrors.push(msg.text()); });
    page.on('pageerror', (err) => pageErrors.push(String(err?.stack ?? err)));
    await page.goto(`http://127.0.0.1:${port}/`, { waitUntil: 'load' });
  });

  after(async () => {
    try {
      await browser?.close();
    } finally {
      await server?.close();
    }
  });

  test('starts up: status becomes ready', async () => {
    assert.equal(await waitForStatus('ready', STARTUP_MS), 'ready');
    assert.equal(await page.evaluate(() => window.crossOriginIsolated), true, 'COOP/COEP headers missing');
    assert.deepEqual(await page.evaluate(() => window.modus.scenes), ['corridor', 'obstacles']);
  });

  test('corridor: plans to the scene goal and plays', async () => {
    await setScene('corridor');
    assert.equal(await status(), 'ready');
    const scene = await sceneJson('corridor');
    await assertPlansAndPlays(...scene.goal.position);
  });

  test('obstacles: plans to the scene goal, plays and renders', async () => {
    await setScene('obstacles');
    const scene = await sceneJson('obstacles');
    await assertPlansAndPlays(...scene.goal.position);
    await page.waitForTimeout(1_000);
    assert.equal(await status(), 'playing', 'playback stopped');

    // One viewport screenshot (an element screenshot of a WebGL canvas is slow in software
    // rendering); measure it only where no panel or bar covers the canvas.
    const shot = await page.screenshot();
    mkdirSync(shotDir, { recursive: true });
    writeFileSync(join(shotDir, 'demo.png'), shot);
    const free = await page.evaluate(() => {
      const panel = document.querySelector('.panel').getBoundingClientRect();
      const bar = document.querySelector('.playbar').getBoundingClientRect();
      return { x: panel.right + 8, y: 8, width: window.innerWidth - panel.right - 16, height: bar.top - 16 };
    });
    const stats = pngStats(shot, free);
    assert.ok(stats.stddev > 8 && stats.colours > 50, `canvas looks blank: ${JSON.stringify(stats)}`);
  });

  test('clicking the floor sets the goal and plans', async () => {
    // Screen position of a free floor point of the obstacles scene.
    const [x, y] = await page.evaluate(() => {
      const { viewer } = window.modus.app;
      const p = viewer.camera.position.clone().set(7, 0, 2).project(viewer.camera);
      const rect = viewer.renderer.domElement.getBoundingClientRect();
      return [rect.left + ((p.x + 1) / 2) * rect.width, rect.top + ((1 - p.y) / 2) * rect.height];
    });
    await page.mouse.click(x, y);
    // The goal marker moves when the click's plan starts (status is then planning or later).
    await page.waitForFunction(() => Math.abs(window.modus.app.sceneView.goalPosition().x - 7) < 0.1, null,
      { timeout: 5_000 });
    assert.equal(await waitForStatus('playing', PLAN_MS), 'playing');
    const goal = await page.evaluate(() => window.modus.app.sceneView.goalPosition());
    assert.ok(Math.hypot(goal.x - 7, goal.z - 2) < 0.05, `goal set to ${JSON.stringify(goal)}`);
  });

  test('bad goals show an error and the page keeps working', async () => {
    const scene = await sceneJson('obstacles');
    const box = scene.boxes[0];
    for (const [x, z] of [box.center, [50, 50]]) {
      const result = await plan(x, z);
      if (result.summary) assert.equal(result.summary.success, false, `goal (${x}, ${z}) should fail`);
      const text = await status();
      assert.match(text, /^error: \S/, `status after a bad goal (${x}, ${z})`);
      assert.ok(await page.locator('#banner').isVisible(), 'error banner not shown');
    }
    await assertPlansAndPlays(...scene.goal.position);
    assert.ok(await page.locator('#banner').isHidden(), 'error banner still shown after a good plan');
  });

  test('BVH files: a broken file is rejected, then the files input rebuilds the database', async () => {
    const rejected = await withTimeout(page.evaluate(async () => {
      try {
        await window.modus.loadClips([{ name: 'broken', text: 'HIERARCHY\nROOT Hips\n{\n' }]);
        return null;
      } catch (err) {
        return String(err?.message ?? err);
      }
    }), STARTUP_MS, 'loadClips(broken)');
    assert.ok(rejected, 'a broken BVH was accepted');
    assert.match(await status(), /^error: \S/);

    // The UI path: pick the default clips with the file input (a new database and mannequin).
    const mocapDir = join(distDir, 'mocap');
    const files = readdirSync(mocapDir).filter((f) => f.endsWith('.bvh')).map((f) => join(mocapDir, f));
    assert.ok(files.length > 0, `no .bvh files in ${mocapDir}`);
    await page.setInputFiles('#bvh-input', files);
    assert.equal(await waitForStatus('ready', STARTUP_MS), 'ready');
    assert.match(await page.locator('#database').textContent(), new RegExp(`${files.length} files`));

    const scene = await sceneJson('obstacles');
    await assertPlansAndPlays(...scene.goal.position);
  });

  test('no console errors and no page errors', () => {
    assert.deepEqual(pageErrors, [], 'page errors');
    assert.deepEqual(consoleErrors, [], 'console errors');
  });
});
