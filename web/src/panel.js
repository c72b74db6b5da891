/** Captions of the graph pictures (keys of planner.graphPlots()), in display order. */
export const PICTURES = Object.freeze([
  { key: 'deformation_fan', caption: 'Deformation fan (Fig. 5)',
    alt: 'Deformation fan: the deformed variants of a clip, fanning out from the original path (paper Figure 5)' },
  { key: 'foot_drift', caption: 'Heel and toe drift (Fig. 4)',
    alt: 'Heel and toe drift of the deformed clips (paper Figure 4)' },
  { key: 'graph', caption: 'Motion graph',
    alt: 'The motion graph: its nodes and transition edges' },
]);

/**
 * The DOM side panel: status line, busy spinner, load and planning progress, Cancel button,
 * notes, error banner, scene selector, goal, last-plan summary, search tree toggle and
 * legend, database info and the graph pictures (with their full-size viewer). Holds no app
 * state; ModusApp drives it.
 */
export class Panel {
  /** @param {Document} doc */
  constructor(doc = document) {
    const $ = (id) => /** @type {HTMLElement} */ (doc.getElementById(id));
    this.root = /** @type {HTMLElement} */ (doc.querySelector('.panel'));
    this.status = $('status');
    this.statusRow = $('status-row');
    this.banner = $('banner');
    this.bannerText = $('banner-text');
    this.sceneSelect = /** @type {HTMLSelectElement} */ ($('scene-select'));
    this.goalLabel = $('goal-label');
    this.planButton = /** @type {HTMLButtonElement} */ ($('plan-button'));
    this.summary = $('summary');
    this.database = $('database');
    this.fileInput = /** @type {HTMLInputElement} */ ($('bvh-input'));
    this.defaultButton = /** @type {HTMLButtonElement} */ ($('default-db'));
    this.playButton = /** @type {HTMLButtonElement} */ ($('play-button'));
    this.scrubber = /** @type {HTMLInputElement} */ ($('scrubber'));
    this.timeLabel = $('time-label');
    this.modeLabel = $('mode-label');
    this.progress = $('progress');
    this.progressTrack = $('progress-track');
    this.progressFill = $('progress-fill');
    this.progressText = $('progress-text');
    this.cancelButton = /** @type {HTMLButtonElement} */ ($('cancel-button'));
    this.note = $('note');
    this.treeToggle = /** @type {HTMLInputElement} */ ($('tree-toggle'));
    this.treeInfo = $('tree-info');
    /** @type {string} kind of the current status (loading, ready, planning, playing, error) */
    this._kind = '';
    this.pictures = $('pictures');
    this.viewerDialog = /** @type {HTMLDialogElement} */ ($('picture-viewer'));
    this.viewerImage = /** @type {HTMLImageElement} */ ($('picture-viewer-image'));
    this.viewerCaption = $('picture-viewer-caption');
    /** @type {string[]} blob: URLs of the shown pictures, revoked when they are replaced */
    this._pictureUrls = [];

    $('banner-close').addEventListener('click', () => this.clearError());
    // The full-size picture closes on Esc (native for a modal dialog) or any click.
    this.viewerDialog.addEventListener('click', () => this.viewerDialog.close());
    this.viewerDialog.addEventListener('close', () => this.viewerImage.removeAttribute('src'));
  }

  /**
   * Sets the status text, which is exactly one of loading | ready | planning | playing |
   * "error: <message>" (tests and scripts read it).
   * @param {string} text
   */
  setStatus(text) {
    this.status.textContent = text;
    const kind = text.startsWith('error') ? 'error' : text;
    this.statusRow.dataset.state = kind;
    const busy = kind === 'loading' || kind === 'planning';
    document.body.classList.toggle('busy', busy);
    this.statusRow.setAttribute('aria-busy', String(busy));
    this.planButton.disabled = busy;
    this.sceneSelect.disabled = busy || this.sceneSelect.options.length === 0;
    this.fileInput.disabled = busy;
    this.defaultButton.disabled = busy;
    // A new busy phase starts without the last one's progress.
    if (kind !== this._kind || !busy) this.progress.hidden = true;
    this._kind = kind;
    this.cancelButton.hidden = kind !== 'planning';
    this.setCancelling(false);
  }

