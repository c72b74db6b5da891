import { Viewer } from './viewer.js';
import { SceneView } from './scene-view.js';
import { Character } from './character.js';
import { Playback } from './playback.js';
import { PlannerClient } from './planner-client.js';

/** @typedef {import('./panel.js').Panel} Panel */
/** @typedef {import('./worker/protocol.js').DatabaseInfo} DatabaseInfo */
/** @typedef {import('./worker/protocol.js').PlanResult} PlanResult */

const DEG = Math.PI / 180;
/** A pointer that moves less than this between down and up is a click, not an orbit drag. */
const CLICK_SLOP_PX = 5;
/** Planning time limits, seconds: door scenes search manipulation too and need longer. */
const TIME_LIMIT_S = 10;
const DOOR_TIME_LIMIT_S = 30;

/**
 * The demo page: ties the viewer, scene, character, playback, panel and planner client
 * together. User actions (scene change, plan, database load) run one at a time, in order.
 */
export class ModusApp {
  /**
   * @param {object} options
   * @param {HTMLElement} options.container  Element for the 3D view.
   * @param {Panel} options.panel
   * @param {PlannerClient} [options.client]
   */
  constructor({ container, panel, client = new PlannerClient() }) {
    this.panel = panel;
    this.client = client;
    this.viewer = new Viewer(container);
    this.sceneView = new SceneView();
    this.viewer.scene.add(this.sceneView.group);

    /** @type {string[]} */
    this.sceneNames = [];
    /** @type {string | null} */
    this.sceneName = null;
    /** @type {object | null} */
    this.scene = null;
    /** @type {Character | null} */
    this.character = null;
    /** @type {PlanResult | null} motion being shown */
    this.motion = null;
    /** @type {string} */
    this.status = 'loading';
    /**
     * Every progress message of database loads and plans since the page opened, oldest
     * first ({stage, done, total, ms: time since page start}, and for stage `planning` also
     * expansions, frontier, bestDistance, solutions, elapsedMs); scripts and tests read it.
     * @type {{stage: string, done: number, total: number, ms: number}[]}
     */
    this.progressLog = [];
    /** @type {import('./worker/protocol.js').SearchTree | null} search tree of the last plan */
    this.tree = null;
    /**
     * The database in use (no mannequin bytes): {source, graph, graphSource, graphMs,
     * graphFileError?, clipNames, plotsError?}, or null before the first load.
     * @type {object | null}
     */
    this.database = null;
    this._onProgress = (progress) => {
      const { requestId, ...fields } = progress;
      this.progressLog.push({ ...fields, ms: Math.round(performance.now()) });
      if (progress.stage === 'planning') {
        if (this.status === 'planning') this.panel.showPlanProgress(progress);
      } else if (this.status === 'loading') {
        this.panel.showProgress(progress);
      }
    };

    /** @type {Map<string, object>} */
    this._sceneCache = new Map();
    this._queue = Promise.resolve();
    this._busy = false;

    this.playback = new Playback(
      { button: panel.playButton, slider: panel.scrubber, label: panel.timeLabel },
      {
        // The character, the doors and the mode label show the same frame, also when scrubbing.
        onFrame: (frame) => {
          if (this.motion && this.character) this.character.applyFrame(this.motion.motion, this.motion.stride, frame);
          this.sceneView.showDoorFrame(this.motion?.doors ?? null, frame);
          const info = this.frameInfo;
          this.panel.showFrameMode(info?.mode ?? null, info?.contact ?? false);
          this.viewer.invalidate();
        },
        onPlayingChange: (playing) => {
          if (playing) this._setStatus('playing');
          else if (this.status === 'playing') this._setStatus('ready');
        },
      },
    );
    this.viewer.onFrame((dt) => this.playback.update(dt));

    this._bindInput();
    this._setStatus('loading');

    // Centre the 3D view in the area not covered by the panel and the playback bar.
    const fitInset = () => {
      const rect = panel.root.getBoundingClientRect();
      const bar = panel.playButton.closest('footer')?.getBoundingClientRect();
      const wide = window.innerWidth > 720; // else the panel spans the top (see style.css)
      this.viewer.setInsets({
        left: wide ? rect.right : 0,
        top: wide ? 0 : rect.bottom,
        bottom: bar ? window.innerHeight - bar.top : 0,
      });
    };
    fitInset();
    window.addEventListener('resize', fitInset);
    new ResizeObserver(fitInset).observe(panel.root); // its height follows its content
  }

