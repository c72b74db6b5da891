// Planner worker: owns the Modus wasm module so planning never blocks the page.
// Message shapes are documented in ./protocol.js.

import createModus from '../../generated/modus.mjs';
import { ProgressStage, RequestType } from './protocol.js';

/** @typedef {import('./protocol.js').ClipSource} ClipSource */
/** @typedef {import('./protocol.js').Request} Request */
/** @typedef {(stage: string, done: number, total: number) => void} Progress */
/**
 * @typedef {object} BuiltPlanner
 * @property {any} planner
 * @property {object} graph              GraphSummary
 * @property {'file' | 'built'} graphSource
 * @property {number} graphMs            Wall time of loadGraph() or buildGraph(), ms.
 * @property {string} [graphFileError]   Why a given graph file was not used.
 */

/** Prebuilt motion graph next to the manifest (`modus graph --out`). */
const GRAPH_FILE = 'graph.bin';
/** Keys of planner.graphPlots(). */
const PLOT_NAMES = ['deformation_fan', 'foot_drift', 'graph'];

/** @type {Promise<any> | null} the module instance (ModusModule), created lazily */
let modulePromise = null;
/** @type {any} current Planner (embind object), or null before init */
let planner = null;
/** @type {ClipSource[]} clips of the current database, kept to rebuild after an abort */
let clips = [];
/** @type {Uint8Array | null} graph file the current database was loaded from (for the same rebuild) */
let graphBytes = null;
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
      return init(request.manifestUrl, progressReporter(request.id));
    case RequestType.SET_SCENE:
      return setScene(request.scene);
    case RequestType.PLAN:
      return plan(request);
    case RequestType.LOAD_CLIPS:
      return loadClips(request.clips, progressReporter(request.id));
    default:
      throw new Error(`unknown request type: ${String(request?.type)}`);
  }
}

// ---------------------------------------------------------------------------------------
// Requests

/**
 * @param {string} manifestUrl
 * @param {Progress} progress
 */
