// Planner worker: owns the Modus wasm module so planning never blocks the page.
// Message shapes are documented in ./protocol.js.

import createModus from '../../generated/modus.mjs';
import { RequestType } from './protocol.js';

/** @typedef {import('./protocol.js').ClipSource} ClipSource */
/** @typedef {import('./protocol.js').Request} Request */

/** @type {Promise<any> | null} the module instance (ModusModule), created lazily */
let modulePromise = null;
/** @type {any} current Planner (embind object), or null before init */
let planner = null;
/** @type {ClipSource[]} clips of the current database, kept to rebuild after an abort */
let clips = [];
/** @type {string | null} last scene JSON accepted by the planner */
let sceneText = null;
/** Set when the module aborted: it is unusable and must be re-created. */
let moduleDead = false;

// Requests run one after another, in arrival order.
let queue = Promise.resolve();
self.addEventListener('message', (event) => {
  const request = /** @type {Request} */ (event.data);
  queue = queue.then(() => handle(request));
});

/** @param {Request} request */
async function handle(request) {
  const id = request?.id;
  try {
    const { result, transfer = [] } = await dispatch(request);
    self.postMessage({ id, ok: true, result }, transfer);
  } catch (err) {
    if (isFatal(err)) moduleDead = true;
    const error = { message: errorMessage(err) };
    if (err && typeof err === 'object' && 'summary' in err) error.summary = err.summary;
    self.postMessage({ id, ok: false, error });
  }
}

/**
 * @param {Request} request
 * @returns {Promise<{result: any, transfer?: Transferable[]}>}
 */
async function dispatch(request) {
  switch (request?.type) {
    case RequestType.INIT:
      return init(request.manifestUrl);
    case RequestType.SET_SCENE:
      return setScene(request.scene);
    case RequestType.PLAN:
      return plan(request);
    case RequestType.LOAD_CLIPS:
      return loadClips(request.clips);
    default:
      throw new Error(`unknown request type: ${String(request?.type)}`);
  }
}

// ---------------------------------------------------------------------------------------
// Requests

