// Message protocol between the page (PlannerClient) and the planner worker.
//
// The page sends one request at a time or several; every request carries a numeric `id`
// and gets exactly one response with the same `id`:
//
//   page → worker   { id, type: 'init' | 'setScene' | 'plan' | 'loadClips', ...fields }
//   worker → page   { id, ok: true, result }   or   { id, ok: false, error }
//
// Requests are handled in the order they arrive (the worker queues them), so a `plan`
// sent after a `setScene` always sees that scene.
//
// Large arrays in results (motion, path, mannequin) are copies of the module's heap views,
// moved with the postMessage transfer list: the wasm heap itself is never transferred.
//
// An error never kills the worker: every module failure (non-empty error string, JSON with
// "error", plan summary with success:false, thrown exception) becomes an error response,
// and the next request is served normally (a module that aborted is re-created first).

/** Request types, as constants so both sides spell them the same way. */
export const RequestType = Object.freeze({
  INIT: 'init',
  SET_SCENE: 'setScene',
  PLAN: 'plan',
  LOAD_CLIPS: 'loadClips',
});

/**
 * One BVH clip of a database.
 * @typedef {object} ClipSource
 * @property {string} name        Clip name (usually the file name without extension).
 * @property {string} text        BVH file contents.
 * @property {string} [label]     Motion label (e.g. "straight", "sharp-left"); defaults to `name`.
 * @property {number} [firstFrame] First source-file frame to use (default 1: frame 0 of the
 *                                 CMU/cgspeed files is a reference pose).
 * @property {number} [lastFrame]  Last source-file frame, -1 = to the end (default -1).
 */

/**
 * Load the default database: fetch the manifest and its BVH files, build the motion graph.
 * @typedef {object} InitRequest
 * @property {number} id
 * @property {'init'} type
 * @property {string} manifestUrl Absolute URL of mocap/manifest.json (clip files are relative to it).
 */

/**
 * Set the scene (obstacles, start, goal) used by subsequent plans.
 * @typedef {object} SetSceneRequest
 * @property {number} id
 * @property {'setScene'} type
 * @property {object} scene Scene object in the assets/scenes/*.json format.
 */

/**
 * Plan from the scene start to a goal on the ground.
 * @typedef {object} PlanRequest
 * @property {number} id
 * @property {'plan'} type
 * @property {number} x          Goal x (metres).
 * @property {number} z          Goal z (metres).
 * @property {number} seed       Random seed (the page uses 1).
 * @property {number} timeLimit  Planning time limit in seconds (the page uses 10).
 */

/**
 * Replace the database with these clips and rebuild the graph. If any clip fails to load
 * or the graph fails to build, the previous database stays in use.
 * @typedef {object} LoadClipsRequest
 * @property {number} id
 * @property {'loadClips'} type
 * @property {ClipSource[]} clips
 */

/** @typedef {InitRequest | SetSceneRequest | PlanRequest | LoadClipsRequest} Request */

/**
 * One joint of the database skeleton (from planner.skeletonJson()).
 * @typedef {object} SkeletonJoint
 * @property {string} name
 * @property {number} parent   Index of the parent joint, -1 for the root.
 * @property {[number, number, number]} offset  Metres, in the parent's frame.
 */

/**
 * Result of `init` and `loadClips`: what the page needs to show the character.
 * @typedef {object} DatabaseInfo
 * @property {object} graph               GraphSummary from buildGraph() (clips, frames, fps, nodes, edges, build_ms, …).
 * @property {SkeletonJoint[]} joints     Skeleton joints; bone k of the motion is joints[k].
 * @property {ArrayBuffer} mannequin      GLB bytes of the skinned mannequin (a copy).
 * @property {string[]} clipNames         Names of the clips in the database.
 * @property {string} [database]          Database name from the manifest (init only).
 */

/**
 * Result of `plan`.
 * @typedef {object} PlanResult
 * @property {object} summary         PlanSummary from the module (success, frames, duration_s, plan_ms,
 *                                    goal_error_m, collisions, modes, …).
 * @property {Float32Array} motion    frames × stride floats: root position (3) + joint quaternions (4 × joints, x y z w).
 * @property {number} stride          Floats per frame.
 * @property {number} frames          Number of frames.
 * @property {number} fps             Frames per second of the motion (60).
 * @property {Float32Array} path      Ground path: x, z pairs, one per frame.
 */

/**
 * Error payload of a failed request.
 * @typedef {object} ErrorPayload
 * @property {string} message       Human-readable message (from the module when it produced one).
 * @property {object} [summary]     The PlanSummary, when a plan ran but failed (success:false).
 */

/**
 * @typedef {{ id: number, ok: true, result: * }} SuccessResponse
 * @typedef {{ id: number, ok: false, error: ErrorPayload }} ErrorResponse
 * @typedef {SuccessResponse | ErrorResponse} Response
 */
