/**
 * The DOM side panel: status line, busy spinner, error banner, scene selector, goal,
 * last-plan summary and database info. Holds no app state; ModusApp drives it.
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

    $('banner-close').addEventListener('click', () => this.clearError());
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
  }

  /** @param {string} message */
  showError(message) {
    this.bannerText.textContent = message;
    this.banner.hidden = false;
  }

  clearError() {
    this.banner.hidden = true;
  }

  /** @param {string[]} names @param {string} current */
  setScenes(names, current) {
    this.sceneSelect.replaceChildren(...names.map((name) => new Option(name, name, false, name === current)));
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
    const rows = summary.success
      ? [
        ['Result', 'success'],
        ['Frames', fmt(summary.frames, 0)],
        ['Duration', unit(summary.duration_s, 2, 's')],
        ['Plan time', unit(summary.plan_ms, 0, 'ms')],
        ['Goal error', unit(summary.goal_error_m, 3, 'm')],
        ['Collisions', fmt(summary.collisions, 0)],
        ['Expansions', fmt(summary.expansions, 0)],
      ]
      : [
        ['Result', 'failed'],
        ['Plan time', unit(summary.plan_ms, 0, 'ms')],
        ['Expansions', fmt(summary.expansions, 0)],
      ];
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
      if (key === 'Result') dd.className = summary.success ? 'good' : 'bad';
      if (key === 'Collisions' && summary.collisions > 0) dd.className = 'bad';
      list.append(dt, dd);
    }
    this.summary.replaceChildren(list);
    if (!summary.success && summary.reason) {
      const reason = muted(String(summary.reason));
      reason.classList.add('reason');
      this.summary.append(reason);
    }
  }

  /**
   * @param {object} graph   GraphSummary.
   * @param {string} source  Where the clips came from, e.g. "cmu69" or "3 files".
   * @param {string[]} clipNames
   */
  showDatabase(graph, source, clipNames) {
    const line = document.createElement('p');
    line.textContent = `${source}: ${fmt(graph.clips ?? clipNames.length, 0)} clips, ` +
      `${fmt(graph.frames, 0)} frames, ${fmt(graph.nodes, 0)} nodes, ${fmt(graph.edges, 0)} edges` +
      (Number.isFinite(graph.build_ms) ? `, built in ${fmt(graph.build_ms, 0)} ms` : '');
    const clips = muted(clipNames.join(', '));
    clips.classList.add('clips');
    this.database.replaceChildren(line, clips);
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
