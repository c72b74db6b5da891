// Planner worker: owns the Modus wasm module so planning never blocks the page.
// Message shapes are documented in ./protocol.js.

import createModus from '../../generated/modus.mjs';
import { ProgressStage, RequestType } from './protocol.js';

/** @typedef {import('./protocol.js').ClipSource} ClipSource */
/** @typedef {import('./protocol.js').Request} Request */
/** @typedef {(stage: string, done: number, total: number, extra?: object) => void} Progress */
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
/** Length of one planContinue() slice, ms: the worker reads its messages (cancel) in between. */
const PLAN_SLICE_MS = 25;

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

/** Ids of the plan requests received and not answered yet (queued or running). */
const openPlans = new Set();
/** Plan requests cancelled while still queued: they are cancelled as soon as they begin. */
const cancelledPlans = new Set();
/** Id of the plan between its planBegin() and its last planContinue(), or null. */
let runningPlan = null;

// Requests run one after another, in arrival order; only `cancel` is served at once, beside
// the queue, so that it reaches the plan that is running (between two of its slices).
let queue = Promise.resolve();
self.addEventListener('message', (event) => {
  const request = /** @type {Request} */ (event.data);
  if (request?.type === RequestType.CANCEL) {
    cancel(request);
    return;
  }
  if (request?.type === RequestType.PLAN) openPlans.add(request.id);
  queue = queue.then(() => handle(request));
});

/** @param {Request} request */
async function handle(request) {
  const id = request?.id;
  try {
    const { result, transfer = [] } = await dispatch(request);
    self.postMessage({ id, ok: true, result }, transfer);
  } catch (err) {
    const fatal = isFatal(err);
    if (fatal) moduleDead = true;
    const error = { message: errorMessage(err) };
    let transfer = [];
    if (!fatal && err && typeof err === 'object') {
      if ('summary' in err) error.summary = err.summary;
      if ('tree' in err) {
        error.tree = err.tree;
        transfer = treeTransfer(err.tree);
      }
    }
    self.postMessage({ id, ok: false, error }, transfer);
  } finally {
    openPlans.delete(id);
    cancelledPlans.delete(id);
  }
}

/**
 * Cancels the running plan and the queued ones (all, or only `requestId`); they then finish
 * as failed plans with reason "cancelled". Answered at once with the ids it reached.
 * @param {import('./protocol.js').CancelRequest} request
 */