  /** The Cancel button while a cancel is on its way (disabled, "Cancelling…"). @param {boolean} on */
  setCancelling(on) {
    this.cancelButton.disabled = on || this._kind !== 'planning';
    this.cancelButton.textContent = on ? 'Cancelling…' : 'Cancel';
  }

  /**
   * Shows a running plan's progress under the status line: time used of the time limit as
   * the bar, and expansions, best distance to the goal and elapsed time as text.
   * @param {{done: number, total: number, expansions?: number, bestDistance?: number | null,
   *   elapsedMs?: number, solutions?: number}} progress
   */
  showPlanProgress({ done, total, expansions, bestDistance, elapsedMs, solutions }) {
    const fraction = total > 0 ? Math.min(Math.max(done / total, 0), 1) : 0;
    const parts = [`${fmt(expansions, 0)} expansions`];
    if (typeof bestDistance === 'number' && Number.isFinite(bestDistance)) parts.push(`best ${fmt(bestDistance, 2)} m`);
    if (typeof solutions === 'number' && solutions > 0) parts.push(`${fmt(solutions, 0)} found`);
    parts.push(`${fmt((elapsedMs ?? done) / 1000, 1)} s`);
    this._showBar('Planning time used', fraction, parts.join(' · '));
  }

  /** A short note under the status line (e.g. "Cancelled."), until the next action. @param {string} text */
  showNote(text) {
    this.note.textContent = text;
    this.note.hidden = false;
  }

  clearNote() {
    this.note.hidden = true;
    this.note.textContent = '';
  }

  /**
   * The search tree's counts next to its toggle; null: no tree.
   * @param {{nodes: number, solutions: number, manipulation?: Float32Array} | null} tree
   * @param {{culled_nodes?: number} | null} [summary]  The plan's summary (for the culled count).
   */
  showTreeInfo(tree, summary = null) {
    if (!tree) {
      this.treeInfo.textContent = 'Drawn after a plan.';
      return;
    }
    const other = (tree.manipulation?.length ?? 0) / 4; // nodes whose partial motion lays a layer
    const parts = [`${fmt(tree.nodes, 0)} nodes`];
    if (other > 0) parts.push(`${fmt(other, 0)} manipulation`);
    if (typeof summary?.culled_nodes === 'number' && summary.culled_nodes > 0) {
      parts.push(`${fmt(summary.culled_nodes, 0)} culled`);
    }
    parts.push(`${fmt(tree.solutions, 0)} solution${tree.solutions === 1 ? '' : 's'}`);
    this.treeInfo.textContent = parts.join(' · ');
  }

  /**
   * Shows the progress of a database load under the status line (hidden again when the
   * status leaves `loading`). Single-step stages that are not done yet show a moving bar.
   * @param {{stage: string, done: number, total: number}} progress
   */
  showProgress({ stage, done, total }) {
    const counted = total > 1;
    const fraction = total > 0 ? Math.min(Math.max(done / total, 0), 1) : 0;
    const indeterminate = !counted && fraction < 1;
    this._showBar('Loading', indeterminate ? null : fraction, counted ? `${stage} ${done} / ${total}` : `${stage}…`);
  }

  /**
   * The progress bar and its text; a null fraction is a moving (indeterminate) bar.
   * @param {string} label @param {number | null} fraction @param {string} text
   */
  _showBar(label, fraction, text) {
    this.progressText.textContent = text;
    this.progressTrack.setAttribute('aria-label', label);
    this.progressTrack.classList.toggle('indeterminate', fraction === null);
    this.progressFill.style.width = fraction === null ? '' : `${(fraction * 100).toFixed(1)}%`;
    if (fraction === null) this.progressTrack.removeAttribute('aria-valuenow');
    else this.progressTrack.setAttribute('aria-valuenow', String(Math.round(fraction * 100)));
    this.progressTrack.setAttribute('aria-valuetext', text);
    this.progress.hidden = false;
  }

  /** @param {string} message */
  showError(message) {
    this.bannerText.textContent = message;
    this.banner.hidden = false;
  }

  clearError() {
    this.banner.hidden = true;
  }

  /**
   * The scene selector; a `current` not among `names` (a scene set by a script) is listed too.
   * @param {string[]} names @param {string} current
   */
  setScenes(names, current) {
    const options = names.map((name) => new Option(name, name, false, name === current));
    if (current && !names.includes(current)) options.push(new Option(`${current} (script)`, current, false, true));
    this.sceneSelect.replaceChildren(...options);
  }

