import * as THREE from 'three';

const COLORS = {
  leaf: 0xc9a47c,
  frame: 0x8a6748,
  handle: 0x3b4149,
  edge: 0x4b4038,
  swing: 0x8a6748,
};

/** Door frame (jambs and head): width of its pieces, metres; how far it stands past the leaf. */
const FRAME_WIDTH = 0.05;
const FRAME_DEPTH_EXTRA = 0.08;
/** The lever handle: rose (the plate on the face), stem, lever; metres. */
const ROSE_RADIUS = 0.028;
const ROSE_DEPTH = 0.01;
const STEM_RADIUS = 0.011;
const LEVER_RADIUS = 0.01;
/** The stem stands this far from the grip toward the free edge; the lever runs past the grip toward the hinge. */
const STEM_FROM_GRIP = 0.04;
const LEVER_PAST_GRIP = 0.07;
/** Segments of the swing arc drawn on the floor. */
const ARC_SEGMENTS = 48;

const UP = new THREE.Vector3(0, 1, 0);

/**
 * Three.js meshes of one scene door: a leaf box with a lever handle on its front face, turning
 * about the hinge (a Group on the hinge axis, rotated about +Y), a frame around the doorway
 * and the leaf's swing arc on the floor. Everything lives in `group`; setAngle() opens the
 * door, and it starts closed.
 *
 * Drawn from the door as the planner tests it (the core's scene geometry, protocol.js
 * DoorGeometry): the hinge, the closed leaf's yaw and which way it turns, the handle's grip;
 * nothing here knows a door's formulas, the leaf only turns about its hinge.
 */
export class DoorView {
  /**
   * @param {import('./worker/protocol.js').DoorGeometry} door  The planner's door.
   */
  constructor(door) {
    this.door = door;
    this.name = door.name;
    const g = door;

    this.group = new THREE.Group();
    this.group.name = 'door';
    this.group.userData.door = name;

    const leafMaterial = new THREE.MeshStandardMaterial({ color: COLORS.leaf, roughness: 0.7 });
    const frameMaterial = new THREE.MeshStandardMaterial({ color: COLORS.frame, roughness: 0.75 });
    const handleMaterial = new THREE.MeshStandardMaterial({ color: COLORS.handle, roughness: 0.35, metalness: 0.7 });
    const edgeMaterial = new THREE.LineBasicMaterial({ color: COLORS.edge, transparent: true, opacity: 0.35 });

    // The pivot: origin on the hinge axis at the floor, local +X along the leaf, +Y up.
    /** @type {THREE.Group} */
    this.pivot = new THREE.Group();
    this.pivot.name = 'door-pivot';
    const [hx, , hz] = g.hinge;
    this.pivot.position.set(hx, 0, hz);
    this.group.add(this.pivot);

    /** @type {THREE.Mesh} */
    this.leaf = solid(new THREE.BoxGeometry(g.width, g.height, g.thickness), leafMaterial, edgeMaterial);
    this.leaf.name = 'door-leaf';
    this.leaf.position.set(g.width / 2, g.height / 2, 0);
    this.pivot.add(this.leaf);

    /** @type {THREE.Group} the front lever handle (the one the planner grips); `grip` is its grip point */
    this.handle = this._makeHandle(handleMaterial, 1);
    this.handle.name = 'door-handle';
    // Its twin on the back face, for looks only.
    const back = this._makeHandle(handleMaterial, -1);
    back.name = 'door-handle-back';
    this.pivot.add(this.handle, back);
    /** @type {THREE.Object3D} where a hand holds the handle (DoorGeometry.handlePoint) */
    this.grip = this.handle.getObjectByName('door-grip');

    this.group.add(this._makeFrame(frameMaterial, edgeMaterial), this._makeSwingArc());

    /** Opening angle shown, radians. */
    this.angle = 0;
    this.setAngle(0);
  }

  /**
   * Opens the door to `angle` radians (0 closed; not clamped, so that a track is shown as
   * it is). A non-finite angle closes it.
   * @param {number} angle
   */
  setAngle(angle) {
    this.angle = Number.isFinite(angle) ? angle : 0;
    this.pivot.rotation.y = this.leafYaw(this.angle);
  }

  /** The leaf's rotation.y at an opening angle. @param {number} angle */
  leafYaw(angle) {
    return this.door.closed_yaw + this.door.opening_turn * angle;
  }

  /**
   * The opening angle the leaf mesh stands at, read back from its world transform (not from
   * `angle`): for scripts and tests. Radians.
   */
  measuredAngle() {
    this.leaf.updateWorldMatrix(true, false);
    const along = new THREE.Vector3().setFromMatrixColumn(this.leaf.matrixWorld, 0);
    const turned = Math.atan2(-along.z, along.x) - this.door.closed_yaw;
    return this.door.opening_turn * Math.atan2(Math.sin(turned), Math.cos(turned));
  }

  /**
   * The leaf mesh's footprint on the floor: its four lower corners, x and z, in the order the
   * core's DoorGeometry poses list them (the leaf's own -x -z, +x -z, +x +z, -x +z).
   * @returns {[number, number][]}
   */
  footprint() {
    this.leaf.updateWorldMatrix(true, false);
    const { width, height, thickness } = this.door;
    return [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([sx, sz]) => {
      const p = new THREE.Vector3(sx * width / 2, -height / 2, sz * thickness / 2).applyMatrix4(this.leaf.matrixWorld);
      return /** @type {[number, number]} */ ([p.x, p.z]);
    });
  }

