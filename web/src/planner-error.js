/**
 * A failed planner request. `summary` is set when a plan ran but did not succeed
 * (the module's PlanSummary, with `success: false` and usually a `reason`; "cancelled"
 * after a cancel, see `cancelled`), `tree` then holds that plan's search tree.
 */
export class PlannerError extends Error {
  /**
   * @param {string} message
   * @param {object} [summary]
   * @param {import('./worker/protocol.js').SearchTree | null} [tree]
   */
  constructor(message, summary, tree) {
    super(message);
    this.name = 'PlannerError';
    /** @type {object | undefined} */
    this.summary = summary;
    /** @type {import('./worker/protocol.js').SearchTree | null | undefined} */
    this.tree = tree;
  }

  /** True when the plan was stopped by a cancel (not a failure of the planner). */
  get cancelled() {
    return this.summary?.reason === 'cancelled';
  }
}
