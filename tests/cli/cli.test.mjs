// The CLI contract that tests, benchmarks and scripts rely on: JSON fields, exit codes
// (0 solved, 1 no solution, 2 bad input) and error messages naming file and line or field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const modus = path.join(root, 'build/native/modus');
const scene = (name) => path.join(root, 'assets/scenes', `${name}.json`);
const tmp = mkdtempSync(path.join(tmpdir(), 'modus-cli-'));

function run(...args) {
  const r = spawnSync(modus, args, { encoding: 'utf8', timeout: 120_000 });
  return { code: r.status, out: r.stdout, err: r.stderr, json: () => JSON.parse(r.stdout) };
}

// A summary without its times (plan_ms and each skill's ms), for comparing plans.
function untimed(summary) {
  const { plan_ms, skill_stats, ...rest } = summary;
  return { ...rest, skill_stats: (skill_stats ?? []).map(({ ms, ...counts }) => counts) };
}

function writeTemp(name, text) {
  const file = path.join(tmp, name);
  writeFileSync(file, text);
  return file;
}

test('graph --json reports the default database at 60 fps', () => {
  const r = run('graph', '--json');
  assert.equal(r.code, 0, r.err);
  const g = r.json();
  for (const key of ['clips', 'frames', 'fps', 'nodes', 'edges', 'build_ms']) assert.ok(key in g, key);
  assert.equal(g.clips, 6);
  assert.equal(g.fps, 60);
  assert.ok(g.frames > 1400 && g.frames < 1700, `frames ${g.frames}`);
  assert.ok(g.nodes >= 10 && g.edges > g.nodes);
});

test('plan opens the door: modes in order, the door figures, and --out writes the whole plan', () => {
  const out = path.join(tmp, 'door-plan.json');
  const r = run('plan', scene('door'), '--json', '--seed', '1', '--out', out);
  assert.equal(r.code, 0, r.err);
  const p = r.json();
  // Walking, then rounds of reach, open and let go, each walked on from.
  assert.equal(p.modes[0], 'locomotion');
  assert.equal(p.modes.at(-1), 'locomotion');
  assert.ok(p.modes.length >= 5 && p.modes.length % 4 === 1, p.modes.join(' '));
  for (let i = 1; i < p.modes.length; i += 4) assert.deepEqual(p.modes.slice(i, i + 4), ['reach', 'open', 'release', 'locomotion']);
  assert.equal(p.collisions, 0);
  assert.equal(p.self_collisions, 0);
  assert.equal(p.passed_doorway, true);
  assert.ok(p.door_max_angle_deg >= p.door_angle_at_passage_deg && p.door_angle_at_passage_deg > 10, JSON.stringify(p));
  assert.ok(p.hand_target_error_m <= 0.01);
  assert.ok(p.contact_frames > 10);
  assert.deepEqual(p.skill_stats.map((s) => s.skill), ['locomotion', 'reach', 'displace', 'release']);
  const plan = JSON.parse(readFileSync(out, 'utf8'));
  assert.equal(plan.frames.length, p.frames);
  assert.equal(plan.fps, 60);
  assert.equal(plan.skeleton.joints.length, plan.frames[0].rotations.length);
  assert.equal(plan.objects[0].kind, 'door');
  assert.equal(plan.objects[0].angle_deg.length, p.frames);
  assert.ok(Math.abs(Math.max(...plan.objects[0].angle_deg) - p.door_max_angle_deg) < 1e-3);
  // The frames' modes, one entry per run of frames: the summary's modes. (Frame 0 is the start.)
  const runs = plan.frames.slice(1).map((f) => f.mode).filter((m, i, all) => i === 0 || all[i - 1] !== m);
  assert.deepEqual(runs, p.modes);
  assert.equal(plan.frames.filter((f) => f.contact).length, p.contact_frames);
});

test('plan solves both shipped scenes and writes a 60 fps BVH in metres', () => {
  for (const name of ['corridor', 'obstacles']) {
    const bvh = path.join(tmp, `${name}.bvh`);
    const r = run('plan', scene(name), '--json', '--seed', '4', '--bvh-out', bvh);
    assert.equal(r.code, 0, r.err);
    const p = r.json();
    for (const key of ['success', 'modes', 'frames', 'duration_s', 'plan_ms', 'expansions', 'goal_error_m', 'collisions'])
      assert.ok(key in p, key);
    assert.equal(p.success, true);
    assert.deepEqual(p.modes, ['locomotion']);
    assert.equal(p.collisions, 0);
    assert.ok(p.goal_error_m <= 0.25);
    const text = readFileSync(bvh, 'utf8');
    assert.match(text, /Frame Time: 0\.0166666/);
    assert.match(text, new RegExp(`Frames: ${p.frames}\\n`));
    // Written in metres: the hips stand about a metre high.
    const first = text.split('\n')[text.split('\n').findIndex((l) => l.startsWith('Frame Time')) + 1].split(' ').map(Number);
    assert.ok(first[1] > 0.8 && first[1] < 1.2, `hip height ${first[1]}`);
    // And the written file plans again as a database of its own.
    const again = run('graph', '--json', '--bvh', bvh);
    assert.equal(again.code, 0, again.err);
  }
});