  /** Loads the scene list and the default database, then shows the first scene. */
  start() {
    return this._enqueue(async () => {
      const [names, info] = await Promise.all([fetchJson('scenes/index.json'),
        this.client.init({ onProgress: this._onProgress })]);
      if (!Array.isArray(names) || names.length === 0) throw new Error('scenes/index.json lists no scenes');
      this.sceneNames = names.map(String);
      await this._useDatabase(info, info.database || 'default database');
      await this._loadScene(this.sceneNames[0]);
      this._setStatus('ready');
    }, 'loading');
  }

  /**
   * Switches to a scene by name (from scenes/index.json).
   * @param {string} name
   * @returns {Promise<void>}
   */
  setScene(name) {
    return this._enqueue(async () => {
      await this._loadScene(name);
      this._setStatus('ready');
    }, 'loading');
  }

  /**
   * Uses a scene given as an object (the assets/scenes/*.json format) instead of a shipped
   * one; the scene selector shows it as `name`.
   * @param {object} scene
   * @param {string} [name='custom']
   * @returns {Promise<void>}
   */
  setSceneObject(scene, name = 'custom') {
    return this._enqueue(async () => {
      if (!scene || typeof scene !== 'object' || Array.isArray(scene)) throw new Error('setSceneObject: the scene must be an object');
      await this._showScene(JSON.parse(JSON.stringify(scene)), String(name));
      this._setStatus('ready');
    }, 'loading');
  }

  /**
   * Plans from the scene start to (x, z), then plays the motion in a loop (the doors move
   * with the character); the search tree is drawn (success or not). Resolves with the
   * module's plan summary, also when the planner reported success: false (the page then
   * shows the error) and when the plan was cancelled (reason "cancelled": the page is then
   * ready again); rejects for other failures. The time limit defaults to 10 s, 30 s in
   * scenes with doors.
   * @param {{x: number, z: number, seed?: number, timeLimit?: number}} goal
   * @returns {Promise<object>}
   */
  plan({ x, z, seed = 1, timeLimit }) {
    return this._enqueue(async () => {
      timeLimit ??= this.scene?.doors?.length > 0 ? DOOR_TIME_LIMIT_S : TIME_LIMIT_S;
      x = Number(x);
      z = Number(z);
      if (!Number.isFinite(x) || !Number.isFinite(z)) throw new Error('plan: the goal needs numeric x and z');
      this._clearMotion();
      this.sceneView.setGoal(x, z);
      this.panel.setGoal(x, z);
      let result;
      try {
        result = await this.client.plan({ x, z, seed, timeLimit, onProgress: this._onProgress });
      } catch (err) {
        if (err?.summary) {
          this._showTree(err.tree ?? null, err.summary);
          this.panel.showSummary(err.summary);
          if (err.cancelled) {
            this._setStatus('ready');
            this.panel.showNote(cancelledNote(err.summary));
          } else {
            this._showError(err);
          }
          return err.summary;
        }
        throw err;
      }
      this.motion = result;
      this._showTree(result.tree ?? null, result.summary);
      this.sceneView.setPath(result.path);
      this.panel.showSummary(result.summary);
      this.playback.setMotion(result.frames, result.fps);
      this.playback.play(); // → status 'playing'
      return result.summary;
    }, 'planning');
  }

  /**
   * Cancels the running plan (it then resolves with reason "cancelled" and the page is
   * ready again) and any queued ones. Does nothing when no plan runs.
   * @returns {Promise<{cancelled: number[]}>}  ids of the plan requests it reached
   */
  cancel() {
    if (this.status === 'planning') this.panel.setCancelling(true);
    return this.client.cancel();
  }

  /** Shows or hides the search tree. @param {boolean} visible */
  setTreeVisible(visible) {
    this.panel.treeToggle.checked = Boolean(visible);
    this.sceneView.setTreeVisible(Boolean(visible));
    this.viewer.invalidate();
  }

  /**
   * The shown frame of the plan: its index, the mode it was made in and whether a hand holds
   * a door's handle (contact: the door's index, -1 for none); null without a plan.
   * @returns {{frame: number, frames: number, mode: string, contact: boolean, door: number} | null}
   */
  get frameInfo() {
    const m = this.motion;
    if (!m || m.frames === 0) return null;
    const frame = this.playback.frame;
    const door = m.contact?.[frame] ?? -1;
    return { frame, frames: m.frames, mode: m.modeNames?.[m.frameModes?.[frame]] ?? '', contact: door >= 0, door };
  }

