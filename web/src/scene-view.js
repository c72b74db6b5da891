import * as THREE from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { DoorView } from './door-view.js';

const DEG = Math.PI / 180;

const COLORS = {
  floor: 0xf5f2ec,
  outside: 0xc9cfd6,
  grid: 0x8a96a3,
  box: 0xd98a5f,
  wall: 0xaab6c4,
  edge: 0x4b4038,
  start: 0x2f9e6a,
  goal: 0xe2513f,
  path: 0x7b4fd6,  // violet: apart from the tree's blue (manipulation)
  hover: 0x2f6fe0,
  // Search tree (style.css .swatch uses the same colours).
  treeLocomotion: 0xd7443a,
  treeManipulation: 0x2b63d9,
  treeBranch: 0x1f2933,
};

/** Heights above the floor: grid 0.003, markers 0.008, tree 0.012, path 0.02, chosen branch 0.024. */
const TREE_Y = 0.012;
const BRANCH_Y = 0.024;
/** Radius of the node dots on the chosen branch, metres. */
const BRANCH_NODE_RADIUS = 0.04;

/**
 * Three.js meshes of one scene: floor with grid, boxes, walls and doors (DoorView, opened by
 * showDoorFrame) as the planner tests them (its scene geometry), the scene file's start and
 * goal markers, and the planned ground path. Everything lives in `group`.
 *
 * Scene conventions: x, z on the floor (metres), Y up; yaw and heading are rotations
 * about +Y in degrees, 0 facing +Z, positive counter-clockwise seen from above.
 */
export class SceneView {
  constructor() {
    this.group = new THREE.Group();
    this.group.name = 'scene-view';

    /** Scene content rebuilt by build(). */
    this._content = new THREE.Group();
    this.group.add(this._content);

    /** Floor rectangle in x, z: the scene's bounds, or the extent of its content. */
    this.bounds = { min: [-5, -5], max: [5, 5] };
    /** @type {DoorView[]} the scene's doors, in scene order (names "doors[0]", …) */
    this.doors = [];

    this._goal = this._makeGoalMarker(0.25);
    this._hover = this._makeRing(0.16, 0.2, COLORS.hover, 0.55);
    this._hover.visible = false;
    this.group.add(this._goal, this._hover);

    this._pathMaterial = new LineMaterial({ color: COLORS.path, linewidth: 4, worldUnits: false,
      transparent: true, opacity: 0.9, depthWrite: false });
    /** @type {Line2 | null} */
    this._path = null;

    /** The search tree: one LineSegments per colour, plus the chosen branch (see setTree). */
    this._tree = new THREE.Group();
    this._tree.name = 'search-tree';
    this.group.add(this._tree);
    this._treeMaterials = {
      locomotion: new THREE.LineBasicMaterial({ color: COLORS.treeLocomotion, transparent: true, opacity: 0.55,
        depthWrite: false }),
      manipulation: new THREE.LineBasicMaterial({ color: COLORS.treeManipulation, transparent: true, opacity: 0.8,
        depthWrite: false }),
      branch: new LineMaterial({ color: COLORS.treeBranch, linewidth: 2, worldUnits: false, transparent: true,
        opacity: 0.85, depthWrite: false }),
      node: new THREE.MeshBasicMaterial({ color: COLORS.treeBranch, transparent: true, opacity: 0.9,
        depthWrite: false }),
    };
    this._nodeGeometry = new THREE.CircleGeometry(BRANCH_NODE_RADIUS, 16).rotateX(-Math.PI / 2);
    this._treeStats = { nodes: 0, solutions: 0, segments: 0, locomotion: 0, manipulation: 0, branch: 0 };
  }

  /**
   * Replaces the content with this scene's floor, obstacles, doors (closed) and markers.
   * @param {object} scene  Parsed scene JSON (its start and goal).
   * @param {import('./worker/protocol.js').SceneGeometry} geometry  The scene as the planner
   *   tests it (PlannerClient.setScene): what is drawn.
   */
  build(scene, geometry) {
    this._disposeContent();
    this.doors = [];
    this.setPath(null);

    this.bounds = floorBounds(scene, geometry);
    this._addFloor(this.bounds, Boolean(geometry.bounds));

    const boxMaterial = new THREE.MeshStandardMaterial({ color: COLORS.box, roughness: 0.75 });
    const wallMaterial = new THREE.MeshStandardMaterial({ color: COLORS.wall, roughness: 0.85,
      transparent: true, opacity: 0.78 });
    for (const box of geometry.boxes) {
      const [hx, hz] = box.half_size;
      const wall = box.name.startsWith('walls[');
      const mesh = this._solid(new THREE.BoxGeometry(2 * hx, box.height, 2 * hz), wall ? wallMaterial : boxMaterial);
      mesh.name = box.name;
      mesh.position.set(box.center[0], box.height / 2, box.center[1]);
      mesh.rotation.y = box.yaw;
    }

    // Doors stand closed until a plan's tracks open them.
    this.doors = geometry.doors.map((door) => new DoorView(door));
    for (const door of this.doors) this._content.add(door.group);

    if (scene.start?.position) {
      const start = this._makeStartMarker();
      start.position.set(scene.start.position[0], 0, scene.start.position[1]);
      start.rotation.y = (scene.start.heading_deg ?? 0) * DEG;
      this._content.add(start);
    }

    const radius = scene.goal?.radius ?? 0.25;
    this.group.remove(this._goal);
    disposeTree(this._goal);
    this._goal = this._makeGoalMarker(radius);
    this.group.add(this._goal);
    const goal = scene.goal?.position ?? scene.start?.position ?? [0, 0];
    this.setGoal(goal[0], goal[1]);
  }