  /** @param {number} x @param {number} z */
  setGoal(x, z) {
    this.goalLabel.textContent = `x ${x.toFixed(2)}  z ${z.toFixed(2)} m`;
  }

  /**
   * Shows the last plan's summary (success or failure); null clears it.
   * @param {object | null} summary  PlanSummary from the module.
   */
  showSummary(summary) {
    if (!summary) {
      this.summary.replaceChildren(muted('No plan yet.'));
      return;
    }
    const cancelled = !summary.success && summary.reason === 'cancelled';
    const rows = summary.success
      ? [
        ['Result', 'success'],
        ['Frames', fmt(summary.frames, 0)],
        ['Duration', unit(summary.duration_s, 2, 's')],
        ['Plan time', unit(summary.plan_ms, 0, 'ms')],
        ['Goal error', unit(summary.goal_error_m, 3, 'm')],
        ['Collisions', fmt(summary.collisions, 0)],
        ['Deformed steps', fmt(summary.deformed_steps, 0)],
        ['Foot slide (plan / source)', slide(summary.foot_slide_mps, summary.source_foot_slide_mps)],
        ['Expansions', fmt(summary.expansions, 0)],
      ]
      : [
        ['Result', cancelled ? 'cancelled' : 'failed'],
        ['Plan time', unit(summary.plan_ms, 0, 'ms')],
        ['Expansions', fmt(summary.expansions, 0)],
      ];
    if (summary.success && Array.isArray(summary.doors)) rows.push(...doorRows(summary.doors));
    if (Array.isArray(summary.modes) && summary.modes.length > 0) {
      rows.push(['Modes', compressModes(summary.modes)]);
    }
    const list = document.createElement('dl');
    list.className = 'facts';
    for (const [key, value] of rows) {
      const dt = document.createElement('dt');
      dt.textContent = key;
      const dd = document.createElement('dd');
      dd.textContent = value;
      if (key === 'Result') dd.className = summary.success ? 'good' : cancelled ? 'muted-value' : 'bad';
      if (key === 'Collisions' && summary.collisions > 0) dd.className = 'bad';
      if (key === 'Modes') dd.className = 'wrap';
      list.append(dt, dd);
    }
    this.summary.replaceChildren(list);
    if (!summary.success && summary.reason && !cancelled) {
      const reason = muted(String(summary.reason));
      reason.classList.add('reason');
      this.summary.append(reason);
    }
  }

  /**
   * The mode of the frame shown, in the playback bar ("open · hand on handle"); null hides it.
   * @param {string | null} mode @param {boolean} contact  whether a hand holds a door's handle
   */
  showFrameMode(mode, contact) {
    const text = mode ? (contact ? `${mode} · hand on handle` : mode) : '';
    if (this.modeLabel.textContent !== text) this.modeLabel.textContent = text;
    this.modeLabel.hidden = !mode;
    this.modeLabel.dataset.mode = mode ?? '';
  }

  /**
   * @param {object} graph   GraphSummary.
   * @param {string} source  Where the clips came from, e.g. "cmu69" or "3 files".
   * @param {string[]} clipNames
   * @param {object} [how]   How the graph came to be (DatabaseInfo fields).
   * @param {'file' | 'built'} [how.graphSource]
   * @param {number} [how.graphMs]
   * @param {string} [how.graphFileError]  Why a graph file was not used.
   */
  showDatabase(graph, source, clipNames, { graphSource, graphMs, graphFileError } = {}) {
    const ms = Number.isFinite(graphMs) ? graphMs : graph.build_ms;
    const took = Number.isFinite(ms) ? ` in ${fmt(ms, 0)} ms` : '';
    const origin = graphSource === 'file' ? `loaded from graph file${took}` : took ? `built${took}` : '';
    const line = document.createElement('p');
    line.textContent = `${source}: ${fmt(graph.clips ?? clipNames.length, 0)} clips, ` +
      `${fmt(graph.frames, 0)} frames, ${fmt(graph.nodes, 0)} nodes, ${fmt(graph.edges, 0)} edges` +
      (origin ? `, ${origin}` : '');
    line.dataset.graphSource = graphSource ?? '';
    const parts = [line];
    if (graphFileError) {
      const note = muted('Graph file not used; built instead.');
      note.classList.add('note');
      note.title = graphFileError;
      parts.push(note);
    }
    const clips = muted(clipNames.join(', '));
    clips.classList.add('clips');
    parts.push(clips);
    this.database.replaceChildren(...parts);
  }

