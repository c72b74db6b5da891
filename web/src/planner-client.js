import { RequestType } from './worker/protocol.js';
import { PlannerError } from './planner-error.js';

/** @typedef {import('./worker/protocol.js').ClipSource} ClipSource */
/** @typedef {import('./worker/protocol.js').DatabaseInfo} DatabaseInfo */
/** @typedef {import('./worker/protocol.js').PlanResult} PlanResult */
/** @typedef {import('./worker/protocol.js').ProgressMessage} ProgressMessage */
/**
 * Called with each progress message of a running `init` / `loadClips` / `plan`
 * (`planning` messages also carry the PlanningProgress fields of protocol.js:
 * expansions, frontier, bestDistance, solutions, elapsedMs).
 * @typedef {(progress: {stage: string, done: number, total: number, requestId: number,
 *   expansions?: number, frontier?: number, bestDistance?: number | null, solutions?: number,
 *   elapsedMs?: number}) => void} ProgressCallback
 */

/**
 * Promise API over the planner worker, which owns the Modus wasm module.
 *
 * Every method resolves with the worker's result or rejects with a {@link PlannerError};
 * a rejected call leaves the client usable. Requests are served in call order.
 *
 * @example
 * const client = new PlannerClient();
 * await client.init();                       // default database: mocap/manifest.json
 * await client.setScene(await (await fetch('scenes/obstacles.json')).json());
 * const { summary, motion, stride, frames } = await client.plan({ x: 9, z: 9 });
 *
 * Progress of `init` and `loadClips` (stages: fetching, parsing, loading graph, building
 * graph, drawing pictures) and `plan` (stage planning) goes to the client's `onProgress`
 * and to the call's own one:
 * @example
 * const client = new PlannerClient({ onProgress: ({ stage, done, total }) => console.log(stage, done, total) });
 *
 * A running plan stops at `cancel()`; it then rejects with a PlannerError whose
 * `cancelled` is true (`summary.reason` "cancelled"):
 * @example
 * const planned = client.plan({ x: 9, z: 9, onProgress: (p) => console.log(p.expansions, p.bestDistance) });
 * setTimeout(() => client.cancel(), 500);
 * try { await planned; } catch (err) { if (!err.cancelled) throw err; }
 */
export class PlannerClient {
  /**
   * @param {object} [options]
   * @param {Worker} [options.worker]  An existing planner worker (default: a new one).
   * @param {ProgressCallback} [options.onProgress]  Gets the progress of every init / loadClips.
   */
  constructor({ worker, onProgress } = {}) {
    /** @type {ProgressCallback | undefined} may be set or replaced at any time */
    this.onProgress = onProgress;
    /** @type {Worker} */
    this.worker = worker ?? new Worker(new URL('./worker/planner-worker.js', import.meta.url),
      { type: 'module', name: 'modus-planner' });
    /** @type {Map<number, {resolve: Function, reject: Function, onProgress?: ProgressCallback}>} */
    this._pending = new Map();
    this._nextId = 1;
    /** @type {string | null} set once the worker itself has failed (e.g. its script did not load) */
    this._broken = null;

    this.worker.addEventListener('message', (event) => this._onMessage(event.data));
    // An error outside a request (e.g. the worker script failed to load) fails all pending calls.
    this.worker.addEventListener('error', (event) => {
      event.preventDefault();
      this._broken = event.message || 'the planner worker failed to start';
      this._failAll(this._broken);
    });
    this.worker.addEventListener('messageerror', () => this._failAll('unreadable message from the planner worker'));
  }

  /**
   * Loads the default database (the manifest and the BVH files it lists) and its motion
   * graph: from `graph.bin` next to the manifest when that file fits the clips, else built
   * (`graphSource` in the result tells which).
   * @param {object} [options]
   * @param {string} [options.manifestUrl='mocap/manifest.json']  Resolved against the page URL.
   * @param {ProgressCallback} [options.onProgress]  Progress of this call (besides the client's).
   * @returns {Promise<DatabaseInfo>}
   */
  init({ manifestUrl = 'mocap/manifest.json', onProgress } = {}) {
    // The worker resolves relative URLs against its own script, so send an absolute one.
    return this._request(RequestType.INIT, { manifestUrl: new URL(manifestUrl, document.baseURI).href }, onProgress);
  }

