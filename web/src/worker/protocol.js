// Message protocol between the page (PlannerClient) and the planner worker.
//
// The page sends one request at a time or several; every request carries a numeric `id`
// and gets exactly one response with the same `id`:
//
//   page → worker   { id, type: 'init' | 'setScene' | 'plan' | 'loadClips', ...fields }
//   worker → page   { id, ok: true, result }   or   { id, ok: false, error }
//
// While a long request runs (`init`, `loadClips`) the worker also posts any number of
// progress messages for it, before its response (see ProgressMessage below):
//
//   worker → page   { type: 'progress', requestId, stage, done, total }
//
// Responses never carry `type`; progress messages never carry `id`.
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
 * Stages named in progress messages, in the order they happen. `init` goes through all of
 * them (LOADING_GRAPH when a graph file is there, then BUILDING_GRAPH only if that file did
 * not fit); `loadClips` skips FETCHING and LOADING_GRAPH (picked files always build).
 */
export const ProgressStage = Object.freeze({
  /** Fetching the manifest, then its clips and the graph file; done/total count files. */
  FETCHING: 'fetching',
  /** Parsing the BVH clips (planner.addClip); done/total count clips. */
  PARSING: 'parsing',
  /** Loading the prebuilt graph file (planner.loadGraph); one step (0 of 1, then 1 of 1). */
  LOADING_GRAPH: 'loading graph',
  /** Building the motion graph (planner.buildGraph); one step. */
  BUILDING_GRAPH: 'building graph',
  /** Drawing the graph pictures (planner.graphPlots); one step. */
  DRAWING: 'drawing pictures',
});

/**
 * Progress of a running `init` or `loadClips` request. `done` of `total` units of `stage`
 * are finished (0 ≤ done ≤ total); a stage's first message has done 0, its last done = total.
 * Single-step stages (total 1) cannot report anything in between.
 * @typedef {object} ProgressMessage
 * @property {'progress'} type
 * @property {number} requestId   `id` of the request this is about.
 * @property {string} stage       One of ProgressStage.
 * @property {number} done
 * @property {number} total
 */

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
 * Load the default database: fetch the manifest and its BVH files, and load the motion graph
 * from `graph.bin` next to the manifest (made by `modus graph --out`); when that file is
 * missing or does not fit the clips (other version, other data, corrupt), build the graph.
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
 * Replace the database with these clips and build the graph (never from a graph file). If any clip fails to load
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
 * @property {object} graph               GraphSummary from loadGraph() or buildGraph() (clips, frames, fps, nodes,
 *                                        edges, build_ms, …).
 * @property {'file' | 'built'} graphSource  'file': loaded from graph.bin; 'built': built from the clips.
 * @property {number} graphMs             Wall time of that load or build in the worker, ms.
 * @property {string} [graphFileError]    Set when a graph file was there but not used (why: the module's message).
 * @property {GraphPlots | null} plots    The graph pictures, null when the module could not draw them.
 * @property {string} [plotsError]        Why `plots` is null.
 * @property {SkeletonJoint[]} joints     Skeleton joints; bone k of the motion is joints[k].
 * @property {ArrayBuffer} mannequin      GLB bytes of the skinned mannequin (a copy).
 * @property {string[]} clipNames         Names of the clips in the database.
 * @property {string} [database]          Database name from the manifest (init only).
 */

/**
 * Pictures of the motion graph (planner.graphPlots()): standalone SVG documents (text). Show
 * them as images (data: or blob: URLs), never as markup in the page.
 * @typedef {object} GraphPlots
 * @property {string} deformation_fan  The paper's Figure 5: a clip's deformed variants.
 * @property {string} foot_drift       The paper's Figure 4: heel and toe drift.
 * @property {string} graph            The motion graph itself.
 */

/**
 * Result of `plan`.
 * @typedef {object} PlanResult
 * @property {object} summary         PlanSummary from the module (success, frames, duration_s, plan_ms,
 *                                    goal_error_m, collisions, modes, deformed_steps, foot_slide_mps,
 *                                    source_foot_slide_mps, tree_nodes, …).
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
