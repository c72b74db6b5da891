import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

/** @typedef {import('./worker/protocol.js').SkeletonJoint} SkeletonJoint */

/**
 * The planner's skinned mannequin, driven bone by bone from planned motion frames
 * (no AnimationMixer: each frame sets bone.position / bone.quaternion directly).
 */
export class Character {
  /**
   * Parses the mannequin GLB (bytes from planner.mannequinGlb()).
   * @param {ArrayBuffer} glb
   * @param {SkeletonJoint[]} joints  skeletonJson().joints; motion bone k is joints[k].
   * @returns {Promise<Character>}
   */
  static async fromGlb(glb, joints) {
    const gltf = await new GLTFLoader().parseAsync(glb, '');
    return new Character(gltf.scene, joints);
  }

  /**
   * @param {THREE.Object3D} root  The loaded glTF scene.
   * @param {SkeletonJoint[]} joints
   */
  constructor(root, joints) {
    this.root = root;
    this.root.name = 'character';
    this.root.traverse((object) => {
      if (object.isMesh) {
        object.castShadow = true;
        object.receiveShadow = true;
        // The root moves metres away from the bind pose, outside the mesh's bounding box.
        object.frustumCulled = false;
      }
    });

    /** @type {THREE.Object3D[]} bone of joints[k] */
    this.bones = joints.map((joint) => findBone(root, joint.name));
    this.jointCount = joints.length;
    this._restPosition = this.bones[0].position.clone();
    this._restQuaternions = this.bones.map((bone) => bone.quaternion.clone());
  }

  /**
   * Poses the character at frame `f` of a motion.
   * @param {Float32Array} motion  frames × stride: root position (3), then x y z w per joint.
   * @param {number} stride
   * @param {number} f
   */
  applyFrame(motion, stride, f) {
    const base = f * stride;
    this.bones[0].position.set(motion[base], motion[base + 1], motion[base + 2]);
    const count = Math.min(this.jointCount, Math.floor((stride - 3) / 4));
    for (let k = 0; k < count; k++) {
      const q = base + 3 + 4 * k;
      this.bones[k].quaternion.set(motion[q], motion[q + 1], motion[q + 2], motion[q + 3]);
    }
  }

  /**
   * Shows the bind pose standing at (x, z) and turned by `headingRad` about +Y
   * (used before any plan exists).
   */
  showRestPose(x, z, headingRad) {
    this._restQuaternions.forEach((q, k) => this.bones[k].quaternion.copy(q));
    this.bones[0].position.set(x, this._restPosition.y, z);
    const yaw = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 1, 0), headingRad);
    this.bones[0].quaternion.premultiply(yaw);
  }

  /** Frees the GPU resources of the mannequin. */
  dispose() {
    this.root.removeFromParent();
    this.root.traverse((object) => {
      object.geometry?.dispose();
      const materials = Array.isArray(object.material) ? object.material : [object.material];
      for (const material of materials) {
        if (!material) continue;
        for (const value of Object.values(material)) if (value?.isTexture) value.dispose();
        material.dispose();
      }
      object.skeleton?.dispose();
    });
  }
}

/**
 * The bone named like the joint. GLTFLoader sanitises node names (PropertyBinding.sanitizeNodeName)
 * and suffixes duplicates with _1, _2…, so look the joint up the same way, bones first.
 * @param {THREE.Object3D} root
 * @param {string} jointName
 */
function findBone(root, jointName) {
  const name = THREE.PropertyBinding.sanitizeNodeName(jointName);
  const suffixed = new RegExp(`^${name.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}_\\d+$`);
  /** @type {THREE.Object3D | null} */
  let exact = null;
  let renamed = null;
  let other = null;
  root.traverse((object) => {
    if (object.name === name) {
      if (object.isBone) exact ??= object;
      else other ??= object;
    } else if (object.isBone && suffixed.test(object.name)) {
      renamed ??= object;
    }
  });
  const bone = exact ?? renamed ?? other;
  if (!bone) throw new Error(`the mannequin has no bone named "${jointName}"`);
  return bone;
}
