// The WebAssembly build plans exactly as the native one: for the same database, scene and
// seed, the plan summaries agree (timings aside).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(import.meta.url);
const createModus = require(path.join(root, 'build/wasm/modus_node.cjs'));
const native = path.join(root, 'build/native/modus');

async function loadPlanner() {
  const Module = await createModus({ wasmBinary: readFileSync(path.join(root, 'build/wasm/modus_node.wasm')) });
  const planner = new Module.Planner();
  const manifest = JSON.parse(readFileSync(path.join(root, 'assets/mocap/cmu69.json'), 'utf8'));
  for (const clip of manifest.clips) {
    const text = readFileSync(path.join(root, manifest.data_dir, clip.file), 'utf8');
    assert.deepEqual(JSON.parse(planner.addClip(clip.file, text, clip.label, clip.first_frame, clip.last_frame)), {},
      `addClip ${clip.file}`);
  }
  const graph = JSON.parse(planner.buildGraph());
  assert.equal(graph.error, undefined, graph.error);
  return { Module, planner, graph };
}

// Everything but the times.
const comparable = (summary) => {
  const { plan_ms, skill_stats, ...rest } = summary;
  return { ...rest, skill_stats: (skill_stats ?? []).map(({ ms, ...counts }) => counts) };
};

test('graph summary matches native', async () => {
  const { graph } = await loadPlanner();
  const nativeGraph = JSON.parse(execFileSync(native, ['graph', '--json'], { encoding: 'utf8' }));
  for (const key of ['clips', 'frames', 'fps', 'nodes', 'edges', 'transition_edges', 'transition_error_mean_m', 'transition_error_max_m'])
    assert.deepEqual(graph[key], nativeGraph[key], key);
});

// Plans the scene in WebAssembly and natively for each seed, requires both to succeed with the
// same summary, then runs `check` on the WebAssembly plan.
function matchNative(planner, scene, seeds, timeLimit, check) {
  const file = path.join(root, 'assets/scenes', `${scene}.json`);
  const sceneJson = readFileSync(file, 'utf8');
  assert.equal(JSON.parse(planner.setScene(sceneJson)).error, undefined);
  const goal = JSON.parse(sceneJson).goal.position;
  for (const seed of seeds) {
    const wasm = JSON.parse(planner.plan(goal[0], goal[1], seed, timeLimit));
    const nat = JSON.parse(execFileSync(native, ['plan', file, '--json', '--seed', String(seed), '--time-limit', String(timeLimit)], { encoding: 'utf8' }));
    assert.equal(wasm.success, true, `${scene} seed ${seed}: ${wasm.reason}`);
    assert.deepEqual(comparable(wasm), comparable(nat), `${scene} seed ${seed}`);
    check(wasm);
  }
}

test('plans match native for both shipped scenes and several seeds', async () => {
  const { planner } = await loadPlanner();
  const seeds = Array.from({ length: 12 }, (_, i) => i + 1);
  for (const scene of ['corridor', 'obstacles'])
    matchNative(planner, scene, seeds, 30, () => {
      // The motion handed to the page has the announced shape.
      assert.equal(planner.motionView().length, planner.motionFrames() * planner.motionStride());
      assert.equal(planner.pathView().length, planner.motionFrames() * 2);
    });
});

test('door plans match native: the same plan, the same door figures', async () => {
  const { planner } = await loadPlanner();
  for (const scene of ['door', 'door_obstacles'])
    matchNative(planner, scene, [1, 6, 7], 60, (wasm) => {
      assert.deepEqual(wasm.modes.slice(0, 4), ['locomotion', 'reach', 'open', 'release']);
      assert.equal(wasm.modes.at(-1), 'locomotion');
    });
});

// Every call that can fail answers with JSON: {"error": message} when it failed.
const errorOf = (text) => JSON.parse(text).error;

test('bad input is reported, not thrown, and the module keeps working', async () => {
  const { planner } = await loadPlanner();
  assert.match(errorOf(planner.setScene('{"start": {"position": [0, 0]}')), /scene:1: invalid JSON/);
  assert.match(errorOf(planner.setScene('{"start": {"position": [0, "a"]}, "goal": {"position": [1, 1]}}')),
    /start\.position\[1\]/);
  assert.match(errorOf(planner.addClip('broken.bvh', 'HIERARCHY\nROOT Hips\n{\n', 'x', -1, -1)), /broken\.bvh:\d+/);
  assert.match(errorOf(planner.planContinue(10)), /no plan under way/);
  assert.equal(errorOf(planner.setScene(readFileSync(path.join(root, 'assets/scenes/obstacles.json'), 'utf8'))),
    undefined);
  const inside = JSON.parse(planner.plan(2.6, 2.4, 1, 5));
  assert.equal(inside.success, false);
  assert.match(inside.reason, /inside boxes\[0\]/);
  const ok = JSON.parse(planner.plan(9, 9, 1, 10));
  assert.equal(ok.success, true);
});