function cancel({ id, requestId }) {
  const targets = requestId === undefined || requestId === null
    ? [...openPlans] : [...openPlans].filter((planId) => planId === requestId);
  try {
    for (const planId of targets) {
      if (planId === runningPlan) planner?.planCancel();
      else cancelledPlans.add(planId);
    }
    self.postMessage({ id, ok: true, result: { cancelled: targets } });
  } catch (err) {
    if (isFatal(err)) moduleDead = true;
    self.postMessage({ id, ok: false, error: { message: errorMessage(err) } });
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

/**
 * Gives the planner the scene; answers with the scene as the planner tests it (its boxes,
 * walls and doors, for drawing) and the task's modes.
 * @param {object} scene
 */
async function setScene(scene) {
  const p = await getPlanner();
  const text = JSON.stringify(scene);
  const { geometry, modes } = parseJsonResult(p.setScene(text), 'setScene');
  sceneText = text;
  return { result: { geometry, modes } };
}

/**
 * Plans in slices of PLAN_SLICE_MS (planBegin, then planContinue until done), yielding to
 * the event loop between slices so that a `cancel` gets in, and posting a `planning`
 * progress message after every unfinished slice. The search tree goes with the result,
 * also with a failed (or cancelled) plan's error.
 * @param {import('./protocol.js').PlanRequest} request
 */
async function plan({ id, x, z, seed = 1, timeLimit = 10 }) {
  if (![x, z, seed, timeLimit].every(Number.isFinite)) {
    throw new Error('plan: x, z, seed and timeLimit must be finite numbers');
  }
  const p = await getPlanner();
  const progress = progressReporter(id);
  const limitMs = Math.max(timeLimit * 1000, 1);
  parseJsonResult(p.planBegin(x, z, seed, timeLimit), 'planBegin');
  let summary;
  runningPlan = id;
  try {
    if (cancelledPlans.has(id)) p.planCancel();
    for (;;) {
      const state = parseJsonResult(p.planContinue(PLAN_SLICE_MS), 'planContinue');
      if (state.done) {
        summary = state;
        break;
      }
      const elapsedMs = finiteOr(state.elapsed_ms, 0);
      progress(ProgressStage.PLANNING, Math.min(elapsedMs, limitMs), limitMs, {
        expansions: finiteOr(state.expansions, 0),
        frontier: finiteOr(state.frontier, 0),
        bestDistance: finiteOr(state.best_distance_m, null),
        solutions: finiteOr(state.solutions, 0),
        elapsedMs,
      });
      await yieldToEventLoop();
    }
  } finally {
    runningPlan = null;
  }
  delete summary.done;
  const tree = searchTree(p);
  if (summary.success !== true) {
    const message = summary.reason ? `planning failed: ${summary.reason}` : 'planning failed';
    throw Object.assign(new Error(message), { summary, tree });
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
  const { doors, modeNames, frameModes, contact } = planTracks(p, summary, frames);
  return {
    result: { summary, motion, stride, frames, fps, path, doors, modeNames, frameModes, contact, tree },
    transfer: [motion.buffer, path.buffer, ...doors.map((d) => d.angles.buffer), frameModes.buffer, contact.buffer,
      ...treeTransfer(tree)],
  };
}

/**
 * The last plan's per-frame tracks beside the character's motion: every door's opening
 * angle, the mode of each frame and the door a hand holds. Copies of the heap views, each
 * checked to have one value per frame.
 * @param {any} p @param {object} summary @param {number} frames
 * @returns {{doors: import('./protocol.js').DoorTrack[], modeNames: string[], frameModes: Int32Array,
 *   contact: Int32Array}}
 */
function planTracks(p, summary, frames) {
  const perFrame = (array, what) => {
    if (array.length !== frames) throw new Error(`plan: ${what} has ${array.length} values, expected ${frames}`);
    return array;
  };
  const doors = [];
  const count = p.doorCount();
  for (let d = 0; d < count; d++) {
    const name = String(summary.doors?.[d]?.name ?? `doors[${d}]`);
    doors.push({ name, angles: perFrame(new Float32Array(p.doorAngleView(d)), `the track of ${name}`) });
  }
  const modeNames = parseJsonResult(p.modeNames(), 'modeNames');
  if (!Array.isArray(modeNames) || modeNames.length === 0) throw new Error('modeNames: no modes');
  const frameModes = perFrame(new Int32Array(p.frameModeView()), 'the frame modes');
  if (frameModes.some((m) => m < 0 || m >= modeNames.length)) throw new Error('plan: a frame mode out of range');
  const contact = perFrame(new Int32Array(p.contactView()), 'the hand contact');
  return { doors, modeNames: modeNames.map(String), frameModes, contact };
}

/**
 * The last plan's search tree (planner.searchTree()) as compact arrays: each node's partial
 * motion as one ground segment (x0, z0, x1, z1), locomotion and other skills apart, and the
 * solution branch as x, z points. null when the module could not give it (the plan stands).
 * @param {any} p
 * @returns {import('./protocol.js').SearchTree | null}
 */
function searchTree(p) {
  let tree;
  try {
    tree = parseJsonResult(p.searchTree(), 'searchTree');
  } catch (err) {
    if (isFatal(err)) throw err;
    return null;
  }
  const nodes = Array.isArray(tree.nodes) ? tree.nodes : [];
  /** @type {Record<string, number>} */
  const skills = {};
  // Red for the partial motions that only move the character, blue for those that lay a layer
  // on it (an arm reaching, a hand on a door): the paper's Figure 3.
  const isLocomotion = nodes.map((node) => {
    const skill = String(node?.skill ?? node?.mode ?? '?');
    skills[skill] = (skills[skill] ?? 0) + 1;
    return node?.layered !== true;
  });
  const moving = isLocomotion.filter(Boolean).length;
  const locomotion = new Float32Array(moving * 4);
  const manipulation = new Float32Array((nodes.length - moving) * 4);
  let l = 0;
  let m = 0;
  nodes.forEach((node, i) => {
    const [x0, z0] = node?.from ?? [NaN, NaN];
    const [x1, z1] = node?.to ?? [NaN, NaN];
    const out = isLocomotion[i] ? locomotion : manipulation;
    const at = isLocomotion[i] ? (l += 4) - 4 : (m += 4) - 4;
    out[at] = x0;
    out[at + 1] = z0;
    out[at + 2] = x1;
    out[at + 3] = z1;
  });
  const points = Array.isArray(tree.solution_path) ? tree.solution_path : [];
  const solution = new Float32Array(points.length * 2);
  points.forEach((point, i) => {
    solution[2 * i] = point?.[0] ?? NaN;
    solution[2 * i + 1] = point?.[1] ?? NaN;
  });
  return { nodes: nodes.length, solutions: finiteOr(tree.solutions, 0), skills, locomotion, manipulation, solution };
}

/** Buffers of a search tree's arrays, for the transfer list. @param {any} tree */
function treeTransfer(tree) {
  return tree ? [tree.locomotion.buffer, tree.manipulation.buffer, tree.solution.buffer] : [];
}

/** @param {unknown} value @param {any} fallback */
function finiteOr(value, fallback) {
  return typeof value === 'number' && Number.isFinite(value) ? value : fallback;
}

// A zero-delay yield (setTimeout would be clamped to 4 ms once nested): the message of a
// MessageChannel is queued behind the messages that are already waiting, such as a cancel.
const yieldChannel = new MessageChannel();
/** @type {(() => void)[]} */
const yieldWaiters = [];
yieldChannel.port1.onmessage = () => yieldWaiters.shift()?.();

/** Resolves after the worker has had a chance to handle pending messages. */
function yieldToEventLoop() {
  return new Promise((resolve) => {
    yieldWaiters.push(resolve);
    yieldChannel.port2.postMessage(null);
  });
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
    if (sceneText !== null) parseJsonResult(built.planner.setScene(sceneText), 'setScene');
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
  if (sceneText !== null) parseJsonResult(built.planner.setScene(sceneText), 'setScene');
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
      parseJsonResult(p.addClip(clip.name, clip.text, clip.label || clip.name,
        clip.firstFrame ?? 1, clip.lastFrame ?? -1), 'addClip');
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
// The module's one result convention: JSON text, an object with "error" when the call failed.

/**
 * Parses a module result; throws the module's message for {"error": ...}.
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
  return (stage, done, total, extra = {}) => self.postMessage({ type: 'progress', requestId, stage, done, total, ...extra });
}