async function init(manifestUrl, progress) {
  progress(ProgressStage.FETCHING, 0, 1);
  const manifest = await fetchJson(manifestUrl, 'mocap manifest');
  if (!Array.isArray(manifest?.clips) || manifest.clips.length === 0) {
    throw new Error(`mocap manifest ${manifestUrl} lists no clips`);
  }
  // The clips and the prebuilt graph next to the manifest, fetched in parallel.
  const total = manifest.clips.length + 1;
  let fetched = 0;
  const counted = (promise) => promise.then((value) => {
    progress(ProgressStage.FETCHING, ++fetched, total);
    return value;
  });
  progress(ProgressStage.FETCHING, 0, total);
  const graphFile = counted(fetchGraphFile(new URL(GRAPH_FILE, manifestUrl).href));
  const sources = await Promise.all(manifest.clips.map((clip) => counted((async () => {
    const url = new URL(clip.file, manifestUrl).href;
    return {
      name: String(clip.file).replace(/^.*\//, '').replace(/\.bvh$/i, ''),
      text: await fetchText(url, `clip ${clip.file}`),
      label: clip.label,
      firstFrame: clip.first_frame ?? 1,
      lastFrame: clip.last_frame ?? -1,
    };
  })())));

  const info = await loadClips(sources, progress, await graphFile);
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

/**
 * @param {ClipSource[]} sources
 * @param {Progress} [progress]
 * @param {Uint8Array | null} [graphFile]  Prebuilt graph for these clips, tried before building.
 */
async function loadClips(sources, progress = () => {}, graphFile = null) {
  if (!Array.isArray(sources) || sources.length === 0) throw new Error('loadClips: no clips given');
  const M = await getModule();
  // Build the new database beside the old one and switch only once it fully works, so a
  // bad file leaves the previous database in use.
  const built = buildPlanner(M, sources, graphFile, progress);
  let info;
  try {
    if (sceneText !== null) checkStatus(built.planner.setScene(sceneText));
    info = databaseInfo(built, sources, progress);
  } catch (err) {
    if (!isFatal(err)) built.planner.delete();
    throw err;
  }
  replacePlanner(built.planner, sources, built.graphSource === 'file' ? graphFile : null);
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
  const built = buildPlanner(M, clips, graphBytes);
  if (sceneText !== null) checkStatus(built.planner.setScene(sceneText));
  planner = built.planner;
  return planner;
}

/**
 * A new Planner holding `sources`, with its graph loaded from `graphFile` when that file
 * fits these clips, else built; deleted again if anything fails.
 * @param {any} M
 * @param {ClipSource[]} sources
 * @param {Uint8Array | null} [graphFile]
 * @param {Progress} [progress]
 * @returns {BuiltPlanner}
 */
function buildPlanner(M, sources, graphFile = null, progress = () => {}) {
  const p = new M.Planner();
  try {
    sources.forEach((clip, i) => {
      progress(ProgressStage.PARSING, i, sources.length);
      checkStatus(p.addClip(clip.name, clip.text, clip.label || clip.name,
        clip.firstFrame ?? 1, clip.lastFrame ?? -1));
    });
    progress(ProgressStage.PARSING, sources.length, sources.length);

    /** @type {string | undefined} why the graph file was not used */
    let graphFileError;
    if (graphFile) {
      progress(ProgressStage.LOADING_GRAPH, 0, 1);
      const t0 = performance.now();
      try {
        const graph = parseJsonResult(p.loadGraph(graphFile), 'loadGraph');
        progress(ProgressStage.LOADING_GRAPH, 1, 1);
        return { planner: p, graph, graphSource: 'file', graphMs: performance.now() - t0 };
      } catch (err) {
        if (isFatal(err)) throw err;
        // A stale or foreign file is no error: build the graph instead.
        graphFileError = errorMessage(err);
      }
    }
    progress(ProgressStage.BUILDING_GRAPH, 0, 1);
    const t0 = performance.now();
    const graph = parseJsonResult(p.buildGraph(), 'buildGraph');
    progress(ProgressStage.BUILDING_GRAPH, 1, 1);
    return { planner: p, graph, graphSource: 'built', graphMs: performance.now() - t0, graphFileError };
  } catch (err) {
    if (!isFatal(err)) p.delete();
    throw err;
  }
}

/** @param {any} next @param {ClipSource[]} sources @param {Uint8Array | null} file */
function replacePlanner(next, sources, file) {
  if (planner && planner !== next) planner.delete();
  planner = next;
  clips = sources;
  graphBytes = file;
}

/**
 * What the page needs about a database: summary, skeleton, mannequin bytes, pictures.
 * @param {BuiltPlanner} built @param {ClipSource[]} sources @param {Progress} progress
 */
function databaseInfo({ planner: p, graph, graphSource, graphMs, graphFileError }, sources, progress) {
  const skeleton = parseJsonResult(p.skeletonJson(), 'skeletonJson');
  if (!Array.isArray(skeleton.joints) || skeleton.joints.length === 0) {
    throw new Error('skeletonJson: no joints');
  }
  const mannequin = new Uint8Array(p.mannequinGlb()); // copy out of the heap
  if (mannequin.byteLength === 0) throw new Error('mannequinGlb: no bytes');

  // The pictures are extras: a failure is reported in the result, not as a failed request.
  progress(ProgressStage.DRAWING, 0, 1);
  /** @type {Record<string, string> | null} */
  let plots = null;
  let plotsError;
  try {
    const value = parseJsonResult(p.graphPlots(), 'graphPlots');
    const missing = PLOT_NAMES.filter((name) => typeof value[name] !== 'string' || value[name] === '');
    if (missing.length > 0) throw new Error(`graphPlots: no ${missing.join(', ')}`);
    plots = Object.fromEntries(PLOT_NAMES.map((name) => [name, value[name]]));
  } catch (err) {
    if (isFatal(err)) throw err;
    plotsError = errorMessage(err);
  }
  progress(ProgressStage.DRAWING, 1, 1);

  return {
    result: {
      graph,
      graphSource,
      graphMs,
      ...(graphFileError ? { graphFileError } : {}),
      joints: skeleton.joints,
      mannequin: mannequin.buffer,
      clipNames: sources.map((c) => c.name),
      plots,
      ...(plotsError ? { plotsError } : {}),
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

/**
 * The graph file's bytes, or null when there is none (missing is not an error: the graph
 * is then built). A server's HTML fallback page for an unknown path also counts as missing.
 * @param {string} url
 * @returns {Promise<Uint8Array | null>}
 */
async function fetchGraphFile(url) {
  try {
    const response = await fetch(url);
    if (!response.ok || /^text\/html\b/i.test(response.headers.get('content-type') ?? '')) return null;
    const bytes = new Uint8Array(await response.arrayBuffer());
    return bytes.byteLength > 0 ? bytes : null;
  } catch {
    return null;
  }
}

/**
 * A function posting progress messages for request `requestId`.
 * @param {number} requestId
 * @returns {Progress}
 */
function progressReporter(requestId) {
  return (stage, done, total) => self.postMessage({ type: 'progress', requestId, stage, done, total });
}