  /**
   * What the door meshes show, per door of the scene: {name, angle (set, radians), meshAngle
   * (read back from the leaf mesh), grip (the handle's world position)}.
   */
  get doorStats() {
    return this.sceneView.doorStats();
  }

  /**
   * What the search tree view draws: {nodes, solutions, segments (tree segments drawn),
   * locomotion, manipulation (segments of each colour), branch (segments of the chosen
   * branch), visible}.
   */
  get treeStats() {
    return this.sceneView.treeStats();
  }

  /**
   * Replaces the database with BVH files and builds the graph (never from a graph file),
   * the mannequin and the graph pictures.
   * On failure the previous database stays in use.
   * @param {Iterable<File | import('./worker/protocol.js').ClipSource>} files
   * @returns {Promise<object>} the GraphSummary
   */
  loadClips(files) {
    const list = [...files];
    return this._enqueue(async () => {
      const info = await this.client.loadClips(list, { onProgress: this._onProgress });
      await this._useDatabase(info, `${list.length} file${list.length === 1 ? '' : 's'}`);
      this._setStatus('ready');
      return info.graph;
    }, 'loading');
  }

  /** Goes back to the default database (mocap/manifest.json). */
  loadDefaultDatabase() {
    return this._enqueue(async () => {
      const info = await this.client.init({ onProgress: this._onProgress });
      await this._useDatabase(info, info.database || 'default database');
      this._setStatus('ready');
      return info.graph;
    }, 'loading');
  }

  // -------------------------------------------------------------------------------------

  /**
   * Runs `task` after the previous ones; shows `status` meanwhile and errors in the page.
   * @template T
   * @param {() => Promise<T>} task
   * @param {string} status
   * @returns {Promise<T>}
   */
  _enqueue(task, status) {
    const run = async () => {
      this._busy = true;
      this.panel.clearError();
      this.panel.clearNote();
      this._setStatus(status);
      try {
        return await task();
      } catch (err) {
        this._showError(err);
        throw err;
      } finally {
        this._busy = false;
        this.viewer.invalidate();
      }
    };
    const result = this._queue.then(run, run);
    this._queue = result.catch(() => {});
    return result;
  }

  /** @param {string} name */
  async _loadScene(name) {
    if (!this.sceneNames.includes(name)) {
      throw new Error(`unknown scene "${name}" (have: ${this.sceneNames.join(', ')})`);
    }
    let scene = this._sceneCache.get(name);
    if (!scene) {
      scene = await fetchJson(`scenes/${encodeURIComponent(name)}.json`);
      this._sceneCache.set(name, scene);
    }
    await this._showScene(scene, name);
  }

  /** Sends the scene to the planner, then shows it. @param {object} scene @param {string} name */
  async _showScene(scene, name) {
    const { geometry } = await this.client.setScene(scene);
    this.scene = scene;
    /** The scene as the planner tests it (what the page draws). */
    this.sceneGeometry = geometry;
    this.sceneName = name;
    this._clearMotion();
    this.sceneView.build(scene, geometry);
    this.panel.setScenes(this.sceneNames, name);
    const goal = scene.goal?.position ?? scene.start?.position ?? [0, 0];
    this.panel.setGoal(goal[0], goal[1]);
    this.panel.showSummary(null);
    this.viewer.frame(this.sceneView.bounds, (scene.start?.heading_deg ?? 0) * DEG);
  }

  /** @param {DatabaseInfo} info @param {string} source */
  async _useDatabase(info, source) {
    let character;
    try {
      character = await Character.fromGlb(info.mannequin, info.joints);
    } catch (err) {
      // The worker already uses the new skeleton: never drive the old mannequin with it.
      this.character?.dispose();
      this.character = null;
      throw err;
    }
    this._clearMotion();
    this.character?.dispose();
    this.character = character;
    this.viewer.scene.add(character.root);
    this._showCharacterAtStart();
    const { graph, graphSource, graphMs, graphFileError, clipNames, plotsError } = info;
    this.database = { source, graph, graphSource, graphMs, clipNames,
      ...(graphFileError ? { graphFileError } : {}), ...(plotsError ? { plotsError } : {}) };
    this.panel.showDatabase(graph, source, clipNames, { graphSource, graphMs, graphFileError });
    this.panel.showPictures(info.plots, plotsError);
  }

  /** Drops the shown motion, path and search tree; the character waits at the start, the doors stand closed. */
  _clearMotion() {
    this.motion = null;
    this.playback.setMotion(0, 60);
    this.sceneView.showDoorFrame(null, 0);
    this.panel.showFrameMode(null, false);
    this.sceneView.setPath(null);
    this._showTree(null);
    this._showCharacterAtStart();
  }

