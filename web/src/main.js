// Page entry: builds the app and exposes `window.modus` for scripts and tests.
import './style.css';
import { ModusApp } from './app.js';
import { Panel } from './panel.js';

const app = new ModusApp({
  container: /** @type {HTMLElement} */ (document.getElementById('viewport')),
  panel: new Panel(document),
});

/**
 * Scripting surface of the page.
 * - plan({x, z, seed?, timeLimit?}) → Promise<PlanSummary> (also for success: false, and with
 *   reason "cancelled" after cancel(); rejects on other errors); timeLimit defaults to 10 s, 30 s
 *   in scenes with doors
 * - cancel() → Promise<{cancelled: number[]}>: stops the running plan (status back to ready)
 * - setScene(name) → Promise<void>  (a shipped scene, see `scenes`)
 * - setSceneObject(scene, name = 'custom') → Promise<void>  (a scene object, assets/scenes format)
 * - loadClips(files) → Promise<GraphSummary>   (File objects or {name, text, label?} clips)
 * - ready → Promise that settles when start-up is done
 * - status, scenes, scene: current values
 * - database: the database in use ({source, graph, graphSource: 'file' | 'built', graphMs, clipNames, …}) or null
 * - progressLog: every progress message so far ({stage, done, total, ms}; stage `planning` adds
 *   expansions, frontier, bestDistance, solutions, elapsedMs), oldest first
 * - treeStats: what the search tree view draws ({nodes, solutions, segments, locomotion,
 *   manipulation, branch, visible}); showTree: get / set the "Show search tree" toggle
 * - sceneGeometry: the scene as the planner tests it (protocol.js SceneGeometry: boxes, walls,
 *   doors with their hinge, leaf and handle poses): what the page draws
 * - doors: what the door meshes show, per door of the scene ({name, angle, meshAngle: read back
 *   from the leaf mesh, radians; grip: the handle's world position; footprint: the leaf's
 *   corners on the floor}); closed (0) without a plan
 * - frame: the plan's frame shown ({frame, frames, mode, contact, door}) or null without a plan
 */
window.modus = {
  app,
  client: app.client,
  plan: (goal) => app.plan(goal),
  cancel: () => app.cancel(),
  setScene: (name) => app.setScene(name),
  setSceneObject: (scene, name) => app.setSceneObject(scene, name),
  loadClips: (files) => app.loadClips(files),
  ready: app.start().catch(() => {}), // start-up errors are shown in the page
  get status() { return app.status; },
  get scenes() { return [...app.sceneNames]; },
  get scene() { return app.sceneName; },
  get database() { return app.database; },
  get progressLog() { return app.progressLog; },
  get treeStats() { return app.treeStats; },
  get sceneGeometry() { return app.sceneGeometry ?? null; },
  get doors() { return app.doorStats; },
  get frame() { return app.frameInfo; },
  get showTree() { return app.panel.treeToggle.checked; },
  set showTree(visible) { app.setTreeVisible(visible); },
};