  /**
   * Opens every door as its track says at `frame` (tracks in scene order, as a plan result's
   * `doors`); doors without a track, or all of them when `tracks` is null, stand closed.
   * @param {import('./worker/protocol.js').DoorTrack[] | null} tracks
   * @param {number} frame
   */
  showDoorFrame(tracks, frame) {
    this.doors.forEach((door, i) => {
      const angles = tracks?.[i]?.angles;
      door.setAngle(angles && angles.length > 0 ? angles[Math.min(Math.max(frame, 0), angles.length - 1)] : 0);
    });
  }

  /**
   * What the door meshes show: per door its name, the angle set and the angle its leaf mesh
   * stands at (read back from the mesh), radians, the handle's grip position and the leaf's
   * footprint corners.
   * @returns {{name: string, angle: number, meshAngle: number, grip: number[], footprint: number[][]}[]}
   */
  doorStats() {
    return this.doors.map((door) => ({ name: door.name, angle: door.angle, meshAngle: door.measuredAngle(),
      grip: door.gripPosition(), footprint: door.footprint() }));
  }

  /** Moves the goal marker. @param {number} x @param {number} z */
  setGoal(x, z) {
    this._goal.position.set(x, 0, z);
  }

  /** Where the goal marker is. @returns {{x: number, z: number}} */
  goalPosition() {
    return { x: this._goal.position.x, z: this._goal.position.z };
  }

  /**
   * Shows a faint ring where a click would set the goal; null hides it.
   * @param {THREE.Vector3 | null} point
   * @returns {boolean} whether anything changed (a hidden ring staying hidden is no change)
   */
  setHover(point) {
    if (!point) {
      const changed = this._hover.visible;
      this._hover.visible = false;
      return changed;
    }
    this._hover.visible = true;
    this._hover.position.set(point.x, 0.006, point.z);
    return true;
  }

  /**
   * Draws the planned ground path slightly above the floor; null removes it.
   * @param {Float32Array | null} path  x, z pairs.
   */
  setPath(path) {
    if (this._path) {
      this.group.remove(this._path);
      this._path.geometry.dispose();
      this._path = null;
    }
    if (!path || path.length < 4) return;
    const positions = new Float32Array((path.length / 2) * 3);
    for (let i = 0, j = 0; i + 1 < path.length; i += 2, j += 3) {
      positions[j] = path[i];
      positions[j + 1] = 0.02;
      positions[j + 2] = path[i + 1];
    }
    const geometry = new LineGeometry();
    geometry.setPositions(positions);
    this._path = new Line2(geometry, this._pathMaterial);
    this._path.computeLineDistances();
    this._path.renderOrder = 1;
    this.group.add(this._path);
  }

