/** Defaults of a scene door's optional fields, as the core reads them (cpp/modus/door.hpp). */
export const DOOR_DEFAULTS = Object.freeze({
  facing_deg: 0,
  width: 0.9,
  thickness: 0.04,
  height: 2.0,
  hinge: 'left',
  opens: 'push',
  handle_height: 1.0,
  handle_offset: 0.08,
  handle_depth: 0.07,
  max_angle_deg: 100,
});

const DEG = Math.PI / 180;

/** @typedef {[number, number, number]} Vec3  x, y, z; Y up, metres */

/**
 * Where a hinged door of a scene (an entry of its "doors" array) is at an opening angle:
 * the same geometry as the core's modus::Door (cpp/modus/door.cpp), in plain numbers.
 *
 * The front faces (sin yaw, 0, cos yaw); the hinge is on the left or right as seen from the
 * front; a push door's free edge swings to the back (-front), a pull door's to the front.
 * Angles are radians, 0 closed. Vectors are [x, y, z] arrays; floor vectors have y = 0.
 */
export class DoorGeometry {
  /**
   * @param {object} door  A scene door: {center: [x, z], facing_deg?, width?, thickness?,
   *   height?, hinge?: 'left' | 'right', opens?: 'push' | 'pull', handle_height?,
   *   handle_offset?, handle_depth?, max_angle_deg?}; missing fields take DOOR_DEFAULTS.
   * @param {string} [name]  e.g. "doors[0]"
   */
  constructor(door, name = 'door') {
    const field = (key) => door?.[key] ?? DOOR_DEFAULTS[key];
    const center = door?.center;
    if (!Array.isArray(center) || center.length !== 2 || !center.every(Number.isFinite)) {
      throw new Error(`${name}: 'center' must be [x, z]`);
    }
    for (const key of ['facing_deg', 'width', 'thickness', 'height', 'handle_height', 'handle_offset',
      'handle_depth', 'max_angle_deg']) {
      if (!Number.isFinite(field(key))) throw new Error(`${name}: '${key}' must be a number`);
    }
    if (field('hinge') !== 'left' && field('hinge') !== 'right') throw new Error(`${name}: 'hinge' must be left or right`);
    if (field('opens') !== 'push' && field('opens') !== 'pull') throw new Error(`${name}: 'opens' must be push or pull`);

    this.name = name;
    /** Middle of the doorway on the floor: x, z. */
    this.center = /** @type {[number, number]} */ ([center[0], center[1]]);
    /** Heading of the front normal, radians. */
    this.yaw = field('facing_deg') * DEG;
    this.width = field('width');
    this.thickness = field('thickness');
    this.height = field('height');
    /** @type {'left' | 'right'} */
    this.hinge = field('hinge');
    /** @type {'push' | 'pull'} */
    this.opens = field('opens');
    this.handleHeight = field('handle_height');
    this.handleOffset = field('handle_offset');
    this.handleDepth = field('handle_depth');
    this.maxAngle = field('max_angle_deg') * DEG;
  }

  /** The front normal. @returns {Vec3} */
  front() {
    return [Math.sin(this.yaw), 0, Math.cos(this.yaw)];
  }

  /** The closed leaf's direction from the hinge to its free edge. @returns {Vec3} */
  hingeToEdge() {
    // right = -(front × up) = (cos yaw, 0, -sin yaw): the right of someone facing the front.
    const right = /** @type {Vec3} */ ([Math.cos(this.yaw), 0, -Math.sin(this.yaw)]);
    return this.hinge === 'left' ? right : scale(right, -1);
  }

  /** Where the free edge swings to at a quarter turn: -front (push) or front (pull). @returns {Vec3} */
  swing() {
    return this.opens === 'push' ? scale(this.front(), -1) : this.front();
  }

  /** The hinge axis on the floor, on the leaf's mid-plane. @returns {Vec3} */
  hingePoint() {
    const e = this.hingeToEdge();
    return [this.center[0] - 0.5 * this.width * e[0], 0, this.center[1] - 0.5 * this.width * e[2]];
  }

  /** The leaf's direction from the hinge at an angle. @param {number} angle @returns {Vec3} */
  leafDirection(angle) {
    return add(scale(this.hingeToEdge(), Math.cos(angle)), scale(this.swing(), Math.sin(angle)));
  }

  /** The leaf's front face normal at an angle. @param {number} angle @returns {Vec3} */
  leafFront(angle) {
    const e = this.opens === 'push' ? this.hingeToEdge() : scale(this.hingeToEdge(), -1);
    return add(scale(this.front(), Math.cos(angle)), scale(e, Math.sin(angle)));
  }

  /** Centre of the leaf box at an angle (half way up). @param {number} angle @returns {Vec3} */
  leafCenter(angle) {
    const p = add(this.hingePoint(), scale(this.leafDirection(angle), 0.5 * this.width));
    return [p[0], 0.5 * this.height, p[2]];
  }

  /** Where the front handle's grip is at an angle. @param {number} angle @returns {Vec3} */
  handlePoint(angle) {
    const p = add(add(this.hingePoint(), scale(this.leafDirection(angle), this.width - this.handleOffset)),
      scale(this.leafFront(angle), 0.5 * this.thickness + this.handleDepth));
    return [p[0], this.handleHeight, p[2]];
  }

  /**
   * Three.js rotation about +Y (rotation.y) of a frame whose local +X runs along the leaf
   * (hinge to free edge) and whose +Y is up, at an angle. Its local +Z is then the leaf's
   * front normal for a left hinge, the back one for a right hinge (see frontSide).
   * @param {number} angle
   */
  leafYaw(angle) {
    return this.closedYaw() + this.turnSign() * angle;
  }

  /** leafYaw(0): the closed leaf's rotation.y. */
  closedYaw() {
    const e = this.hingeToEdge();
    return Math.atan2(-e[2], e[0]);
  }

  /**
   * +1 when opening turns the leaf counter-clockwise seen from above (positive rotation.y),
   * else -1: a rotation by +a about +Y takes the closed leaf's direction e to
   * cos a · e + sin a · (up × e).
   */
  turnSign() {
    const e = this.hingeToEdge();
    const upCrossE = [e[2], 0, -e[0]];
    return dot(this.swing(), upCrossE) > 0 ? 1 : -1;
  }

  /** +1 when the leaf's local +Z (see leafYaw) is its front, -1 when it is its back. */
  frontSide() {
    return this.hinge === 'left' ? 1 : -1;
  }

  /**
   * The opening angle of a leaf direction (the inverse of leafDirection), radians, not clamped.
   * @param {Vec3} direction  Any length, on the floor.
   */
  angleOf(direction) {
    return Math.atan2(dot(direction, this.swing()), dot(direction, this.hingeToEdge()));
  }
}

/** @param {Vec3} v @param {number} s @returns {Vec3} */
function scale(v, s) {
  return [v[0] * s, v[1] * s, v[2] * s];
}

/** @param {Vec3} a @param {Vec3} b @returns {Vec3} */
function add(a, b) {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

/** @param {number[]} a @param {number[]} b */
function dot(a, b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
