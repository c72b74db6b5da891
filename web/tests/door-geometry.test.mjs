// Unit test (node, no browser) of the door geometry and meshes: DoorGeometry, DoorView and
// SceneView's door tracks, against the core's formulas (cpp/modus/door.cpp) written out
// again here. Run: `node --test tests/door-geometry.test.mjs` in web/.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { DoorGeometry } from '../src/door-geometry.js';
import { DoorView } from '../src/door-view.js';
import { SceneView } from '../src/scene-view.js';

const DEG = Math.PI / 180;
const EPS = 1e-9;

const door = JSON.parse(readFileSync(new URL('../../assets/scenes/door.json', import.meta.url), 'utf8')).doors[0];

// The core's door geometry, straight from its definition (Y up, metres, radians):
//   front = (sin yaw, 0, cos yaw); right = -(front × up); e = hinge left ? right : -right
//   hinge = center - width/2 e; swing = push ? -front : front
//   leaf direction d(a) = cos a e + sin a swing; leaf front n(a) = cos a front + sin a (push ? e : -e)
//   leaf box: width × thickness × height, centred at hinge + width/2 d(a)
//   grip = hinge + (width - handle_offset) d(a) + (thickness/2 + handle_depth) n(a), y = handle_height
const v = {
  add: (a, b) => a.map((x, i) => x + b[i]),
  scale: (a, s) => a.map((x) => x * s),
  cross: (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
  dot: (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2],
};
function reference(d) {
  const yaw = (d.facing_deg ?? 0) * DEG;
  const front = [Math.sin(yaw), 0, Math.cos(yaw)];
  const right = v.scale(v.cross(front, [0, 1, 0]), -1);
  const e = (d.hinge ?? 'left') === 'left' ? right : v.scale(right, -1);
  const push = (d.opens ?? 'push') === 'push';
  const hinge = v.add([d.center[0], 0, d.center[1]], v.scale(e, -d.width / 2));
  const dir = (a) => v.add(v.scale(e, Math.cos(a)), v.scale(push ? v.scale(front, -1) : front, Math.sin(a)));
  const leafFront = (a) => v.add(v.scale(front, Math.cos(a)), v.scale(push ? e : v.scale(e, -1), Math.sin(a)));
  const leafCenter = (a) => { const c = v.add(hinge, v.scale(dir(a), d.width / 2)); return [c[0], d.height / 2, c[2]]; };
  const grip = (a) => {
    const p = v.add(v.add(hinge, v.scale(dir(a), d.width - d.handle_offset)),
      v.scale(leafFront(a), d.thickness / 2 + (d.handle_depth ?? 0.07)));
    return [p[0], d.handle_height, p[2]];
  };
  return { front, e, hinge, dir, leafFront, leafCenter, grip };
}

/** The door scene's door turned to every hinge side, opening direction and a few headings. */
const variants = [];
for (const hinge of ['left', 'right']) {
  for (const opens of ['push', 'pull']) {
    for (const facing of [180, 0, 37, -120]) {
      variants.push({ ...door, hinge, opens, facing_deg: facing, center: [1.5, -2.25], handle_depth: 0.06 });
    }
  }
}
const angles = [0, 0.3, 1, Math.PI / 2, 100 * DEG];

function assertClose(actual, expected, tolerance, what) {
  const a = Array.isArray(actual) ? actual : [actual];
  const b = Array.isArray(expected) ? expected : [expected];
  assert.equal(a.length, b.length, what);
  a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) <= tolerance,
    `${what}: got ${JSON.stringify(actual)}, expected ${JSON.stringify(expected)}`));
}

const label = (d, a) => `${d.hinge}/${d.opens}/facing ${d.facing_deg}°/angle ${(a / DEG).toFixed(1)}°`;