test('the same seed gives the same plan', () => {
  const a = untimed(run('plan', scene('obstacles'), '--json', '--seed', '9').json());
  const b = untimed(run('plan', scene('obstacles'), '--json', '--seed', '9').json());
  assert.deepEqual(a, b);
});

test('a malformed BVH exits 2 naming the file and line', () => {
  const good = readFileSync(path.join(root, 'tests/fixtures/tiny.bvh'), 'utf8');
  const cases = {
    'truncated.bvh': [good.slice(0, good.lastIndexOf('3 18 6')), /truncated\.bvh:\d+: truncated/],
    'channels.bvh': [good.replace('2 17.5 4 ', '2 17.5 '), /channels\.bvh:35: frame 2 has 14 values/],
    'nan.bvh': [good.replace('2 17.5 4 ', '2 nan 4 '), /nan\.bvh:35: .*not a finite number/],
    'word.bvh': [good.replace('2 17.5 4 ', '2 x 4 '), /word\.bvh:35: 'x' is not a number/],
    'keyword.bvh': [good.replace('JOINT LeftLeg', 'BONE LeftLeg'), /keyword\.bvh:20: unknown keyword 'BONE'/],
  };
  for (const [name, [text, pattern]] of Object.entries(cases)) {
    const r = run('graph', '--json', '--bvh', writeTemp(name, text));
    assert.equal(r.code, 2, name);
    assert.match(r.err, pattern);
  }
  const missing = run('graph', '--bvh', path.join(tmp, 'nope.bvh'));
  assert.equal(missing.code, 2);
  assert.match(missing.err, /nope\.bvh: cannot read/);
});

test('a broken scene exits 2 naming the field', () => {
  const cases = [
    ['{"start": {"position": [0, 0]}', /broken\.json:1: invalid JSON/],
    ['{"start": {"position": [0, 0]}, "goal": {"position": [1, "a"]}}', /field 'goal\.position\[1\]' must be a number/],
    ['{"boxes": [{"center": [1, 1]}], "start": {"position": [0, 0]}, "goal": {"position": [1, 2]}}', /'boxes\[0\]\.size' is missing/],
  ];
  for (const [text, pattern] of cases) {
    const r = run('plan', writeTemp('broken.json', text), '--json');
    assert.equal(r.code, 2, text);
    assert.match(r.err, pattern);
  }
});

test('bad options exit 2 with usage', () => {
  for (const args of [['plan'], ['plan', scene('corridor'), '--seed', 'x'], ['graph', '--frobnicate'], ['fly']]) {
    const r = run(...args);
    assert.equal(r.code, 2, args.join(' '));
    assert.match(r.err, /usage:/);
  }
});

test('an unreachable goal exits 1 with the reason, within the time limit', () => {
  const s = JSON.parse(readFileSync(scene('obstacles'), 'utf8'));
  s.goal.position = [2.6, 2.4];  // inside boxes[0]
  let r = run('plan', writeTemp('inside.json', JSON.stringify(s)), '--json');
  assert.equal(r.code, 1);
  assert.equal(r.json().success, false);
  assert.match(r.err, /no solution: the goal .* is inside boxes\[0\]/);

  // A pen of walls around the goal: the search runs until its time limit and says so.
  const pen = JSON.parse(readFileSync(scene('obstacles'), 'utf8'));
  pen.walls = [[[8.2, 8.2], [9.8, 8.2]], [[9.8, 8.2], [9.8, 9.8]], [[9.8, 9.8], [8.2, 9.8]], [[8.2, 9.8], [8.2, 8.2]]]
    .map(([from, to]) => ({ from, to, thickness: 0.1, height: 2 }));
  const started = Date.now();
  r = run('plan', writeTemp('pen.json', JSON.stringify(pen)), '--json', '--time-limit', '1.5');
  const elapsed = (Date.now() - started) / 1000;
  assert.equal(r.code, 1);
  assert.match(r.err, /no solution: (time limit|the goal is unreachable)/);
  assert.ok(r.json().plan_ms < 1500 + 100, `plan_ms ${r.json().plan_ms}`);
  assert.ok(elapsed < 1.5 + 5, `took ${elapsed} s`);  // plus loading the database
});

test('mannequin writes a GLB', () => {
  const out = path.join(tmp, 'm.glb');
  const r = run('mannequin', '--out', out);
  assert.equal(r.code, 0, r.err);
  assert.equal(readFileSync(out).subarray(0, 4).toString(), 'glTF');
});

