// Message protocol between the page (PlannerClient) and the planner worker.
//
// The page sends one request at a time or several; every request carries a numeric `id`
// and gets exactly one response with the same `id`:
//
//   page → worker   { id, type: 'init' | 'setScene' | 'plan' | 'loadClips' | 'cancel', ...fields }
//   worker → page   { id, ok: true, result }   or   { id, ok: false, error }
//
// While a long request runs (`init`, `loadClips`, `plan`) the worker also posts any number
// of progress messages for it, before its response (see ProgressMessage below):
//
//   worker → page   { type: 'progress', requestId, stage, done, total, ...stage fields }
//
// Responses never carry `type`; progress messages never carry `id`.
//
// Requests are handled in the order they arrive (the worker queues them), so a `plan`
// sent after a `setScene` always sees that scene. The one exception is `cancel`: it is
// served at once, beside the queue. A plan runs in slices of ~25 ms (planBegin, then
// planContinue) and the worker reads its messages between slices, so a cancel reaches the
// running plan within a slice; that plan then fails with reason "cancelled" (an error
// response with the summary, like any failed plan).
//
// Large arrays in results (motion, path, door tracks, frame modes, contact, mannequin) are
// copies of the module's heap views, moved with the postMessage transfer list: the wasm heap
// itself is never transferred.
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
  CANCEL: 'cancel',
});

/**
 * Stages named in progress messages, in the order they happen. `init` goes through all of
 * them but PLANNING (LOADING_GRAPH when a graph file is there, then BUILDING_GRAPH only if
 * that file did not fit); `loadClips` skips FETCHING and LOADING_GRAPH (picked files always
 * build); `plan` only has PLANNING.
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
  /** A plan's search, after each slice that did not finish it (a plan done within its first
   *  slice reports nothing); done/total are elapsed / time-limit milliseconds, and the
   *  message also carries PlanningProgress fields. */
  PLANNING: 'planning',
});

/**
 * Progress of a running `init`, `loadClips` or `plan` request. `done` of `total` units of
 * `stage` are finished (0 ≤ done ≤ total); for the loading stages a stage's first message
 * has done 0, its last done = total. Single-step stages (total 1) cannot report anything in
 * between. `planning` messages add the PlanningProgress fields.
 * @typedef {object} ProgressMessage
 * @property {'progress'} type
 * @property {number} requestId   `id` of the request this is about.
 * @property {string} stage       One of ProgressStage.
 * @property {number} done
 * @property {number} total
 */

/**
 * Extra fields of a `planning` progress message (the module's PlanProgress).
 * @typedef {object} PlanningProgress
 * @property {number} expansions         Search nodes expanded so far.
 * @property {number} frontier           Nodes waiting in the frontier.
 * @property {number | null} bestDistance  Closest any node came to the goal so far, metres.
 * @property {number} solutions          Solutions found so far (the search is anytime).
 * @property {number} elapsedMs          Planning time so far, ms.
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
 * Set the scene (obstacles, start, goal) used by subsequent plans. Answered with a SceneInfo.
 * @typedef {object} SetSceneRequest
 * @property {number} id
 * @property {'setScene'} type
 * @property {object} scene Scene object in the assets/scenes/*.json format.
 */

/**
 * Result of `setScene`: the scene as the planner tests it, for drawing, and the task's modes.
 * @typedef {object} SceneInfo
 * @property {SceneGeometry} geometry
 * @property {string[]} modes
 */

/**
 * The scene as the planner tests it (the core's scene_geometry_json): every box, walls
 * included, as the oriented box it is, and every door's hinge and leaf. Metres and radians; a
 * yaw is a three.js rotation.y of the box's own frame (its +X along half_size[0]).
 * @typedef {object} SceneGeometry
 * @property {string} name
 * @property {{min: [number, number], max: [number, number]} | null} bounds
 * @property {BoxGeometry[]} boxes   Named "boxes[i]" and "walls[i]" after their place in the scene file.
 * @property {DoorGeometry[]} doors  In scene order.
 */

/**
 * @typedef {object} BoxGeometry
 * @property {string} name
 * @property {[number, number]} center     x, z on the floor.
 * @property {[number, number]} half_size  Along the box's own x and z.
 * @property {number} height               From the floor up.
 * @property {number} yaw
 */