  /**
   * Sets the scene used by the following plans. Resolves with the scene as the planner tests
   * it (boxes, walls and doors, to draw) and the task's modes.
   * @param {object} scene  Scene object in the assets/scenes/*.json format.
   * @returns {Promise<import('./worker/protocol.js').SceneInfo>}
   */
  setScene(scene) {
    return this._request(RequestType.SET_SCENE, { scene });
  }

  /**
   * Plans from the scene start to the goal (x, z); the result carries the search tree.
   * Rejects with a PlannerError (with `summary` and `tree`) when the planner reports
   * `success: false`, also after `cancel()` (then `err.cancelled` is true).
   * @param {object} goal
   * @param {number} goal.x            Goal x, metres.
   * @param {number} goal.z            Goal z, metres.
   * @param {number} [goal.seed=1]     Random seed.
   * @param {number} [goal.timeLimit=10]  Time limit, seconds.
   * @param {ProgressCallback} [goal.onProgress]  Progress of this plan (stage planning, about
   *                                   every 25 ms once the search takes longer than that).
   * @returns {Promise<PlanResult>}
   */
  plan({ x, z, seed = 1, timeLimit = 10, onProgress }) {
    return this._request(RequestType.PLAN, { x, z, seed, timeLimit }, onProgress);
  }

  /**
   * Cancels the running plan and any queued ones: each rejects with a cancelled
   * PlannerError (summary.reason "cancelled") within a planning slice. Other requests are
   * not affected. Resolves with the ids of the plan requests it reached (empty: none).
   * @returns {Promise<{cancelled: number[]}>}
   */
  cancel() {
    return this._request(RequestType.CANCEL, {});
  }

  /**
   * Replaces the database with these BVH clips and rebuilds the graph; on failure the
   * previous database stays in use. File objects are read as text here; their clip name
   * is the file name without extension.
   * @param {Iterable<File | ClipSource>} files
   * @param {object} [options]
   * @param {ProgressCallback} [options.onProgress]  Progress of this call (besides the client's).
   * @returns {Promise<DatabaseInfo>}
   */
  async loadClips(files, { onProgress } = {}) {
    const clips = await Promise.all([...files].map(async (file) => {
      if (typeof File !== 'undefined' && file instanceof File) {
        return { name: file.name.replace(/\.bvh$/i, ''), text: await file.text() };
      }
      return file;
    }));
    return this._request(RequestType.LOAD_CLIPS, { clips }, onProgress);
  }

  /** Stops the worker; pending calls reject. */
  dispose() {
    this.worker.terminate();
    this._broken = 'the planner client was disposed';
    this._failAll('the planner client was disposed');
  }

  /**
   * @param {string} type
   * @param {object} fields
   * @param {ProgressCallback} [onProgress]
   * @returns {Promise<any>}
   */
  _request(type, fields, onProgress) {
    if (this._broken) return Promise.reject(new PlannerError(this._broken));
    const id = this._nextId++;
    return new Promise((resolve, reject) => {
      this._pending.set(id, { resolve, reject, onProgress });
      this.worker.postMessage({ id, type, ...fields });
    });
  }

  /** @param {import('./worker/protocol.js').Response | ProgressMessage} message */
  _onMessage(message) {
    if (message?.type === 'progress') {
      this._onProgress(/** @type {ProgressMessage} */ (message));
      return;
    }
    const pending = this._pending.get(message?.id);
    if (!pending) return;
    this._pending.delete(message.id);
    if (message.ok) pending.resolve(message.result);
    else {
      pending.reject(new PlannerError(message.error?.message ?? 'unknown planner error', message.error?.summary,
        message.error?.tree));
    }
  }

  /** @param {ProgressMessage} message */
  _onProgress({ type, requestId, stage, done, total, ...fields }) {
    const pending = this._pending.get(requestId);
    if (!pending) return; // a late message of a settled request
    const progress = { ...fields, stage: String(stage), done: Number(done), total: Number(total), requestId };
    // A broken progress display must not break the request.
    for (const callback of [pending.onProgress, this.onProgress]) {
      if (typeof callback !== 'function') continue;
      try {
        callback(progress);
      } catch (err) {
        console.warn('planner progress callback failed:', err);
      }
    }
  }

  /** @param {string} message */
  _failAll(message) {
    for (const { reject } of this._pending.values()) reject(new PlannerError(message));
    this._pending.clear();
  }
}