  /**
   * @param {import('./worker/protocol.js').SearchTree | null} tree
   * @param {object | null} [summary]  The plan's summary.
   */
  _showTree(tree, summary = null) {
    this.tree = tree;
    this.sceneView.setTree(tree);
    this.sceneView.setTreeVisible(this.panel.treeToggle.checked);
    this.panel.showTreeInfo(tree, summary);
    this.viewer.invalidate();
  }

  _showCharacterAtStart() {
    if (!this.character || !this.scene?.start?.position) return;
    const [x, z] = this.scene.start.position;
    this.character.showRestPose(x, z, (this.scene.start.heading_deg ?? 0) * DEG);
  }

  /** @param {string} status */
  _setStatus(status) {
    this.status = status;
    this.panel.setStatus(status);
  }

  /** @param {unknown} err */
  _showError(err) {
    const message = (err instanceof Error ? err.message : String(err)).replace(/\s+/g, ' ').trim() || 'unknown error';
    this._setStatus(`error: ${message}`);
    this.panel.showError(message);
  }

  _bindInput() {
    const canvas = this.viewer.renderer.domElement;
    /** @type {{x: number, y: number} | null} */
    let down = null;
    canvas.addEventListener('pointerdown', (e) => {
      down = e.button === 0 ? { x: e.clientX, y: e.clientY } : null;
    });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > CLICK_SLOP_PX) return;
      down = null;
      if (this._busy || !this.scene) return;
      const point = this.viewer.groundPoint(e.clientX, e.clientY);
      // The error is already shown in the page; nothing else to do with it here.
      if (point) this.plan({ x: round2(point.x), z: round2(point.z) }).catch(() => {});
    });
    // Software WebGL is slow: render only when the ring really changed (not on every move
    // over the canvas while a plan runs and the ring stays hidden).
    const hover = (point) => {
      if (this.sceneView.setHover(point)) this.viewer.invalidate();
    };
    canvas.addEventListener('pointermove', (e) => {
      hover(this.scene && !this._busy ? this.viewer.groundPoint(e.clientX, e.clientY) : null);
    });
    canvas.addEventListener('pointerleave', () => hover(null));

    const ignore = () => {};
    this.panel.sceneSelect.addEventListener('change', () => {
      this.setScene(this.panel.sceneSelect.value)
        .catch(() => this.panel.setScenes(this.sceneNames, this.sceneName ?? ''));
    });
    this.panel.planButton.addEventListener('click', () => {
      const goal = this.sceneView.goalPosition();
      this.plan(goal).catch(ignore);
    });
    this.panel.fileInput.addEventListener('change', () => {
      const files = [...(this.panel.fileInput.files ?? [])];
      this.panel.fileInput.value = ''; // the same files can be picked again
      if (files.length > 0) this.loadClips(files).catch(ignore);
    });
    this.panel.defaultButton.addEventListener('click', () => this.loadDefaultDatabase().catch(ignore));
    this.panel.cancelButton.addEventListener('click', () => this.cancel().catch(ignore));
    this.panel.treeToggle.addEventListener('change', () => this.setTreeVisible(this.panel.treeToggle.checked));

    // Space toggles playback, unless a form control has the focus.
    window.addEventListener('keydown', (e) => {
      if (e.code !== 'Space' || e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement
        || e.target instanceof HTMLButtonElement) return;
      e.preventDefault();
      if (this.playback.playing) this.playback.pause();
      else this.playback.play();
    });
  }
}

/** "Cancelled after 1.2 s (3,456 expansions)." @param {object} summary */
function cancelledNote(summary) {
  const parts = [];
  if (Number.isFinite(summary?.plan_ms)) parts.push(`after ${(summary.plan_ms / 1000).toFixed(1)} s`);
  if (Number.isFinite(summary?.expansions)) parts.push(`(${summary.expansions.toLocaleString('en-US')} expansions)`);
  return `Cancelled${parts.length ? ` ${parts.join(' ')}` : ''}.`;
}

/** @param {number} v */
function round2(v) {
  return Math.round(v * 100) / 100;
}

/** Fetches JSON relative to the page. @param {string} url */
async function fetchJson(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  try {
    return await response.json();
  } catch (err) {
    throw new Error(`${url}: invalid JSON (${err instanceof Error ? err.message : err})`);
  }
}