  /**
   * Shows the graph pictures as thumbnails (blob: URL images, never markup); a click opens
   * one full size. null shows `error` (or nothing to show) instead.
   * @param {Record<string, string> | null} plots  SVG text by PICTURES key.
   * @param {string} [error]
   */
  showPictures(plots, error) {
    this.viewerDialog.close();
    for (const url of this._pictureUrls) URL.revokeObjectURL(url);
    this._pictureUrls = [];
    const items = plots ? PICTURES.filter(({ key }) => typeof plots[key] === 'string') : [];
    if (items.length === 0) {
      this.pictures.replaceChildren(muted(error ? `No pictures: ${error}` : 'No pictures.'));
      return;
    }
    const thumbs = items.map(({ key, caption, alt }) => {
      const url = URL.createObjectURL(new Blob([plots[key]], { type: 'image/svg+xml' }));
      this._pictureUrls.push(url);
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'thumb';
      button.dataset.picture = key;
      button.title = `${caption}: click to enlarge`;
      const img = document.createElement('img');
      img.src = url;
      img.alt = alt;
      img.decoding = 'async';
      const label = document.createElement('span');
      label.className = 'thumb-caption';
      label.textContent = caption;
      button.append(img, label);
      button.addEventListener('click', () => this.showPicture(url, caption, alt, img.naturalWidth / img.naturalHeight));
      return button;
    });
    this.pictures.replaceChildren(...thumbs);
  }

  /**
   * Opens one picture full size in the overlay.
   * @param {string} url @param {string} caption @param {string} alt
   * @param {number} [aspect]  width / height, to fill the window (SVG scales up sharply)
   */
  showPicture(url, caption, alt, aspect) {
    if (Number.isFinite(aspect) && aspect > 0) this.viewerImage.style.setProperty('--aspect', String(aspect));
    else this.viewerImage.style.removeProperty('--aspect');
    this.viewerImage.src = url;
    this.viewerImage.alt = alt;
    this.viewerCaption.textContent = caption;
    if (!this.viewerDialog.open) this.viewerDialog.showModal();
  }
}

/** @param {string} text */
function muted(text) {
  const p = document.createElement('p');
  p.className = 'muted';
  p.textContent = text;
  return p;
}

/** @param {unknown} value @param {number} digits */
function fmt(value, digits) {
  return typeof value === 'number' && Number.isFinite(value)
    ? value.toLocaleString('en-US', { minimumFractionDigits: digits, maximumFractionDigits: digits })
    : '–';
}

function unit(value, digits, suffix) {
  const text = fmt(value, digits);
  return text === '–' ? text : `${text} ${suffix}`;
}

/** "78.8°" @param {unknown} value */
function degrees(value) {
  const text = fmt(value, 1);
  return text === '–' ? text : `${text}°`;
}

/** "0.320 / 0.341 m/s" @param {unknown} plan @param {unknown} source */
function slide(plan, source) {
  const a = fmt(plan, 3);
  const b = fmt(source, 3);
  return a === '–' && b === '–' ? '–' : `${a} / ${b} m/s`;
}

/**
 * Summary rows of a plan's doors: the widest each stood open and its angle when the
 * character passed the doorway ("not passed" when it did not); one door's rows say "Door".
 * @param {{name?: string, max_angle_deg?: number, angle_at_passage_deg?: number | null, passed?: boolean}[]} doors
 * @returns {[string, string][]}
 */
function doorRows(doors) {
  return doors.flatMap((door, i) => {
    const label = doors.length === 1 ? 'Door' : `Door ${door.name ?? i}`;
    const passage = door.passed === false || door.angle_at_passage_deg === null ? 'not passed'
      : degrees(door.angle_at_passage_deg);
    return [[`${label} opened`, degrees(door.max_angle_deg)], [`${label} at passage`, passage]];
  });
}

/** "walk, walk, turn" → "walk ×2 → turn" @param {string[]} modes */
function compressModes(modes) {
  const runs = [];
  for (const mode of modes) {
    const last = runs[runs.length - 1];
    if (last && last.mode === mode) last.count++;
    else runs.push({ mode, count: 1 });
  }
  return runs.map(({ mode, count }) => (count > 1 ? `${mode} ×${count}` : mode)).join(' → ');
}
