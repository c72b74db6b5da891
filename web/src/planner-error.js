/**
 * A failed planner request. `summary` is set when a plan ran but did not succeed
 * (the module's PlanSummary, with `success: false` and usually a `reason`).
 */
export class PlannerError extends Error {
  /**
   * @param {string} message
   * @param {object} [summary]
   */
  constructor(message, summary) {
    super(message);
    this.name = 'PlannerError';
    /** @type {object | undefined} */
    this.summary = summary;
  }
}