  /**
   * Draws a plan's search tree (the paper's Figure 3) slightly above the floor: each node's
   * partial motion as a thin segment, red for locomotion and blue for other skills, and the
   * chosen branch (the solution path) as a darker, wider line. null removes it.
   * @param {import('./worker/protocol.js').SearchTree | null} tree
   */
  setTree(tree) {
    for (const child of [...this._tree.children]) {
      this._tree.remove(child);
      if (child.geometry !== this._nodeGeometry) child.geometry?.dispose();
      if (child instanceof THREE.InstancedMesh) child.dispose();
    }
    const stats = { nodes: 0, solutions: 0, segments: 0, locomotion: 0, manipulation: 0, branch: 0 };
    if (tree) {
      stats.nodes = tree.nodes;
      stats.solutions = tree.solutions;
      for (const kind of /** @type {const} */ (['locomotion', 'manipulation'])) {
        const positions = segmentPositions(tree[kind], TREE_Y);
        const count = positions.length / 6;
        stats[kind] = count;
        stats.segments += count;
        if (count === 0) continue;
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
        const lines = new THREE.LineSegments(geometry, this._treeMaterials[kind]);
        lines.name = `tree-${kind}`;
        lines.renderOrder = kind === 'locomotion' ? 0.5 : 0.6;
        lines.frustumCulled = false;
        this._tree.add(lines);
      }
      const branch = pointPositions(tree.solution, BRANCH_Y);
      if (branch.length >= 6) {
        const geometry = new LineGeometry();
        geometry.setPositions(branch);
        const line = new Line2(geometry, this._treeMaterials.branch);
        line.name = 'tree-branch';
        line.renderOrder = 2; // over the path (1): the branch's nodes are where partial motions meet
        this._tree.add(line);
        const count = branch.length / 3;
        const nodes = new THREE.InstancedMesh(this._nodeGeometry, this._treeMaterials.node, count);
        nodes.name = 'tree-branch-nodes';
        const place = new THREE.Matrix4();
        for (let i = 0; i < count; i++) {
          nodes.setMatrixAt(i, place.makeTranslation(branch[3 * i], BRANCH_Y + 0.001, branch[3 * i + 2]));
        }
        nodes.computeBoundingSphere();
        nodes.renderOrder = 2.1;
        this._tree.add(nodes);
        stats.branch = count - 1;
      }
    }
    this._treeStats = stats;
  }

  /** @param {boolean} visible */
  setTreeVisible(visible) {
    this._tree.visible = visible;
  }

  /** Counts of what the tree view draws (segments of each colour; branch: its segments). */
  treeStats() {
    return { ...this._treeStats, visible: this._tree.visible && this._tree.children.length > 0 };
  }

  /** @param {THREE.BufferGeometry} geometry @param {THREE.Material} material */
  _solid(geometry, material) {
    const mesh = new THREE.Mesh(geometry, material);
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    // Dark outlines keep the shapes readable under flat lighting.
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(geometry),
      new THREE.LineBasicMaterial({ color: COLORS.edge, transparent: true, opacity: 0.35 }));
    mesh.add(edges);
    this._content.add(mesh);
    return mesh;
  }

  /** @param {{min: number[], max: number[]}} b @param {boolean} bounded */
  _addFloor(b, bounded) {
    const width = b.max[0] - b.min[0];
    const depth = b.max[1] - b.min[1];
    const cx = (b.min[0] + b.max[0]) / 2;
    const cz = (b.min[1] + b.max[1]) / 2;

    // Ground around the floor, so the floor edge reads as the edge of the walkable area.
    const outside = new THREE.Mesh(new THREE.CircleGeometry(Math.max(width, depth) * 3 + 20, 64),
      new THREE.MeshStandardMaterial({ color: COLORS.outside, roughness: 1 }));
    outside.rotation.x = -Math.PI / 2;
    outside.position.set(cx, -0.002, cz);
    outside.receiveShadow = true;
    this._content.add(outside);

    const floor = new THREE.Mesh(new THREE.PlaneGeometry(width, depth),
      new THREE.MeshStandardMaterial({ color: COLORS.floor, roughness: 0.95 }));
    floor.rotation.x = -Math.PI / 2;
    floor.position.set(cx, 0, cz);
    floor.receiveShadow = true;
    this._content.add(floor);

    // 1 m grid on whole metres, over the floor only.
    const points = [];
    for (let x = Math.ceil(b.min[0]); x <= b.max[0]; x++) {
      points.push(new THREE.Vector3(x, 0.003, b.min[1]), new THREE.Vector3(x, 0.003, b.max[1]));
    }
    for (let z = Math.ceil(b.min[1]); z <= b.max[1]; z++) {
      points.push(new THREE.Vector3(b.min[0], 0.003, z), new THREE.Vector3(b.max[0], 0.003, z));
    }
    const grid = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color: COLORS.grid, transparent: true, opacity: 0.3, depthWrite: false }));
    this._content.add(grid);

    if (bounded) {
      const border = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints([
        new THREE.Vector3(b.min[0], 0.004, b.min[1]), new THREE.Vector3(b.max[0], 0.004, b.min[1]),
        new THREE.Vector3(b.max[0], 0.004, b.max[1]), new THREE.Vector3(b.min[0], 0.004, b.max[1]),
      ]), new THREE.LineBasicMaterial({ color: 0x59636e }));
      this._content.add(border);
    }
  }

  _makeStartMarker() {
    const marker = new THREE.Group();
    marker.name = 'start';
    marker.add(this._makeRing(0.26, 0.32, COLORS.start, 0.95));
    // Arrow along local +Z (the start heading).
    const shape = new THREE.Shape();
    shape.moveTo(-0.12, 0.34);
    shape.lineTo(0.12, 0.34);
    shape.lineTo(0, 0.58);
    shape.closePath();
    const arrow = new THREE.Mesh(new THREE.ShapeGeometry(shape),
      new THREE.MeshBasicMaterial({ color: COLORS.start, side: THREE.DoubleSide }));
    arrow.rotation.x = Math.PI / 2; // shape +Y → world +Z
    arrow.position.y = 0.01;
    marker.add(arrow);
    return marker;
  }

  /** @param {number} radius */
  _makeGoalMarker(radius) {
    const marker = new THREE.Group();
    marker.name = 'goal';
    marker.add(this._makeRing(Math.max(radius - 0.05, 0.02), radius, COLORS.goal, 0.95));
    const disc = new THREE.Mesh(new THREE.CircleGeometry(radius - 0.05, 40),
      new THREE.MeshBasicMaterial({ color: COLORS.goal, transparent: true, opacity: 0.18, depthWrite: false }));
    disc.rotation.x = -Math.PI / 2;
    disc.position.y = 0.007;
    marker.add(disc);
    const poleMaterial = new THREE.MeshStandardMaterial({ color: COLORS.goal, roughness: 0.5 });
    const pole = new THREE.Mesh(new THREE.CylinderGeometry(0.015, 0.015, 1.1, 12), poleMaterial);
    pole.position.y = 0.55;
    pole.castShadow = true;
    const flag = new THREE.Mesh(new THREE.SphereGeometry(0.06, 20, 12), poleMaterial);
    flag.position.y = 1.12;
    flag.castShadow = true;
    marker.add(pole, flag);
    return marker;
  }

  /** A flat ring on the floor. */
  _makeRing(inner, outer, color, opacity) {
    const ring = new THREE.Mesh(new THREE.RingGeometry(inner, outer, 48),
      new THREE.MeshBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: false }));
    ring.rotation.x = -Math.PI / 2;
    ring.position.y = 0.008;
    return ring;
  }

  _disposeContent() {
    for (const child of [...this._content.children]) {
      this._content.remove(child);
      disposeTree(child);
    }
  }
}

