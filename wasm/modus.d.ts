// Types of the WebAssembly module built from wasm/bindings.cpp (Emscripten 3.1.6 has no
// --emit-tsd, so this file is written by hand and must follow the bindings).
//
// Every method that can fail returns a string: "" (or a JSON object without "error") on
// success, otherwise an error message / {"error": "..."}; C++ exceptions never escape.
// Views returned by *View() point into the wasm heap: copy them (new Float32Array(view))
// before the next call into the module, and transfer the copy, never the view.

export interface GraphSummary {
  clips: number;
  frames: number;
  fps: number;
  nodes: number;
  edges: number;
  build_ms: number;
  [key: string]: unknown;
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
   *  -1 for lastFrame means "to the end". Returns "" or an error naming the clip and line. */
  addClip(name: string, bvhText: string, label: string, firstFrame: number, lastFrame: number): string;
  clearClips(): void;
  /** Builds the motion graph from the clips added so far; returns GraphSummary JSON or {"error"}. */
  buildGraph(): string;
  /** Loads a graph file made by `modus graph --out` for the clips added so far (bytes of the
   *  file); returns GraphSummary JSON or {"error"} (wrong version, other motion data, corrupt). */
  loadGraph(bytes: Uint8Array | ArrayBuffer): string;
  /** {"deformation_fan", "foot_drift", "graph"}: SVG documents (text) picturing the graph, or {"error"}. */
  graphPlots(): string;
  /** Sets the scene (JSON text, format in README). Returns "" or an error naming the field. */
  setScene(sceneJson: string): string;
  /** Plans from the scene's start to (goalX, goalZ) (metres) in one call. Returns PlanSummary JSON
   *  (now also: culled_nodes, frontier_max, skill_calls, solutions, mode_frames, deformed_steps). */
  plan(goalX: number, goalZ: number, seed: number, timeLimitS: number): string;
  /** Sliced planning: planBegin returns "" or {"error"}; then call planContinue(sliceMs) until
   *  its JSON has done: true (it is then the PlanSummary plus done); before that it is
   *  PlanProgress {done: false, expansions, frontier, best_distance_m, elapsed_ms, solutions}.
   *  planCancel() makes the next planContinue finish with reason "cancelled". */
  planBegin(goalX: number, goalZ: number, seed: number, timeLimitS: number): string;
  planContinue(sliceMs: number): string;
  planCancel(): void;
  /** The last plan's search tree: {nodes: [{parent, mode, skill, from: [x, z], to: [x, z]}],
   *  solution_path: [[x, z], ...], solutions}; parent -1 is the start (paper Figure 3). */
  searchTree(): string;
  /** {"joints": SkeletonJoint[]} of the database skeleton, metres. */
  skeletonJson(): string;
  /** Frames per second of the planned motion (60). */
  motionFps(): number;
  motionFrames(): number;
  /** Floats per frame: 3 (root position, metres) + 4 * joints (local quaternion x, y, z, w). */
  motionStride(): number;
  motionView(): Float32Array;
  /** Ground-projected root per frame: x, z pairs. */
  pathView(): Float32Array;
  /** A skinned mannequin of the database skeleton as GLB bytes (load with GLTFLoader.parse). */
  mannequinGlb(): Uint8Array;
  delete(): void;
}

export interface ModusModule {
  Planner: typeof Planner;
}

declare const createModus: (options?: { wasmBinary?: ArrayBuffer | Uint8Array }) => Promise<ModusModule>;
export default createModus;