  /** World position of the handle's grip point. @returns {[number, number, number]} */
  gripPosition() {
    this.grip.updateWorldMatrix(true, false);
    const p = new THREE.Vector3().setFromMatrixPosition(this.grip.matrixWorld);
    return [p.x, p.y, p.z];
  }

  /**
   * Where the planner's grip is in the pivot's frame (the closed leaf's: +X along the leaf
   * from the hinge, +Y up). @returns {THREE.Vector3}
   */
  _gripInLeaf() {
    const [x, y, z] = this.door.poses[0].handle;
    const [hx, , hz] = this.door.hinge;
    return new THREE.Vector3(x - hx, y, z - hz).applyAxisAngle(UP, -this.door.closed_yaw);
  }

  /**
   * A lever handle on the front (face 1) or back (face -1) of the leaf, with an Object3D
   * `door-grip` at its grip point.
   * @param {THREE.Material} material @param {1 | -1} which
   */
  _makeHandle(material, which) {
    const g = this.door;
    const grip = this._gripInLeaf();
    const side = which * Math.sign(grip.z); // the front face is on the grip's side of the leaf
    const face = side * (g.thickness / 2);
    const gripX = grip.x;
    const stemX = Math.min(gripX + STEM_FROM_GRIP, g.width - ROSE_RADIUS);
    const handle = new THREE.Group();
    handle.position.set(0, grip.y, 0);

    // Cylinders are along +Y: turn them to local Z (rose, stem) or X (lever).
    const rose = new THREE.Mesh(new THREE.CylinderGeometry(ROSE_RADIUS, ROSE_RADIUS, ROSE_DEPTH, 24), material);
    rose.rotation.x = Math.PI / 2;
    rose.position.set(stemX, 0, face + side * ROSE_DEPTH / 2);
    const stem = new THREE.Mesh(new THREE.CylinderGeometry(STEM_RADIUS, STEM_RADIUS, g.handle_depth, 16), material);
    stem.rotation.x = Math.PI / 2;
    stem.position.set(stemX, 0, face + side * g.handle_depth / 2);
    const leverLength = stemX - gripX + LEVER_PAST_GRIP;
    const lever = new THREE.Mesh(new THREE.CapsuleGeometry(LEVER_RADIUS, leverLength, 4, 12), material);
    lever.rotation.z = Math.PI / 2;
    lever.position.set(stemX - leverLength / 2, 0, face + side * g.handle_depth);
    for (const part of [rose, stem, lever]) {
      part.castShadow = true;
      handle.add(part);
    }
    const gripPoint = new THREE.Object3D();
    gripPoint.name = 'door-grip';
    gripPoint.position.set(gripX, 0, which * grip.z);
    handle.add(gripPoint);
    return handle;
  }

  /**
   * Jambs on both sides of the doorway and a head over it, just outside the closed leaf, in
   * the doorway's plane.
   * @param {THREE.Material} material @param {THREE.Material} edgeMaterial
   */
  _makeFrame(material, edgeMaterial) {
    const g = this.door;
    const [cx, cz] = g.poses[0].leaf.center; // the closed leaf fills the doorway
    const frame = new THREE.Group();
    frame.name = 'door-frame';
    frame.position.set(cx, 0, cz);
    frame.rotation.y = g.closed_yaw; // local +X along the closed leaf
    const depth = g.thickness + FRAME_DEPTH_EXTRA;
    const top = g.height + FRAME_WIDTH;
    for (const sign of [-1, 1]) {
      const jamb = solid(new THREE.BoxGeometry(FRAME_WIDTH, top, depth), material, edgeMaterial);
      jamb.position.set(sign * (g.width / 2 + FRAME_WIDTH / 2), top / 2, 0);
      frame.add(jamb);
    }
    const head = solid(new THREE.BoxGeometry(g.width + 2 * FRAME_WIDTH, FRAME_WIDTH, depth), material, edgeMaterial);
    head.position.set(0, g.height + FRAME_WIDTH / 2, 0);
    frame.add(head);
    return frame;
  }

  /** The free edge's path from closed to the widest opening, faint, on the floor. */
  _makeSwingArc() {
    const g = this.door;
    const hinge = g.hinge;
    const points = [new THREE.Vector3(hinge[0], 0.006, hinge[2])];
    for (let i = 0; i <= ARC_SEGMENTS; i++) {
      const yaw = this.leafYaw((g.max_angle * i) / ARC_SEGMENTS);
      points.push(new THREE.Vector3(hinge[0] + g.width * Math.cos(yaw), 0.006, hinge[2] - g.width * Math.sin(yaw)));
    }
    points.push(points[0].clone());
    const arc = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color: COLORS.swing, transparent: true, opacity: 0.45, depthWrite: false }));
    arc.name = 'door-swing';
    return arc;
  }
}

/**
 * A shadowed mesh with dark outlines (as the scene's boxes and walls).
 * @param {THREE.BufferGeometry} geometry @param {THREE.Material} material
 * @param {THREE.LineBasicMaterial} edgeMaterial
 */
function solid(geometry, material, edgeMaterial) {
  const mesh = new THREE.Mesh(geometry, material);
  mesh.castShadow = true;
  mesh.receiveShadow = true;
  mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry), edgeMaterial));
  return mesh;
}