/**
 * A hinged door: its leaf turns about the hinge, standing at yaw closed_yaw + opening_turn *
 * angle at an opening angle (0 closed); `poses` give the leaf's box, its footprint's corners
 * and the handle's grip at a few angles (the first closed, the last the widest).
 * @typedef {object} DoorGeometry
 * @property {string} name
 * @property {number} width
 * @property {number} thickness
 * @property {number} height
 * @property {number} max_angle
 * @property {number} handle_depth   How far the grip stands off the leaf's face.
 * @property {[number, number, number]} hinge
 * @property {number} closed_yaw
 * @property {1 | -1} opening_turn
 * @property {{angle: number, leaf: BoxGeometry, corners: [number, number][], handle: [number, number, number],
 *   back_handle: [number, number, number]}[]} poses  handle: the front face's grip; back_handle: the back face's
 */

/**
 * Plan from the scene start to a goal on the ground.
 * @typedef {object} PlanRequest
 * @property {number} id
 * @property {'plan'} type
 * @property {number} x          Goal x (metres).
 * @property {number} z          Goal z (metres).
 * @property {number} seed       Random seed (the page uses 1).
 * @property {number} timeLimit  Planning time limit in seconds (the page uses 10, and 30 for
 *                               scenes with doors).
 */

/**
 * Cancel plans: the running one (it finishes with reason "cancelled" after its current
 * slice) and the queued ones (they finish the same way as soon as they begin); only
 * plan `requestId` when that is given. Answered at once, before the cancelled plans, with
 * `{cancelled: [their ids]}` (empty when there was no plan to cancel).
 * @typedef {object} CancelRequest
 * @property {number} id
 * @property {'cancel'} type
 * @property {number} [requestId]  `id` of the one plan request to cancel.
 */

/**
 * Replace the database with these clips and build the graph (never from a graph file). If any clip fails to load
 * or the graph fails to build, the previous database stays in use.
 * @typedef {object} LoadClipsRequest
 * @property {number} id
 * @property {'loadClips'} type
 * @property {ClipSource[]} clips
 */

/** @typedef {InitRequest | SetSceneRequest | PlanRequest | LoadClipsRequest | CancelRequest} Request */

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
 * @property {DoorTrack[]} doors      One track per door of the scene, in scene order (empty without doors).
 * @property {string[]} modeNames     The task's modes (the scene's task.modes; ["locomotion"] without a task).
 * @property {Int32Array} frameModes  Per frame: the mode it was made in, as an index into modeNames.
 * @property {Int32Array} contact     Per frame: the door (index into doors) a hand holds, -1 for none.
 * @property {SearchTree | null} tree The plan's search tree (null if the module could not give it).
 */

/**
 * How one door of the scene moves during a planned motion.
 * @typedef {object} DoorTrack
 * @property {string} name          The door's name in the plan summary ("doors[0]", …).
 * @property {Float32Array} angles  Opening angle per frame, radians (0 closed; the scene's
 *                                  hinge and opens fields give the direction).
 */

/**
 * The search tree of a plan (planner.searchTree(), the paper's Figure 3), compact: every
 * node's partial motion as its ground projection, one straight segment start → end
 * (x0, z0, x1, z1 per node, metres), in separate arrays the nodes whose partial motion only
 * moves the character (locomotion) and those that lay a layer on it (manipulation: reach,
 * open, release, …; the tree JSON's `layered`). Copies, transferred.
 * @typedef {object} SearchTree
 * @property {number} nodes              Number of tree nodes (without the start).
 * @property {number} solutions          Solutions the search found.
 * @property {Record<string, number>} skills  Nodes per skill name.
 * @property {Float32Array} locomotion   4 floats per node that only moves the character.
 * @property {Float32Array} manipulation 4 floats per node that lays a layer.
 * @property {Float32Array} solution     The chosen branch: x, z per point, start first (empty without a solution).
 */

/**
 * Error payload of a failed request.
 * @typedef {object} ErrorPayload
 * @property {string} message       Human-readable message (from the module when it produced one).
 * @property {object} [summary]     The PlanSummary, when a plan ran but failed (success:false;
 *                                  reason "cancelled" after a cancel).
 * @property {SearchTree | null} [tree]  The failed plan's search tree, when it ran.
 */

/**
 * @typedef {{ id: number, ok: true, result: * }} SuccessResponse
 * @typedef {{ id: number, ok: false, error: ErrorPayload }} ErrorResponse
 * @typedef {SuccessResponse | ErrorResponse} Response
 */
