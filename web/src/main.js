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
 * - plan({x, z, seed?, timeLimit?}) → Promise<PlanSummary> (also for success: false; rejects on other errors)
 * - setScene(name) → Promise<void>
 * - loadClips(files) → Promise<GraphSummary>   (File objects or {name, text, label?} clips)
 * - ready → Promise that settles when start-up is done
 * - status, scenes, scene: current values
 * - database: the database in use ({source, graph, graphSource: 'file' | 'built', graphMs, clipNames, …}) or null
 * - progressLog: every load progress message so far ({stage, done, total, ms}), oldest first
 */
window.modus = {
  app,
  client: app.client,
  plan: (goal) => app.plan(goal),
  setScene: (name) => app.setScene(name),
  loadClips: (files) => app.loadClips(files),
  ready: app.start().catch(() => {}), // start-up errors are shown in the page
  get status() { return app.status; },
  get scenes() { return [...app.sceneNames]; },
  get scene() { return app.sceneName; },
  get database() { return app.database; },
  get progressLog() { return app.progressLog; },
};
