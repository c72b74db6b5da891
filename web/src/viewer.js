import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/**
 * Renderer, camera, orbit controls, lights and the render loop.
 * Scene content (floor, obstacles, character) is added to `viewer.scene` by others.
 */
export class Viewer {
  /**
   * @param {HTMLElement} container  Element the canvas fills.
   */
  constructor(container) {
    this.container = container;

    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.renderer.toneMappingExposure = 1.05;
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.domElement.className = 'viewport-canvas';
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe5ec);
    this.scene.fog = new THREE.Fog(0xdfe5ec, 30, 80);

    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 200);
    this.camera.position.set(-6, 8, -6);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.08;
    this.controls.maxPolarAngle = Math.PI * 0.48; // stay above the floor
    this.controls.minDistance = 1.5;
    this.controls.maxDistance = 60;
    this.controls.addEventListener('change', () => this.invalidate());

    // Soft sky/ground fill plus one shadow-casting key light.
    const hemi = new THREE.HemisphereLight(0xf4f7ff, 0x9a8f80, 2.2);
    this.scene.add(hemi);
    this.sun = new THREE.DirectionalLight(0xfff3e0, 2.4);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(2048, 2048);
    this.sun.shadow.bias = -0.0005;
    this.sun.shadow.normalBias = 0.02;
    this.scene.add(this.sun, this.sun.target);

    /** @type {Set<(dt: number) => void>} */
    this._frameCallbacks = new Set();
    // Render only when something changed: software WebGL is slow, and an idle page should
    // leave the CPU to the planner worker.
    this._dirty = true;
    /** Pixels covered by the panel (left, or top on narrow screens) and the playback bar (bottom). */
    this._inset = { left: 0, top: 0, bottom: 0 };
    this._timer = new THREE.Timer();
    this._raycaster = new THREE.Raycaster();
    this._groundPlane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);

    this._resize();
    new ResizeObserver(() => this._resize()).observe(container);
    this.renderer.setAnimationLoop((time) => this._tick(time));
  }

  /** Asks for a new frame (after any change to the scene). */
  invalidate() {
    this._dirty = true;
  }

  /**
   * Keeps edges covered by overlays (panel, playback bar) out of the framing: the camera's
   * centre is moved to the middle of the remaining area. Values in pixels.
   * @param {{left?: number, top?: number, bottom?: number}} insets
   */
  setInsets({ left = 0, top = 0, bottom = 0 }) {
    this._inset = { left: Math.max(0, left), top: Math.max(0, top), bottom: Math.max(0, bottom) };
    this._resize();
  }

  /**
   * Calls `callback(dtSeconds)` on every animation frame (before rendering, if any).
   * @param {(dt: number) => void} callback
   */
  onFrame(callback) {
    this._frameCallbacks.add(callback);
  }

  /**
   * Points the camera at a rectangle of the floor, from behind the start looking forward.
   * @param {{min: number[], max: number[]}} bounds  Floor rectangle [x, z].
   * @param {number} headingRad  Start heading (0 faces +Z).
   */
  frame(bounds, headingRad) {
    const cx = (bounds.min[0] + bounds.max[0]) / 2;
    const cz = (bounds.min[1] + bounds.max[1]) / 2;
    const width = bounds.max[0] - bounds.min[0];
    const depth = bounds.max[1] - bounds.min[1];
    const size = Math.max(width, depth, 4);
    // Distance at which the floor's bounding sphere fits the free part of the view.
    const radius = Math.hypot(width / 2, depth / 2, 1);
    const halfV = THREE.MathUtils.degToRad(this.camera.fov / 2);
    // camera.fov spans the virtual view (height + top and bottom insets, see _resize).
    const { width: freeWidth, height: freeHeight } = this._freeSize();
    const { top, bottom } = this._clampedInsets();
    const virtualHeight = Math.max(1, this.container.clientHeight + top + bottom);
    const tanV = Math.tan(halfV) / virtualHeight;
    const halfFree = Math.min(Math.atan(tanV * freeHeight), Math.atan(tanV * freeWidth));
    const distance = (radius / Math.sin(halfFree)) * 0.9;
    const elevation = THREE.MathUtils.degToRad(55);
    const flat = Math.cos(elevation) * distance;
    this.controls.target.set(cx, 0, cz);
    this.camera.position.set(cx - Math.sin(headingRad) * flat, Math.sin(elevation) * distance,
      cz - Math.cos(headingRad) * flat);
    this.controls.update();

    // Fit the shadow camera to the floor so shadows stay sharp on any scene size.
    const half = size * 0.75 + 2;
    const shadowCam = this.sun.shadow.camera;
    shadowCam.left = -half;
    shadowCam.right = half;
    shadowCam.top = half;
    shadowCam.bottom = -half;
    shadowCam.near = 0.5;
    shadowCam.far = size * 4 + 20;
    shadowCam.updateProjectionMatrix();
    this.sun.target.position.set(cx, 0, cz);
    this.sun.position.set(cx + size * 0.6, size * 1.6 + 4, cz - size * 0.35);
    this.invalidate();
  }

  /**
   * The point of the y = 0 plane under a pointer position, or null (pointer above the horizon).
   * @param {number} clientX
   * @param {number} clientY
   * @returns {THREE.Vector3 | null}
   */
  groundPoint(clientX, clientY) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(
      ((clientX - rect.left) / rect.width) * 2 - 1,
      -((clientY - rect.top) / rect.height) * 2 + 1,
    );
    this._raycaster.setFromCamera(ndc, this.camera);
    return this._raycaster.ray.intersectPlane(this._groundPlane, new THREE.Vector3());
  }

  /** Size of the view not covered by the panel and the playback bar. */
  _freeSize() {
    const { left, top, bottom } = this._clampedInsets();
    return {
      width: Math.max(1, this.container.clientWidth - left),
      height: Math.max(1, this.container.clientHeight - top - bottom),
    };
  }

  /** Insets limited so that at least a third of the view stays free. */
  _clampedInsets() {
    const w = this.container.clientWidth;
    const h = this.container.clientHeight;
    return {
      left: Math.min(this._inset.left, w * 0.5),
      top: Math.min(this._inset.top, h * 0.5),
      bottom: Math.min(this._inset.bottom, h * 0.2),
    };
  }

  _resize() {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, false);
    const { left, top, bottom } = this._clampedInsets();
    if (left > 0 || top > 0 || bottom > 0) {
      // Show part of a virtual view larger by the insets, placed so that the virtual centre
      // lands in the middle of the free area; orbiting still pivots about the target.
      this.camera.aspect = (width + left) / (height + top + bottom);
      this.camera.setViewOffset(width + left, height + top + bottom, 0, bottom, width, height);
    } else {
      this.camera.aspect = width / height;
      this.camera.clearViewOffset();
    }
    this.camera.updateProjectionMatrix();
    this.invalidate();
  }

  /** @param {number} time */
  _tick(time) {
    this._timer.update(time);
    // Clamp so a backgrounded tab does not jump playback by seconds at once.
    const dt = Math.min(this._timer.getDelta(), 0.1);
    for (const callback of this._frameCallbacks) callback(dt);
    this.controls.update(); // fires 'change' (→ invalidate) while damping settles
    if (!this._dirty) return;
    this._dirty = false;
    this.renderer.render(this.scene, this.camera);
  }
}