test('graph --out writes a graph file that plan --graph uses, and refuses for other data', () => {
  const file = path.join(tmp, 'g.bin');
  let r = run('graph', '--json', '--out', file);
  assert.equal(r.code, 0, r.err);
  const built = untimed(run('plan', scene('corridor'), '--json', '--seed', '3').json());
  const loaded = untimed(run('plan', scene('corridor'), '--json', '--seed', '3', '--graph', file).json());
  assert.deepEqual(loaded, built);
  r = run('plan', scene('corridor'), '--graph', file, '--bvh', path.join(root, 'data/mocap/cmu69/69_01.bvh'));
  assert.equal(r.code, 2);
  assert.match(r.err, /g\.bin: the graph was built from other motion data/);
  r = run('plan', scene('corridor'), '--graph', writeTemp('junk.bin', 'not a graph'));
  assert.equal(r.code, 2);
  assert.match(r.err, /junk\.bin: not a Modus graph file/);
});

test('graph --json reports deformations, and --plot draws the pictures', () => {
  const dir = path.join(tmp, 'plots');
  const r = run('graph', '--json', '--plot', dir);
  assert.equal(r.code, 0, r.err);
  const g = r.json();
  for (const key of ['nodes_deformed', 'edges_deformed', 'transition_threshold_m', 'deformation_angles_deg', 'deformations_rejected',
    'transition_error_mean_m', 'transition_error_max_m', 'foot_slide_m', 'turning_range_deg', 'build_ms'])
    assert.ok(key in g, key);
  assert.deepEqual(g.deformation_angles_deg, [-0.2, -0.1, 0.1, 0.2]);
  assert.ok(g.transition_error_max_m < 0.06);
  assert.ok(g.edges_deformed > 4 * g.edges);
  assert.ok(g.turning_range_deg.deformed[1] > g.turning_range_deg.original[1]);
  for (const name of ['deformation_fan.svg', 'foot_drift.svg', 'graph.svg']) {
    const svg = readFileSync(path.join(dir, name), 'utf8');
    assert.match(svg, /^<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/, name);
    assert.ok((svg.match(/<(polyline|circle|path) /g) ?? []).length > 10, name);
  }
});

test('plan reports the search: solutions, tree, culling, modes, progress', () => {
  const treeFile = path.join(tmp, 'tree.json');
  let r = run('plan', scene('narrow'), '--json', '--solutions', '3', '--tree-out', treeFile);
  assert.equal(r.code, 0, r.err);
  const p = r.json();
  for (const key of ['solutions', 'tree_nodes', 'culled_nodes', 'frontier_max', 'mode_frames', 'skill_calls', 'deformed_steps'])
    assert.ok(key in p, key);
  assert.equal(p.solutions, 3);
  assert.equal(p.mode_frames.locomotion, p.frames - 1);
  const tree = JSON.parse(readFileSync(treeFile, 'utf8'));
  assert.equal(tree.nodes.length, p.tree_nodes - 1);
  assert.ok(tree.nodes.every((n) => n.parent >= -1 && n.parent < tree.nodes.length && n.mode === 'locomotion'));
  assert.ok(tree.solution_path.length > 5);

  r = run('plan', scene('narrow'), '--json', '--no-deformations');
  assert.equal(r.code, 0, r.err);
  assert.equal(r.json().deformed_steps, 0);

  // A goal behind a slit too narrow for the body: progress lines while it searches.
  const pen = JSON.parse(readFileSync(scene('obstacles'), 'utf8'));
  // The slit is 0.45 m clear: open on the heuristic's floor grid (0.15 m from walls), closed to the body.
  pen.walls = [[[8.2, 8.2], [9.8, 8.2]], [[9.8, 8.2], [9.8, 8.4]], [[9.8, 8.95], [9.8, 9.8]], [[9.8, 9.8], [8.2, 9.8]], [[8.2, 9.8], [8.2, 8.2]]]
    .map(([from, to]) => ({ from, to }));
  pen.bounds = { min: [0, 0], max: [11, 11] };
  const slit = writeTemp('slit.json', JSON.stringify(pen));
  r = run('plan', slit, '--json', '--progress', '--time-limit', '0.6');
  assert.equal(r.code, 1);
  const lines = r.err.split('\n').filter((l) => l.startsWith('progress: '));
  assert.ok(lines.length >= 2, r.err);
  assert.match(lines[0], /progress: \d+ expansions, frontier \d+, [\d.]+ m from the goal, 0 solutions, \d+ ms/);
  // A small cap per floor cell culls, and so exhausts the hopeless search well within a
  // generous limit (no timing in the assertion).
  const capped = run('plan', slit, '--json', '--time-limit', '60', '--cull-max', '5');
  assert.equal(capped.code, 1);
  assert.ok(capped.json().culled_nodes > 0);
  assert.match(capped.err, /the search exhausted every collision-free motion/);
});