/**
 * x, y, z positions of ground segments (x0, z0, x1, z1 each) at height y, without segments
 * that are not finite or have no length.
 * @param {Float32Array | undefined} segments @param {number} y
 */
function segmentPositions(segments, y) {
  const out = new Float32Array(((segments?.length ?? 0) / 4 | 0) * 6);
  let n = 0;
  for (let i = 0; segments && i + 3 < segments.length; i += 4) {
    const x0 = segments[i];
    const z0 = segments[i + 1];
    const x1 = segments[i + 2];
    const z1 = segments[i + 3];
    if (![x0, z0, x1, z1].every(Number.isFinite) || (x0 === x1 && z0 === z1)) continue;
    out.set([x0, y, z0, x1, y, z1], n);
    n += 6;
  }
  return out.subarray(0, n);
}

/** x, y, z positions of ground points (x, z pairs) at height y, finite ones only. */
function pointPositions(points, y) {
  const out = [];
  for (let i = 0; points && i + 1 < points.length; i += 2) {
    if (Number.isFinite(points[i]) && Number.isFinite(points[i + 1])) out.push(points[i], y, points[i + 1]);
  }
  return out;
}

/** Frees geometries and materials of an object tree. @param {THREE.Object3D} root */
function disposeTree(root) {
  root.traverse((object) => {
    object.geometry?.dispose();
    const materials = Array.isArray(object.material) ? object.material : [object.material];
    for (const material of materials) material?.dispose();
  });
}

/**
 * The floor rectangle: the scene's bounds if it has them, else everything in it plus a margin.
 * @param {object} scene  Parsed scene JSON (start and goal).
 * @param {import('./worker/protocol.js').SceneGeometry} geometry
 * @returns {{min: number[], max: number[]}}
 */
function floorBounds(scene, geometry) {
  if (geometry.bounds) return { min: [...geometry.bounds.min], max: [...geometry.bounds.max] };
  const xs = [];
  const zs = [];
  const add = (p, r = 0) => { xs.push(p[0] - r, p[0] + r); zs.push(p[1] - r, p[1] + r); };
  for (const box of geometry.boxes) add(box.center, Math.hypot(box.half_size[0], box.half_size[1]));
  for (const door of geometry.doors) add([door.hinge[0], door.hinge[2]], door.width);
  if (scene.start?.position) add(scene.start.position, 0.5);
  if (scene.goal?.position) add(scene.goal.position, 0.5);
  if (xs.length === 0) return { min: [-5, -5], max: [5, 5] };
  const margin = 1;
  return {
    min: [Math.min(...xs) - margin, Math.min(...zs) - margin],
    max: [Math.max(...xs) + margin, Math.max(...zs) + margin],
  };
}