describe('DoorGeometry matches the core formulas', () => {
  test('the scene door (facing 180°, hinge left, push): hinge at x 4.6, the free edge swings to +z', () => {
    const g = new DoorGeometry(door);
    assertClose(g.hingePoint(), [4.6, 0, 4], EPS, 'hinge point');
    assertClose(g.leafDirection(0), [-1, 0, 0], EPS, 'closed leaf direction');
    assertClose(g.leafDirection(Math.PI / 2), [0, 0, 1], EPS, 'leaf at 90°');
    assertClose(g.leafCenter(0), [4, 1.05, 4], EPS, 'closed leaf centre');
    assertClose(g.handlePoint(0), [4 - 0.6 + door.handle_offset, door.handle_height, 4 - door.thickness / 2 - 0.07], EPS,
      'closed grip (front = -z)');
    assert.equal(g.maxAngle, 100 * DEG);
  });

  test('vectors, hinge, leaf and grip at every side, direction, heading and angle', () => {
    for (const d of variants) {
      const g = new DoorGeometry(d);
      const r = reference(d);
      assertClose(g.front(), r.front, EPS, `front ${label(d, 0)}`);
      assertClose(g.hingeToEdge(), r.e, EPS, `hinge to edge ${label(d, 0)}`);
      assertClose(g.hingePoint(), r.hinge, EPS, `hinge ${label(d, 0)}`);
      for (const a of angles) {
        assertClose(g.leafDirection(a), r.dir(a), EPS, `leaf direction ${label(d, a)}`);
        assertClose(g.leafFront(a), r.leafFront(a), EPS, `leaf front ${label(d, a)}`);
        assertClose(g.leafCenter(a), r.leafCenter(a), EPS, `leaf centre ${label(d, a)}`);
        assertClose(g.handlePoint(a), r.grip(a), EPS, `grip ${label(d, a)}`);
        assertClose(g.angleOf(g.leafDirection(a)), a, 1e-12, `angleOf ${label(d, a)}`);
        // leafYaw is the Three.js rotation.y taking local +X to the leaf direction.
        const x = new THREE.Vector3(1, 0, 0).applyAxisAngle(new THREE.Vector3(0, 1, 0), g.leafYaw(a));
        assertClose([x.x, x.y, x.z], r.dir(a), 1e-12, `leafYaw ${label(d, a)}`);
      }
    }
  });

  test('defaults as the core reads them; bad fields are rejected', () => {
    const g = new DoorGeometry({ center: [0, 0] });
    assert.deepEqual([g.width, g.thickness, g.height, g.handleHeight, g.handleOffset, g.handleDepth, g.hinge, g.opens],
      [0.9, 0.04, 2.0, 1.0, 0.08, 0.07, 'left', 'push']);
    assertClose(g.maxAngle, 100 * DEG, EPS, 'max angle');
    assert.throws(() => new DoorGeometry({}, 'doors[3]'), /doors\[3\]: 'center'/);
    assert.throws(() => new DoorGeometry({ center: [0, 0], hinge: 'up' }), /'hinge'/);
    assert.throws(() => new DoorGeometry({ center: [0, 0], width: 'wide' }), /'width'/);
  });
});