/** @param {string} manifestUrl */
async function init(manifestUrl) {
  const manifest = await fetchJson(manifestUrl, 'mocap manifest');
  if (!Array.isArray(manifest?.clips) || manifest.clips.length === 0) {
    throw new Error(`mocap manifest ${manifestUrl} lists no clips`);
  }
  const sources = await Promise.all(manifest.clips.map(async (clip) => {
    const url = new URL(clip.file, manifestUrl).href;
    return {
      name: String(clip.file).replace(/^.*\//, '').replace(/\.bvh$/i, ''),
      text: await fetchText(url, `clip ${clip.file}`),
      label: clip.label,
      firstFrame: clip.first_frame ?? 1,
      lastFrame: clip.last_frame ?? -1,
    };
  }));

  const info = await loadClips(sources);
  info.result.database = manifest.database ?? '';
  return info;
}

/** @param {object} scene */
async function setScene(scene) {
  const p = await getPlanner();
  const text = JSON.stringify(scene);
  checkStatus(p.setScene(text));
  sceneText = text;
  return { result: null };
}

/** @param {import('./protocol.js').PlanRequest} request */
async function plan({ x, z, seed = 1, timeLimit = 10 }) {
  if (![x, z, seed, timeLimit].every(Number.isFinite)) {
    throw new Error('plan: x, z, seed and timeLimit must be finite numbers');
  }
  const p = await getPlanner();
  const summary = parseJsonResult(p.plan(x, z, seed, timeLimit), 'plan');
  if (summary.success !== true) {
    const message = summary.reason ? `planning failed: ${summary.reason}` : 'planning failed';
    throw Object.assign(new Error(message), { summary });
  }
  const frames = p.motionFrames();
  const stride = p.motionStride();
  const fps = p.motionFps();
  // Copy each heap view right away: the next call into the module may grow (detach) the heap.
  const motion = new Float32Array(p.motionView());
  const path = new Float32Array(p.pathView());
  if (stride <= 3 || motion.length < frames * stride) {
    throw new Error(`plan: motion has ${motion.length} floats, expected ${frames} × ${stride}`);
  }
  return {
    result: { summary, motion, stride, frames, fps, path },
    transfer: [motion.buffer, path.buffer],
  };
}

/** @param {ClipSource[]} sources */
async function loadClips(sources) {
  if (!Array.isArray(sources) || sources.length === 0) throw new Error('loadClips: no clips given');
  const M = await getModule();
  // Build the new database beside the old one and switch only once it fully works, so a
  // bad file leaves the previous database in use.
  const built = buildPlanner(M, sources);
  let info;
  try {
    if (sceneText !== null) checkStatus(built.planner.setScene(sceneText));
    info = databaseInfo(built.planner, built.graph, sources);
  } catch (err) {
    if (!isFatal(err)) built.planner.delete();
    throw err;
  }
  replacePlanner(built.planner, sources);
  return info;
}

// ---------------------------------------------------------------------------------------
// Module and planner lifetime

/** The module instance; re-created after an abort (a dead instance throws on every call). */
async function getModule() {
  if (moduleDead) {
    modulePromise = null;
    planner = null; // belonged to the dead instance; nothing to delete
    moduleDead = false;
  }
  if (!modulePromise) {
    modulePromise = createModus().catch((err) => {
      modulePromise = null; // let the next request try again
      throw new Error(`could not load the planner module: ${errorMessage(err)}`);
    });
  }
  return modulePromise;
}

/** The current planner, rebuilt from the kept clips and scene if the module had died. */
async function getPlanner() {
  const M = await getModule();
  if (planner) return planner;
  if (clips.length === 0) throw new Error('the planner is not initialised (send init first)');
  const built = buildPlanner(M, clips);
  if (sceneText !== null) checkStatus(built.planner.setScene(sceneText));
  planner = built.planner;
  return planner;
}

/**
 * A new Planner holding `sources`, with its graph built; deleted again if anything fails.
 * @param {any} M
 * @param {ClipSource[]} sources
 */
function buildPlanner(M, sources) {
  const p = new M.Planner();
  try {
    for (const clip of sources) {
      checkStatus(p.addClip(clip.name, clip.text, clip.label || clip.name,
        clip.firstFrame ?? 1, clip.lastFrame ?? -1));
    }
    const graph = parseJsonResult(p.buildGraph(), 'buildGraph');
    return { planner: p, graph };
  } catch (err) {
    if (!isFatal(err)) p.delete();
    throw err;
  }
}

/** @param {any} next @param {ClipSource[]} sources */
function replacePlanner(next, sources) {
  if (planner && planner !== next) planner.delete();
  planner = next;
  clips = sources;
}

/**
 * What the page needs about a database: summary, skeleton, mannequin bytes.
 * @param {any} p @param {object} graph @param {ClipSource[]} sources
 */
function databaseInfo(p, graph, sources) {
  const skeleton = parseJsonResult(p.skeletonJson(), 'skeletonJson');
  if (!Array.isArray(skeleton.joints) || skeleton.joints.length === 0) {
    throw new Error('skeletonJson: no joints');
  }
  const mannequin = new Uint8Array(p.mannequinGlb()); // copy out of the heap
  if (mannequin.byteLength === 0) throw new Error('mannequinGlb: no bytes');
  return {
    result: {
      graph,
      joints: skeleton.joints,
      mannequin: mannequin.buffer,
      clipNames: sources.map((c) => c.name),
    },
    transfer: [mannequin.buffer],
  };
}

// ---------------------------------------------------------------------------------------
// Module result conventions: "" or JSON without "error" = success, anything else = error.

/** For methods returning "" on success. @param {unknown} text */
function checkStatus(text) {
  if (text === '' || text === undefined || text === null) return;
  parseJsonResult(text, 'module');
}

/**
 * Parses a JSON result; throws the module's message for error strings and {"error": ...}.
 * @param {unknown} text
 * @param {string} what  name of the call, for messages that have nothing better
 * @returns {any}
 */
function parseJsonResult(text, what) {
  if (typeof text !== 'string') throw new Error(`${what}: unexpected ${typeof text} result`);
  let value;
  try {
    value = JSON.parse(text);
  } catch {
    throw new Error(text.trim() || `${what}: empty result`);
  }
  if (value === null || typeof value !== 'object') throw new Error(text.trim());
  if (value.error) throw new Error(String(value.error));
  return value;
}

/** Emscripten's abort() throws a RuntimeError; an escaped C++ exception is a bare number. */
function isFatal(err) {
  return err instanceof WebAssembly.RuntimeError || typeof err === 'number';
}

/** @param {unknown} err */
function errorMessage(err) {
  if (typeof err === 'number') return `the planner module threw a native exception (${err})`;
  if (err instanceof WebAssembly.RuntimeError) return `the planner module aborted: ${err.message}`;
  if (err instanceof Error) return err.message || err.name;
  return String(err);
}

/** @param {string} url @param {string} what */
async function fetchText(url, what) {
  let response;
  try {
    response = await fetch(url);
  } catch (err) {
    throw new Error(`${what}: ${errorMessage(err)} (${url})`);
  }
  if (!response.ok) throw new Error(`${what}: HTTP ${response.status} (${url})`);
  return response.text();
}

/** @param {string} url @param {string} what */
async function fetchJson(url, what) {
  const text = await fetchText(url, what);
  try {
    return JSON.parse(text);
  } catch (err) {
    throw new Error(`${what}: invalid JSON (${errorMessage(err)})`);
  }
}
