// Runs the native benchmark and the same measurements on the WebAssembly build under node,
// and prints both side by side as one JSON object (times are medians over the runs; a plan
// time is the search; the total adds synthesising the motion, the per-frame collision check
// and, for WebAssembly, copying the motion out for the page). When OMPL was found at build
// time, build/native/modus_bench_rrt compares our arm RRT with OMPL's RRTConnect ("arm_rrt").
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const runs = Number(process.argv[2] ?? 10);
const median = (v) => {
  const s = [...v].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

const native = JSON.parse(execFileSync(path.join(root, 'build/native/modus_bench'), [root, String(runs)], { encoding: 'utf8' }));

const createModus = createRequire(import.meta.url)(path.join(root, 'build/wasm/modus_node.cjs'));
const Module = await createModus({ wasmBinary: readFileSync(path.join(root, 'build/wasm/modus_node.wasm')) });
const planner = new Module.Planner();
const manifest = JSON.parse(readFileSync(path.join(root, 'assets/mocap/cmu69.json'), 'utf8'));
for (const c of manifest.clips)
  planner.addClip(c.file, readFileSync(path.join(root, manifest.data_dir, c.file), 'utf8'), c.label, c.first_frame, c.last_frame);
const build = [];
for (let i = 0; i < runs; i++) {
  const t0 = performance.now();
  planner.buildGraph();
  build.push(performance.now() - t0);
}
const wasm = { platform: 'wasm (node)', runs, graph_build_ms: median(build), plan_ms: {}, plan_total_ms: {}, success_rate: {} };
for (const name of ['corridor', 'obstacles', 'narrow', 'door', 'door_obstacles']) {
  const text = readFileSync(path.join(root, 'assets/scenes', `${name}.json`), 'utf8');
  planner.setScene(text);
  const [gx, gz] = JSON.parse(text).goal.position;
  // One untimed plan first: V8 compiles WebAssembly in tiers, and the first calls of the
  // planning code would run in the baseline tier (native code is compiled ahead of time).
  planner.plan(gx, gz, runs + 1, 60);
  const times = [];
  const search = [];
  let solved = 0;
  for (let seed = 1; seed <= runs; seed++) {
    const t0 = performance.now();
    const summary = JSON.parse(planner.plan(gx, gz, seed, 60));
    times.push(performance.now() - t0);
    solved += summary.success ? 1 : 0;
    search.push(summary.plan_ms);
  }
  wasm.plan_ms[name] = median(search);
  wasm.plan_total_ms[name] = median(times);
  wasm.success_rate[name] = solved / runs;
}
wasm.heap_mb = Module.HEAP8.length / (1024 * 1024);

const ratio = Object.fromEntries(Object.keys(native.plan_ms).map((k) => [k, wasm.plan_ms[k] / native.plan_ms[k]]));
// Our RRT against OMPL's RRTConnect on the same arm reach problems (native only).
const rrtBench = path.join(root, 'build/native/modus_bench_rrt');
const armRrt = existsSync(rrtBench) ? JSON.parse(execFileSync(rrtBench, [root], { encoding: 'utf8' })) : null;

const round = (x) => Math.round(x * 100) / 100;
const armRrtMet = armRrt ? armRrt.target.met : true;
const report = {
  native,
  wasm,
  arm_rrt: armRrt ?? 'not built: OMPL (libompl-dev) was not found when build/native was configured',
  wasm_over_native: { graph_build: round(wasm.graph_build_ms / native.graph_build_ms), ...Object.fromEntries(Object.entries(ratio).map(([k, v]) => [`plan_${k}`, round(v)])) },
  targets: {
    obstacles_plan_native_ms_max: 30,
    narrow_plan_native_ms_max: 100,
    door_plan_native_ms_max: 250,
    graph_build_native_ms_max: 300,
    wasm_over_native_max: 1.5,
    wasm_heap_mb_max: 64,
    arm_rrt_no_slower_than_rrtconnect: armRrt ? armRrtMet : null,
    met: native.plan_ms.obstacles <= 30 && native.plan_ms.narrow <= 100 && native.graph_build_ms <= 300 &&
      native.plan_ms.door <= 250 && native.plan_ms.door_obstacles <= 250 &&
      Object.values(ratio).every((r) => r <= 1.5) && wasm.heap_mb <= 64 && armRrtMet,
  },
};
console.log(JSON.stringify(report, null, 2));
