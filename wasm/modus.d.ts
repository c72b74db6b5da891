// Types of the WebAssembly module built from wasm/bindings.cpp (Emscripten 3.1.6 has no
// --emit-tsd, so this file is written by hand and must follow the bindings).
//
// Every method that can fail returns JSON text: its result, or {"error": "..."} (ErrorReply)
// when it failed; C++ exceptions never escape.
// Views returned by *View() point into the wasm heap: copy them (new Float32Array(view))
// before the next call into the module, and transfer the copy, never the view.

/** What every method that can fail answers with when it failed. */
export interface ErrorReply {
  error: string; // names the file and line, or the field, where the input is wrong
}

/** A box as the planner tests it; yaw is a three.js rotation.y of its own frame. */
export interface BoxGeometry {
  name: string; // "boxes[0]", "walls[1]", a door's "doors[0]"
  center: [number, number]; // x, z
  half_size: [number, number]; // along the box's own x and z
  height: number;
  yaw: number; // radians
}

/** A door as the planner tests it: the leaf stands at yaw closed_yaw + opening_turn * angle. */
export interface DoorGeometry {
  name: string;
  width: number;
  thickness: number;
  height: number;
  max_angle: number; // radians
  handle_depth: number;
  hinge: [number, number, number];
  closed_yaw: number;
  opening_turn: 1 | -1;
  poses: {
    angle: number;
    leaf: BoxGeometry;
    corners: [number, number][];
    handle: [number, number, number]; // the front face's grip
    back_handle: [number, number, number]; // the back face's
  }[];
}

export interface SceneGeometry {
  name: string;
  bounds: { min: [number, number]; max: [number, number] } | null;
  boxes: BoxGeometry[];
  doors: DoorGeometry[];
}

/** setScene's answer. */
export interface SceneInfo {
  geometry: SceneGeometry;
  modes: string[]; // the task's modes
}

export interface GraphSummary {
  clips: number;
  frames: number;
  fps: number;
  nodes: number;
  edges: number;
  build_ms: number;
  [key: string]: unknown;
}

export interface DoorSummary {
  name: string; // "doors[0]", ...
  max_angle_deg: number; // the widest the door stood open
  angle_at_passage_deg: number | null; // its angle when the root crossed the doorway; null: never crossed
  clearance_at_passage_m: number | null; // the body's smallest distance to the leaf while crossing; null: never crossed
  passed: boolean;
}

export interface SkillStats {
  skill: string;
  from: string; // the mode the skill starts from
  calls: number;
  children: number;
  ms: number;
}

export interface PlanSummary {
  success: boolean;
  reason?: string; // set when success is false
  modes: string[]; // mode of each partial motion, in order
  frames: number;
  duration_s: number;
  plan_ms: number;
  expansions: number;
  goal_error_m: number;
  collisions: number;
  skill_stats: SkillStats[];
  self_collisions?: number; // successful plans
  // Successful plans in scenes with doors: the first door's figures, and every door's.
  door_max_angle_deg?: number;
  door_angle_at_passage_deg?: number | null;
  passed_doorway?: boolean;
  doors?: DoorSummary[];
  hand_target_error_m?: number; // the largest grip-to-handle distance over the contact frames
  contact_frames?: number; // frames in which a hand holds a handle
  [key: string]: unknown;
}

export interface SkeletonJoint {
  name: string;
  parent: number; // -1 for the root
  offset: [number, number, number]; // metres, in the parent's frame
}

export declare class Planner {
  constructor();
  /** Adds one BVH clip (text). frames [firstFrame, lastFrame] are source-file frame indices;
   *  -1 for lastFrame means "to the end". Returns {} or ErrorReply (naming the clip and line). */
  addClip(name: string, bvhText: string, label: string, firstFrame: number, lastFrame: number): string;
  clearClips(): void;
  /** Builds the motion graph from the clips added so far; returns GraphSummary JSON or {"error"}. */
  buildGraph(): string;
  /** Loads a graph file made by `modus graph --out` for the clips added so far (bytes of the
   *  file); returns GraphSummary JSON or {"error"} (wrong version, other motion data, corrupt). */
  loadGraph(bytes: Uint8Array | ArrayBuffer): string;
  /** {"deformation_fan", "foot_drift", "graph"}: SVG documents (text) picturing the graph, or {"error"}. */
  graphPlots(): string;
  /** Sets the scene, its task and its start for the following plans (JSON text, format in
   *  README). Returns SceneInfo (the scene as the planner tests it, the task's modes) or
   *  ErrorReply naming the line and field. */
  setScene(sceneJson: string): string;
  /** Plans from the scene's start to (goalX, goalZ) (metres) in one call. Returns PlanSummary JSON
   *  (now also: culled_nodes, frontier_max, skill_calls, solutions, mode_frames, deformed_steps). */
  plan(goalX: number, goalZ: number, seed: number, timeLimitS: number): string;
  /** Sliced planning: planBegin returns {} or ErrorReply; then call planContinue(sliceMs) until
   *  its JSON has done: true (it is then the PlanSummary plus done); before that it is
   *  PlanProgress {done: false, expansions, frontier, best_distance_m, elapsed_ms, solutions}.
   *  planCancel() makes the next planContinue finish with reason "cancelled". */
  planBegin(goalX: number, goalZ: number, seed: number, timeLimitS: number): string;
  planContinue(sliceMs: number): string;
  planCancel(): void;
  /** The last plan's search tree: {nodes: [{parent, mode, skill, layered, from: [x, z], to: [x, z]}],
   *  solution_path: [[x, z], ...], solutions}; parent -1 is the start (paper Figure 3). */
  searchTree(): string;
  /** {"joints": SkeletonJoint[]} of the database skeleton, metres; ErrorReply without a graph. */
  skeletonJson(): string;
  /** Frames per second of the planned motion (60). */
  motionFps(): number;
  motionFrames(): number;
  /** Floats per frame: 3 (root position, metres) + 4 * joints (local quaternion x, y, z, w). */
  motionStride(): number;
  motionView(): Float32Array;
  /** Ground-projected root per frame: x, z pairs. */
  pathView(): Float32Array;
  /** Doors with a track in the last successful plan (the scene's doors, in scene order). */
  doorCount(): number;
  /** The opening angle of door `door` per frame of the last plan, radians (0 closed); empty
   *  for a door index out of range. */
  doorAngleView(door: number): Float32Array;
  /** Per frame of the last plan: the mode it was made in, as an index into modeNames(). */
  frameModeView(): Int32Array;
  /** Per frame of the last plan: the door whose handle a hand holds, -1 for none. */
  contactView(): Int32Array;
  /** JSON array of the last plan's mode names (the task's modes, e.g. ["locomotion"]). */
  modeNames(): string;
  /** A skinned mannequin of the database skeleton as GLB bytes (load with GLTFLoader.parse). */
  mannequinGlb(): Uint8Array;
  delete(): void;
}

export interface ModusModule {
  Planner: typeof Planner;
}

declare const createModus: (options?: { wasmBinary?: ArrayBuffer | Uint8Array }) => Promise<ModusModule>;
export default createModus;