test('the mannequin is a GLB with one node per joint', async () => {
  const { planner } = await loadPlanner();
  const bytes = new Uint8Array(planner.mannequinGlb());
  const view = new DataView(bytes.buffer);
  assert.equal(view.getUint32(0, true), 0x46546c67);
  assert.equal(view.getUint32(8, true), bytes.length);
  const jsonLength = view.getUint32(12, true);
  const gltf = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const joints = JSON.parse(planner.skeletonJson()).joints;
  assert.equal(gltf.skins[0].joints.length, joints.length);
  assert.deepEqual(gltf.nodes.slice(0, joints.length).map((n) => n.name), joints.map((j) => j.name));
});

test('sliced planning reports progress, honours cancel, and exports the search tree', async () => {
  const { planner } = await loadPlanner();
  const scene = JSON.parse(readFileSync(path.join(root, 'assets/scenes/obstacles.json'), 'utf8'));
  // A pen round the goal with a slit too narrow for the body (0.45 m clear: open on the
  // heuristic's floor grid, which keeps 0.15 m from walls): the search never succeeds.
  scene.walls = [[[8.2, 8.2], [9.8, 8.2]], [[9.8, 8.2], [9.8, 8.4]], [[9.8, 8.95], [9.8, 9.8]], [[9.8, 9.8], [8.2, 9.8]], [[8.2, 9.8], [8.2, 8.2]]]
    .map(([from, to]) => ({ from, to }));
  scene.bounds = { min: [0, 0], max: [11, 11] };
  assert.equal(errorOf(planner.setScene(JSON.stringify(scene))), undefined);
  assert.deepEqual(JSON.parse(planner.planBegin(9, 9, 1, 60)), {});
  let slices = 0;
  let last;
  let cancelledAt = 0;
  for (;;) {
    last = JSON.parse(planner.planContinue(20));
    assert.equal(last.error, undefined, last.error);
    if (last.done) break;
    slices++;
    assert.ok(last.expansions > 0);
    if (slices === 5) {
      planner.planCancel();
      cancelledAt = performance.now();
    }
  }
  assert.equal(slices, 5);
  assert.equal(last.success, false);
  assert.equal(last.reason, 'cancelled');
  assert.ok(performance.now() - cancelledAt < 50);
  const tree = JSON.parse(planner.searchTree());
  assert.ok(tree.nodes.length > 100);
  assert.ok(tree.nodes.every((n) => n.parent >= -1 && n.parent < tree.nodes.length && n.skill === 'locomotion' &&
    n.layered === false));
  // The module keeps working after a cancel.
  assert.equal(errorOf(planner.setScene(readFileSync(path.join(root, 'assets/scenes/obstacles.json'), 'utf8'))),
    undefined);
  assert.equal(JSON.parse(planner.plan(9, 9, 1, 10)).success, true);
});

test('setScene answers with the scene as the planner tests it: walls as boxes, doors with their poses', async () => {
  const { planner } = await loadPlanner();
  const scene = JSON.parse(readFileSync(path.join(root, 'assets/scenes/door.json'), 'utf8'));
  const { geometry, modes } = JSON.parse(planner.setScene(JSON.stringify(scene)));
  assert.deepEqual(modes, scene.task.modes);
  assert.deepEqual(geometry.boxes.map((b) => b.name), ['walls[0]', 'walls[1]']);
  // A wall from (0, 4) to (3.35, 4), 0.1 thick: half its length plus half its thickness along x.
  assert.ok(Math.abs(geometry.boxes[0].half_size[0] - (3.35 / 2 + 0.05)) < 1e-12);
  const [door] = geometry.doors;
  assert.equal(door.name, 'doors[0]');
  assert.equal(door.poses[0].angle, 0);
  assert.ok(Math.abs(door.poses.at(-1).angle - door.max_angle) < 1e-12);
  for (const pose of door.poses) {
    // The leaf turns about the hinge by the angle, as opening_turn says.
    const yaw = door.closed_yaw + door.opening_turn * pose.angle;
    assert.ok(Math.abs(Math.atan2(Math.sin(pose.leaf.yaw - yaw), Math.cos(pose.leaf.yaw - yaw))) < 1e-9);
    const [hx, , hz] = door.hinge;
    const centre = [hx + (door.width / 2) * Math.cos(yaw), hz - (door.width / 2) * Math.sin(yaw)];
    assert.ok(Math.hypot(pose.leaf.center[0] - centre[0], pose.leaf.center[1] - centre[1]) < 1e-9);
    assert.equal(pose.corners.length, 4);
    assert.ok(Math.abs(pose.handle[1] - scene.doors[0].handle_height) < 1e-12);
  }
});
