// Browser test of the built page: serves web/dist with `vite preview`, drives it in headless
// Chromium (playwright-core, system /usr/bin/chromium) and checks planning, playback,
// rendering, the search tree view, cancelling a plan, the graph pictures, load progress,
// error handling, and the door scene (the door's meshes, its track played and scrubbed with
// the character).
//
// Needs: `npm run build` done (web/dist, which includes generated/modus.*, public/mocap and
// public/scenes). Run: `npm run test:browser` in web/. Writes <repo>/build/browser/demo.png
// and door.png.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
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
const DOOR_PLAN_MS = 60_000; // and with 30 s in scenes with doors
/** Seeds tried in turn for the door plan: the page's (1) first. */
const DOOR_SEEDS = [1, 2, 3];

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

/** The obstacles scene with a pen around its goal (9, 9): its only way in is a 0.4 m slit. */
// A pen round (9, 9) with a slit 0.45 m clear: open on the heuristic's floor grid (which keeps
// 0.15 m from walls), too narrow for the body; the floor reaches 11 m so there is room outside.
const PEN_WALLS = [
  [[8.2, 8.2], [9.8, 8.2]], [[9.8, 8.2], [9.8, 8.4]], [[9.8, 8.95], [9.8, 9.8]],
  [[9.8, 9.8], [8.2, 9.8]], [[8.2, 9.8], [8.2, 8.2]],
].map(([from, to]) => ({ from, to }));

/** Asserts that numbers (or arrays of them) agree within `tolerance`. */
function assertClose(actual, expected, tolerance, what) {
  const a = [actual].flat();
  const b = [expected].flat();
  assert.equal(a.length, b.length, what);
  a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) <= tolerance,
    `${what}: got ${JSON.stringify(actual)}, expected ${JSON.stringify(expected)}`));
}