describe('DoorView meshes follow the geometry', () => {
  test('leaf and grip world positions, the handle on the front face, the measured angle', () => {
    for (const d of variants) {
      const r = reference(d);
      const view = new DoorView(d, 'doors[0]');
      const scene = new THREE.Scene().add(view.group);
      for (const a of angles) {
        view.setAngle(a);
        scene.updateMatrixWorld(true);
        const leaf = new THREE.Vector3().setFromMatrixPosition(view.leaf.matrixWorld);
        assertClose([leaf.x, leaf.y, leaf.z], r.leafCenter(a), 1e-9, `leaf centre ${label(d, a)}`);
        const along = new THREE.Vector3().setFromMatrixColumn(view.leaf.matrixWorld, 0);
        assertClose([along.x, along.y, along.z], r.dir(a), 1e-9, `leaf axis ${label(d, a)}`);
        // The box's thickness axis (local Z) is the leaf's front or back normal.
        const normal = new THREE.Vector3().setFromMatrixColumn(view.leaf.matrixWorld, 2);
        assertClose(Math.abs(v.dot([normal.x, normal.y, normal.z], r.leafFront(a))), 1, 1e-9, `leaf normal ${label(d, a)}`);
        assertClose(view.gripPosition(), r.grip(a), 1e-9, `grip ${label(d, a)}`);
        assertClose(view.measuredAngle(), a, 1e-9, `measured angle ${label(d, a)}`);
        // Every part of the handle stands off the leaf's front face.
        view.handle.traverse((part) => {
          if (!part.isMesh) return;
          const p = new THREE.Vector3().setFromMatrixPosition(part.matrixWorld);
          const off = v.dot(v.add([p.x, p.y, p.z], v.scale(r.leafCenter(a), -1)), r.leafFront(a));
          assert.ok(off > d.thickness / 2, `handle part behind the front face (${off}) ${label(d, a)}`);
        });
        // Its twin (for looks) stands off the back face.
        view.group.getObjectByName('door-handle-back').traverse((part) => {
          if (!part.isMesh) return;
          const p = new THREE.Vector3().setFromMatrixPosition(part.matrixWorld);
          const off = v.dot(v.add([p.x, p.y, p.z], v.scale(r.leafCenter(a), -1)), r.leafFront(a));
          assert.ok(off < -d.thickness / 2, `back handle part before the back face (${off}) ${label(d, a)}`);
        });
      }
      // The leaf box has the door's size.
      const size = new THREE.Box3().setFromBufferAttribute(view.leaf.geometry.attributes.position).getSize(new THREE.Vector3());
      assertClose([size.x, size.y, size.z], [d.width, d.height, d.thickness], 1e-6, 'leaf size'); // float32 vertices
    }
  });

  test('a non-finite angle closes the door', () => {
    const view = new DoorView(door);
    view.setAngle(1);
    view.setAngle(NaN);
    assert.equal(view.angle, 0);
    assertClose(view.measuredAngle(), 0, 1e-12, 'measured angle');
  });
});

describe('SceneView shows door tracks', () => {
  test('one DoorView per scene door, closed without a track, at the track angle of any frame', () => {
    const scene = JSON.parse(readFileSync(new URL('../../assets/scenes/door.json', import.meta.url), 'utf8'));
    scene.doors.push({ ...scene.doors[0], center: [6, 4], hinge: 'right', opens: 'pull' });
    const view = new SceneView();
    view.build(scene);
    assert.deepEqual(view.doors.map((d) => d.name), ['doors[0]', 'doors[1]']);
    assert.equal(view.group.getObjectsByProperty('name', 'door-leaf').length, 2);
    for (const stats of view.doorStats()) assertClose([stats.angle, stats.meshAngle], [0, 0], 1e-12, 'closed');

    const frames = 50;
    const tracks = [
      { name: 'doors[0]', angles: Float32Array.from({ length: frames }, (_, f) => (f / (frames - 1)) * 1.4) },
      { name: 'doors[1]', angles: Float32Array.from({ length: frames }, (_, f) => 0.5 * Math.sin(f / 7) ** 2) },
    ];
    for (const f of [0, 1, 17, 33, frames - 1]) {
      view.showDoorFrame(tracks, f);
      view.doorStats().forEach((stats, i) => {
        assertClose(stats.meshAngle, tracks[i].angles[f], 1e-6, `door ${i} at frame ${f}`);
        const expected = reference(scene.doors[i]).grip(tracks[i].angles[f]);
        assertClose(stats.grip, expected, 1e-6, `door ${i} grip at frame ${f}`);
      });
    }
    view.showDoorFrame(tracks, frames + 10); // past the end: the last angle
    assertClose(view.doorStats()[0].meshAngle, tracks[0].angles[frames - 1], 1e-6, 'past the end');
    view.showDoorFrame(null, 10);
    for (const stats of view.doorStats()) assertClose(stats.meshAngle, 0, 1e-12, 'closed again');

    // A new scene drops the doors.
    view.build({ ...scene, doors: [] });
    assert.deepEqual(view.doorStats(), []);
    assert.equal(view.group.getObjectsByProperty('name', 'door-leaf').length, 0);
  });
});