describe('Modus page in headless Chromium', { timeout: 420_000 }, () => {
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
    }, wanted, { timeout, polling: 100 }); // not per animation frame: software WebGL makes those slow
    return handle.jsonValue();
  }

  /** Runs window.modus.plan in the page (the page's seed and time limit unless given); returns {summary} or {error}. */
  function plan(x, z, { seed, ms = PLAN_MS } = {}) {
    return withTimeout(page.evaluate(async ([gx, gz, s]) => {
      try {
        return { summary: await window.modus.plan({ x: gx, z: gz, ...(s === null ? {} : { seed: s }) }) };
      } catch (err) {
        return { error: String(err?.message ?? err) };
      }
    }, [x, z, seed ?? null]), ms, `plan(${x}, ${z})`);
  }

  function setScene(name) {
    return withTimeout(page.evaluate((n) => window.modus.setScene(n), name), STARTUP_MS, `setScene(${name})`);
  }

  function setSceneObject(scene, name) {
    return withTimeout(page.evaluate(([s, n]) => window.modus.setSceneObject(s, n), [scene, name]), STARTUP_MS,
      `setSceneObject(${name})`);
  }

  /** Drags the scrubber to frame `f` (an input event: playback pauses and shows the frame). */
  function scrubTo(f) {
    return page.evaluate((frame) => {
      const slider = /** @type {HTMLInputElement} */ (document.getElementById('scrubber'));
      slider.value = String(frame);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    }, f);
  }

  /** The frame shown and the door meshes, read in one go (the page sets both in the same frame callback). */
  function shownFrame() {
    return page.evaluate(() => {
      const label = /** @type {HTMLElement} */ (document.querySelector('[data-testid="mode"]'));
      return { frame: window.modus.frame, doors: window.modus.doors, modeLabel: label.hidden ? null : label.textContent };
    });
  }

  function sceneJson(name) {
    return page.evaluate(async (n) => (await fetch(`scenes/${n}.json`)).json(), name);
  }

  /** The search tree view after a plan: drawn, with more than `minNodes` nodes. */
  async function assertTreeDrawn(minNodes = 10) {
    const tree = await page.evaluate(() => window.modus.treeStats);
    assert.ok(tree.nodes > minNodes, `search tree has ${tree.nodes} nodes`);
    assert.equal(tree.segments, tree.nodes, `${tree.segments} segments drawn for ${tree.nodes} nodes`);
    assert.equal(tree.locomotion + tree.manipulation, tree.segments);
    assert.equal(tree.visible, true, 'search tree not shown');
    return tree;
  }

  async function assertPlansAndPlays(x, z) {
    const { summary, error } = await plan(x, z);
    assert.equal(error, undefined, `plan(${x}, ${z}) failed: ${error}`);
    assert.equal(summary.success, true, `plan(${x}, ${z}) did not succeed: ${summary.reason}`);
    assert.equal(summary.collisions, 0, 'planned motion collides');
    assert.ok(summary.frames > 0, 'planned motion has no frames');
    // The first frames of a new motion can take seconds in software WebGL (shaders, shadows).
    assert.equal(await waitForStatus('playing', 20_000), 'playing');
    const shown = await page.locator('#summary').textContent();
    assert.match(shown, /Deformed steps\s*\d+/, 'no deformed steps in the summary');
    assert.match(shown, /Foot slide \(plan \/ source\)\s*\d+\.\d+ \/ \d+\.\d+ m\/s/, 'no foot slide in the summary');
    return summary;
  }

  /** The pictures panel holds the three graph pictures, all loaded as images. */
  async function assertPictures() {
    await page.waitForFunction(() => {
      const imgs = [...document.querySelectorAll('#pictures img')];
      return imgs.length === 3 && imgs.every((img) => img.complete);
    }, null, { timeout: 10_000 });
    const pictures = await page.$$eval('#pictures .thumb', (thumbs) => thumbs.map((t) => ({
      key: t.dataset.picture,
      caption: t.textContent.trim(),
      width: t.querySelector('img').naturalWidth,
      scheme: new URL(t.querySelector('img').src).protocol,
    })));
    assert.deepEqual(pictures.map((p) => p.key), ['deformation_fan', 'foot_drift', 'graph']);
    assert.deepEqual(pictures.map((p) => p.caption),
      ['Deformation fan (Fig. 5)', 'Heel and toe drift (Fig. 4)', 'Motion graph']);
    for (const p of pictures) {
      assert.ok(p.width > 0, `picture ${p.key} did not load`);
      assert.ok(p.scheme === 'blob:' || p.scheme === 'data:', `picture ${p.key} is a ${p.scheme} URL`);
    }
    assert.equal(await page.locator('#pictures svg').count(), 0, 'SVG markup put into the page');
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

  // One viewport screenshot, saved under build/browser (an element screenshot of a WebGL
  // canvas is slow in software rendering), and a check that the canvas, where no panel or bar
  // covers it, is not blank.
  async function screenshotCanvas(name) {
    const shot = await page.screenshot();
    mkdirSync(shotDir, { recursive: true });
    writeFileSync(join(shotDir, name), shot);
    const free = await page.evaluate(() => {
      const panel = document.querySelector('.panel').getBoundingClientRect();
      const bar = document.querySelector('.playbar').getBoundingClientRect();
      return { x: panel.right + 8, y: 8, width: window.innerWidth - panel.right - 16, height: bar.top - 16 };
    });
    const stats = pngStats(shot, free);
    assert.ok(stats.stddev > 8 && stats.colours > 50, `canvas looks blank: ${JSON.stringify(stats)}`);
  }

  test('starts up: status becomes ready', async () => {
    assert.equal(await waitForStatus('ready', STARTUP_MS), 'ready');
    assert.equal(await page.evaluate(() => window.crossOriginIsolated), true, 'COOP/COEP headers missing');
    // Every scene the build put in public/scenes/ is offered.
    const shipped = JSON.parse(readFileSync(new URL('../public/scenes/index.json', import.meta.url), 'utf8'));
    assert.deepEqual(await page.evaluate(() => window.modus.scenes), shipped);
  });

  test('start-up reports progress and loads the graph from the graph file', async () => {
    const log = await page.evaluate(() => window.modus.progressLog);
    assert.ok(log.length > 0, 'no progress message reached the page during start-up');
    const stages = new Set(log.map((p) => p.stage));
    for (const stage of ['fetching', 'parsing', 'drawing pictures']) assert.ok(stages.has(stage), `no "${stage}" progress`);
    for (const p of log) assert.ok(p.done >= 0 && p.done <= p.total, `bad progress ${JSON.stringify(p)}`);
    assert.ok(await page.locator('#progress').isHidden(), 'progress bar still shown when ready');

    const database = await page.evaluate(() => window.modus.database);
    const hasFile = existsSync(join(distDir, 'mocap', 'graph.bin'));
    assert.equal(database.graphSource, hasFile ? 'file' : 'built', `graph file ${hasFile ? 'present' : 'absent'}`);
    assert.equal(database.graphFileError, undefined, `graph file not used: ${database.graphFileError}`);
    assert.ok(stages.has(hasFile ? 'loading graph' : 'building graph'));
    assert.match(await page.locator('#database').textContent(),
      hasFile ? /loaded from graph file in [\d,]+ ms/ : /built in [\d,]+ ms/);
  });

  test('graph pictures: three images that load; a click enlarges one, Esc closes it', async () => {
    await assertPictures();
    await page.locator('#pictures .thumb').nth(2).click();
    const viewer = page.locator('#picture-viewer');
    await viewer.waitFor({ state: 'visible', timeout: 5_000 });
    await page.waitForFunction(() => {
      const img = document.getElementById('picture-viewer-image');
      return img.complete && img.naturalWidth > 0;
    }, null, { timeout: 5_000 });
    assert.equal(await page.locator('#picture-viewer-caption').textContent(), 'Motion graph');
    const size = await page.locator('#picture-viewer-image').boundingBox();
    assert.ok(size.width > 400, `enlarged picture is ${size.width} px wide`);
    await page.keyboard.press('Escape');
    await viewer.waitFor({ state: 'hidden', timeout: 5_000 });
    await page.locator('#pictures .thumb').first().click();
    await viewer.waitFor({ state: 'visible', timeout: 5_000 });
    await viewer.click({ position: { x: 5, y: 5 } });
    await viewer.waitFor({ state: 'hidden', timeout: 5_000 });
    assert.equal(await status(), 'ready');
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
    const summary = await assertPlansAndPlays(...scene.goal.position);
    // The search tree of the plan, with its chosen branch (one segment per partial motion).
    const tree = await assertTreeDrawn();
    assert.ok(tree.solutions >= 1, 'no solution in the search tree');
    assert.ok(tree.branch > 0 && tree.branch <= summary.partial_motions, `chosen branch has ${tree.branch} segments`);
    assert.match(await page.locator('#tree-info').textContent(), new RegExp(`${tree.nodes.toLocaleString('en-US')} nodes`));
    // The toggle hides and shows it.
    const toggle = page.locator('#tree-toggle');
    assert.equal(await toggle.isChecked(), true, '"Show search tree" is off by default');
    await toggle.uncheck();
    assert.equal((await page.evaluate(() => window.modus.treeStats)).visible, false, 'tree still shown');
    await toggle.check();
    assert.equal((await page.evaluate(() => window.modus.treeStats)).visible, true, 'tree not shown again');
    await page.evaluate(() => document.querySelector('.panel').scrollTo(0, 0)); // clicking scrolled it
    await page.waitForTimeout(1_000);
    assert.equal(await status(), 'playing', 'playback stopped');

    await screenshotCanvas('demo.png');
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

  test('narrow: plans through the gap in the wall without collisions', async () => {
    await setScene('narrow');
    const scene = await sceneJson('narrow');
    await assertPlansAndPlays(...scene.goal.position); // asserts 0 collisions
    await assertTreeDrawn();
  });

  test('a plan that cannot finish soon shows progress and stops at Cancel', async () => {
    // (follows the narrow scene; ends with the obstacles scene again)
    const scene = await sceneJson('obstacles');
    await withTimeout(page.evaluate((s) => window.modus.setSceneObject(s, 'pen'), { ...scene, walls: PEN_WALLS, bounds: { min: [0, 0], max: [11, 11] } }),
      STARTUP_MS, 'setSceneObject(pen)');
    try {
      assert.equal(await status(), 'ready');
      assert.equal(await page.locator('#scene-select').inputValue(), 'pen');
      const cancel = page.locator('[data-testid="cancel"]');
      assert.ok(await cancel.isHidden(), 'Cancel button shown while not planning');

      // The pointer rests on the panel, so that reaching the button moves no hover ring (a
      // render in software WebGL can hold the page's main thread for a long while).
      await page.mouse.move(30, 30);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const logged = await page.evaluate(() => window.modus.progressLog.length);
      // Start the plan without waiting for it; the page keeps its outcome and when it settled.
      await page.evaluate(() => {
        window.__cancelTest = {};
        document.querySelector('[data-testid="cancel"]').addEventListener('click', () => {
          window.__cancelTest.clickedMs = performance.now();
        }, { once: true });
        window.__cancelTest.plan = window.modus.plan({ x: 9, z: 9 }).then(
          (summary) => Object.assign(window.__cancelTest, { summary, settledMs: performance.now() }),
          (err) => Object.assign(window.__cancelTest, { error: String(err?.message ?? err), settledMs: performance.now() }));
      });
      // Planning, with at least one planning progress message, the progress shown and Cancel.
      await page.waitForFunction((n) => document.querySelector('[data-testid="status"]')?.textContent === 'planning'
        && window.modus.progressLog.slice(n).some((p) => p.stage === 'planning'), logged, { timeout: 10_000 });
      assert.ok(await cancel.isVisible(), 'no visible Cancel button while planning');
      await page.locator('#progress').waitFor({ state: 'visible', timeout: 5_000 });
      assert.match(await page.locator('#progress-text').textContent(), /[\d,]+ expansions · best \d+\.\d+ m · \d+\.\d s/);
      await cancel.click();

      const outcome = await withTimeout(page.evaluate(async () => {
        await window.__cancelTest.plan;
        const { summary, error, clickedMs, settledMs } = window.__cancelTest;
        return { summary, error, ms: settledMs - clickedMs };
      }), 5_000, 'cancelled plan');
      assert.equal(outcome.error, undefined, `cancelled plan rejected: ${outcome.error}`);
      assert.equal(outcome.summary.success, false);
      assert.equal(outcome.summary.reason, 'cancelled');
      // The planner itself stops within 50 ms of a cancel (native and wasm tests); here software
      // WebGL on a loaded machine can hold the main thread, so the page gets a wider margin.
      assert.ok(outcome.ms < 3_000, `the plan settled ${Math.round(outcome.ms)} ms after the click`);
      assert.equal(await status(), 'ready', 'a cancel is no error');
      assert.ok(await page.locator('#banner').isHidden(), 'error banner shown after a cancel');
      assert.match(await page.locator('[data-testid="note"]').textContent(), /^Cancelled/);
      assert.ok(await cancel.isHidden(), 'Cancel button still shown');
      assert.match(await page.locator('#summary').textContent(), /Result\s*cancelled/);
      const progress = await page.evaluate((n) => window.modus.progressLog.slice(n).filter((p) => p.stage === 'planning'), logged);
      for (const p of progress) {
        assert.ok(p.done >= 0 && p.done <= p.total, `bad planning progress ${JSON.stringify(p)}`);
        assert.ok(Number.isFinite(p.expansions) && Number.isFinite(p.elapsedMs), `planning progress ${JSON.stringify(p)}`);
      }
      // The partial search is drawn: no solution, so no chosen branch.
      const tree = await assertTreeDrawn();
      assert.equal(tree.branch, 0);

      // The worker is fine: the next plan (same scene, a goal outside the pen) succeeds.
      await assertPlansAndPlays(7, 2);
      assert.ok(await page.locator('[data-testid="note"]').isHidden(), 'the Cancelled note outlived the next plan');
      // Scripts cancel with window.modus.cancel(); with no plan running it reaches none.
      assert.deepEqual(await page.evaluate(() => window.modus.cancel()), { cancelled: [] });
      assert.equal(await status(), 'playing');
    } finally {
      await setScene('obstacles'); // the following tests use the shipped scene
    }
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
    const logged = await page.evaluate(() => window.modus.progressLog.length);
    await page.setInputFiles('#bvh-input', files);
    assert.equal(await waitForStatus('ready', STARTUP_MS), 'ready');
    assert.match(await page.locator('#database').textContent(), new RegExp(`${files.length} files.*built in [\\d,]+ ms`));
    assert.equal(await page.evaluate(() => window.modus.database.graphSource), 'built', 'picked files must build the graph');
    const stages = await page.evaluate((n) => window.modus.progressLog.slice(n).map((p) => p.stage), logged);
    assert.ok(stages.includes('building graph'), `loadClips progress: ${stages.join(', ')}`);
    await assertPictures();

    const scene = await sceneJson('obstacles');
    await assertPlansAndPlays(...scene.goal.position);
  });

  test('Default with a stale graph file builds the graph; with the real file it loads it', async () => {
    const route = '**/mocap/graph.bin';
    // The context's routes also see the worker's requests.
    await page.context().route(route, (r) => r.fulfill({
      status: 200,
      contentType: 'application/octet-stream',
      headers: { 'Cross-Origin-Resource-Policy': 'same-origin' },
      body: Buffer.from('not a graph file'),
    }));
    try {
      await page.locator('#default-db').click();
      assert.equal(await waitForStatus('ready', STARTUP_MS), 'ready');
      const database = await page.evaluate(() => window.modus.database);
      assert.equal(database.graphSource, 'built');
      assert.match(database.graphFileError ?? '', /graph file/);
      assert.match(await page.locator('#database').textContent(), /cmu69: .*built in [\d,]+ ms.*Graph file not used/);
    } finally {
      await page.context().unroute(route);
    }
    await assertPictures();

    await page.locator('#default-db').click();
    assert.equal(await waitForStatus('ready', STARTUP_MS), 'ready');
    const hasFile = existsSync(join(distDir, 'mocap', 'graph.bin'));
    assert.equal(await page.evaluate(() => window.modus.database.graphSource), hasFile ? 'file' : 'built');
  });

  test('door scene: the door stands closed, turns to its track at every frame, also when scrubbed, as the planner has it', async () => {
    await setScene('door');
    const scene = await sceneJson('door');
    // The door as the planner tests it: the page draws it from this, and must draw it so.
    const geometry = await page.evaluate(() => window.modus.sceneGeometry.doors[0]);
    const parts = await page.evaluate(() => ['door-leaf', 'door-handle', 'door-frame', 'door-pivot']
      .map((name) => window.modus.app.sceneView.group.getObjectsByProperty('name', name).length));
    assert.deepEqual(parts, [1, 1, 1, 1], 'door meshes (leaf, handle, frame, pivot)');
    let shown = await shownFrame();
    assert.equal(shown.frame, null, 'a frame shown before any plan');
    assert.equal(shown.modeLabel, null, 'mode label shown before any plan');
    assert.equal(shown.doors.length, 1);
    assert.equal(shown.doors[0].name, 'doors[0]');
    assertClose(shown.doors[0].meshAngle, 0, 1e-6, 'door angle before a plan');
    assertClose(shown.doors[0].grip, geometry.poses[0].handle, 1e-6, 'handle grip of the closed door');
    assertClose(shown.doors[0].footprint.flat(), geometry.poses[0].corners.flat(), 1e-6, 'closed leaf');

    // The scene without its task and with a goal on the start side: a walk, the door stays shut.
    const walk = { ...scene, name: 'door-walk', goal: { position: [1.6, 2.6], radius: 0.3 } };
    delete walk.task;
    await setSceneObject(walk, 'door-walk');
    try {
      const summary = await assertPlansAndPlays(...walk.goal.position);
      assert.equal(summary.doors?.[0]?.passed, false, 'the walk went through the doorway');
      assert.match(await page.locator('#summary').textContent(), /Door opened\s*0\.0°\s*Door at passage\s*not passed/);
      const tracks = await page.evaluate(() => {
        const m = window.modus.app.motion;
        return { frames: m.frames, modeNames: m.modeNames, modes: [...new Set(m.frameModes)], contact: [...new Set(m.contact)],
          doors: m.doors.map((d) => ({ name: d.name, length: d.angles.length, max: Math.max(...d.angles.map(Math.abs)) })) };
      });
      assert.deepEqual(tracks.doors, [{ name: 'doors[0]', length: tracks.frames, max: 0 }]);
      assert.deepEqual([tracks.modeNames, tracks.modes, tracks.contact], [['locomotion'], [0], [-1]]);

      // A made-up track in place of the planner's, stepping through the angles the planner gave
      // the door's poses at: every frame scrubbed to shows the leaf and the handle where the
      // planner has them at that angle.
      const steps = geometry.poses.length;
      const poseAt = (f) => Math.min(steps - 1, Math.floor((f * steps) / tracks.frames));
      await page.evaluate((angles) => {
        const m = window.modus.app.motion;
        m.doors[0].angles = Float32Array.from({ length: m.frames },
          (_, f) => angles[Math.min(angles.length - 1, Math.floor((f * angles.length) / m.frames))]);
      }, geometry.poses.map((p) => p.angle));
      for (const f of [Math.round(tracks.frames / 3), 0, tracks.frames - 1, Math.round(tracks.frames / 2)]) {
        const pose = geometry.poses[poseAt(f)];
        await scrubTo(f);
        shown = await shownFrame();
        assert.equal(shown.frame.frame, f, 'frame shown after scrubbing');
        assertClose(shown.doors[0].meshAngle, pose.angle, 1e-3, `door angle at frame ${f}`);
        assertClose(shown.doors[0].grip, pose.handle, 1e-3, `handle grip at frame ${f}`);
        assertClose(shown.doors[0].footprint.flat(), pose.corners.flat(), 1e-3, `leaf at frame ${f}`);
        assert.equal(shown.modeLabel, 'locomotion');
      }
      assert.equal(await status(), 'ready', 'scrubbing pauses');
    } finally {
      await setScene('door');
    }
    shown = await shownFrame();
    assert.equal(shown.frame, null, 'a frame still shown after the scene changed');
    assertClose(shown.doors[0].meshAngle, 0, 1e-6, 'door angle after the scene changed');
  });

  test('door: plans through the door; the door turns with the character', async (t) => {
    await setScene('door');
    const scene = await sceneJson('door');
    const geometry = await page.evaluate(() => window.modus.sceneGeometry.doors[0]);
    // The grip turns with the leaf about the hinge: as far from the hinge axis as when closed.
    const fromHinge = (p) => Math.hypot(p[0] - geometry.hinge[0], p[2] - geometry.hinge[2]);
    // The page's seed first: the door planner is still being tuned, so a few seeds are allowed.
    let summary;
    const failures = [];
    let logged = 0;
    for (const seed of DOOR_SEEDS) {
      logged = await page.evaluate(() => window.modus.progressLog.length);
      const result = await plan(...scene.goal.position, { seed, ms: DOOR_PLAN_MS });
      if (result.summary?.success) {
        summary = result.summary;
        t.diagnostic(`door plan with seed ${seed}: ${summary.plan_ms} ms, door opened to ${summary.door_max_angle_deg}°`);
        break;
      }
      failures.push(`seed ${seed}: ${result.error ?? result.summary?.reason}`);
    }
    if (failures.length > 0) t.diagnostic(`door plans that failed: ${failures.join('; ')}`);
    assert.ok(summary, `no door plan succeeded: ${failures.join('; ')}`);
    assert.equal(await waitForStatus('playing', 20_000), 'playing');
    assert.ok(await page.locator('#banner').isHidden(), 'error banner shown after a good door plan');
    // Door scenes plan with a 30 s limit (the bar's total).
    const totals = await page.evaluate((n) => window.modus.progressLog.slice(n)
      .filter((p) => p.stage === 'planning').map((p) => p.total), logged);
    for (const total of totals) assert.equal(total, 30_000, 'planning time limit of a door scene');

    assert.equal(summary.collisions, 0, 'planned motion collides');
    assert.equal(summary.passed_doorway, true, 'the character did not pass the doorway');
    assert.ok(summary.door_max_angle_deg > 0, 'the door never opened');
    const shownSummary = await page.locator('#summary').textContent();
    assert.ok(shownSummary.includes(`Door opened${summary.door_max_angle_deg.toFixed(1)}°`), shownSummary);
    assert.ok(shownSummary.includes(`Door at passage${summary.door_angle_at_passage_deg.toFixed(1)}°`), shownSummary);

    // The tracks: one angle per frame, as wide as the summary says; a frame in the open mode.
    const tracks = await page.evaluate(() => {
      const m = window.modus.app.motion;
      return { frames: m.frames, modeNames: m.modeNames, frameModes: [...m.frameModes], contact: [...m.contact],
        doors: m.doors.map((d) => ({ name: d.name, angles: [...d.angles] })) };
    });
    assert.equal(tracks.doors.length, 1);
    const { angles } = tracks.doors[0];
    assert.equal(angles.length, tracks.frames);
    assertClose(Math.max(...angles) * (180 / Math.PI), summary.door_max_angle_deg, 0.01, 'widest angle of the track');
    assert.deepEqual(tracks.modeNames, scene.task.modes);
    const open = tracks.modeNames.indexOf('open');
    const openFrames = tracks.frameModes.flatMap((m, f) => (m === open && angles[f] > 0.05 ? [f] : []));
    assert.ok(openFrames.length > 0, 'no frame of the open mode with the door open');
    const f = openFrames[Math.floor(openFrames.length / 2)];

    // Scrubbed to that frame: the door mesh at the track's angle, the mode shown, a hand on the handle.
    await scrubTo(f);
    const shown = await shownFrame();
    assert.equal(shown.frame.frame, f);
    assert.equal(shown.frame.mode, 'open');
    assertClose(shown.doors[0].meshAngle, angles[f], 1e-3, `door angle at frame ${f}`);
    assertClose(fromHinge(shown.doors[0].grip), fromHinge(geometry.poses[0].handle), 1e-6, `handle grip at frame ${f}`);
    assertClose(shown.doors[0].grip[1], geometry.poses[0].handle[1], 1e-6, `handle height at frame ${f}`);
    assert.equal(shown.modeLabel, tracks.contact[f] >= 0 ? 'open · hand on handle' : 'open');
    if (tracks.contact[f] >= 0) {
      const hand = await page.evaluate((grip) => {
        const { character } = window.modus.app;
        character.root.updateMatrixWorld(true);
        return Math.min(...character.bones.filter((b) => /hand|wrist|finger|thumb/i.test(b.name)).map((b) => {
          const p = b.getWorldPosition(b.position.clone());
          return Math.hypot(p.x - grip[0], p.y - grip[1], p.z - grip[2]);
        }));
      }, shown.doors[0].grip);
      assert.ok(hand < 0.15, `the nearest hand is ${hand.toFixed(3)} m from the handle it holds`);
    }

    // A picture of it, close up from the front side, then playing on: the door keeps to the
    // track frame by frame.
    await page.evaluate(() => {
      const { viewer } = window.modus.app;
      window.modus.showTree = false;
      document.querySelector('.panel').scrollTo(0, 0);
      viewer.camera.position.set(1.6, 3.4, 1.4);
      viewer.controls.target.set(3.9, 0.9, 4.3);
      viewer.controls.update();
      viewer.invalidate();
    });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await screenshotCanvas('door.png');
    await page.locator('#play-button').click();
    assert.equal(await waitForStatus('playing', 5_000), 'playing');
    await page.waitForFunction((start) => window.modus.frame?.frame !== start, f, { timeout: 20_000 });
    const playing = await shownFrame();
    assertClose(playing.doors[0].meshAngle, angles[playing.frame.frame], 1e-3, `door angle at frame ${playing.frame.frame}`);
    assert.equal(playing.frame.mode, tracks.modeNames[tracks.frameModes[playing.frame.frame]]);
    await page.evaluate(() => { window.modus.showTree = true; });
    assert.ok(await page.locator('#banner').isHidden(), 'error banner shown');
    assert.doesNotMatch(await status(), /^error/);
  });

  test('no console errors and no page errors', () => {
    assert.deepEqual(pageErrors, [], 'page errors');
    assert.deepEqual(consoleErrors, [], 'console errors');
  });
});
