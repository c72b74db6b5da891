// The golden plans: a fixed set of CLI plans over every shipped scene, seeds and options,
// each recorded as its summary (every field but times) and a digest of its frames and object
// tracks. tests/cli/golden.test.mjs replans them and compares; write-golden.mjs rewrites the
// file, which is done only on purpose (a change meant to change plans), saying why in the commit.
import { spawn } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const goldenFile = path.join(root, 'tests/golden/plans.json');
const modus = path.join(root, 'build/native/modus');

const seeds = (n, from = 1) => Array.from({ length: n }, (_, i) => i + from);

// Every shipped scene over several seeds; a few with other goals and search options, and
// unsolvable ones, so that failures' reasons are pinned down too.
export const cases = [
  ...seeds(8).map((s) => ({ scene: 'corridor', args: ['--seed', String(s)] })),
  ...seeds(8).map((s) => ({ scene: 'obstacles', args: ['--seed', String(s)] })),
  ...seeds(5).map((s) => ({ scene: 'narrow', args: ['--seed', String(s)] })),
  ...seeds(5).map((s) => ({ scene: 'tight', args: ['--seed', String(s)] })),
  ...seeds(7).map((s) => ({ scene: 'door', args: ['--seed', String(s)] })),
  ...seeds(7).map((s) => ({ scene: 'door_obstacles', args: ['--seed', String(s)] })),
  { scene: 'obstacles', args: ['--seed', '3', '--goal', '8.5,1.5'] },
  { scene: 'obstacles', args: ['--seed', '4', '--no-deformations'] },
  { scene: 'narrow', args: ['--seed', '2', '--no-culling', '--solutions', '3'] },
  { scene: 'corridor', args: ['--seed', '5', '--cull-max', '3'] },
  { scene: 'obstacles', args: ['--seed', '1', '--goal', '2.6,2.4'] },  // inside boxes[0]
  { scene: 'door', args: ['--seed', '2', '--goal', '3.0,2.5'] },        // on the start's side
  { scene: 'corridor', args: ['--seed', '1', '--goal', '100,100'] },    // outside the bounds
];

// A summary without its times (plan_ms and each skill's ms).
export function untimed(summary) {
  const { plan_ms, skill_stats, ...rest } = summary;
  return { ...rest, skill_stats: (skill_stats ?? []).map(({ ms, ...counts }) => counts) };
}

function exec(args) {
  return new Promise((resolve) => {
    const child = spawn(modus, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    child.stdout.on('data', (d) => { out += d; });
    child.stderr.on('data', (d) => { err += d; });
    child.on('close', (code) => resolve({ code, out, err }));
  });
}

// Plans one case: {name, code, summary, frames_sha256}.
export async function record(c, dir) {
  const name = [c.scene, ...c.args].join(' ');
  const out = path.join(dir, `${name.replace(/[^\w.-]+/g, '_')}.json`);
  const r = await exec(['plan', path.join(root, 'assets/scenes', `${c.scene}.json`), '--json', '--time-limit', '60',
    '--out', out, ...c.args]);
  const summary = untimed(JSON.parse(r.out));
  let digest = null;
  if (summary.success) {
    const plan = JSON.parse(readFileSync(out, 'utf8'));
    digest = createHash('sha256').update(JSON.stringify({ frames: plan.frames, objects: plan.objects })).digest('hex');
  }
  return { name, code: r.code, summary, frames_sha256: digest };
}

// Every case, two at a time.
export async function recordAll() {
  const dir = mkdtempSync(path.join(tmpdir(), 'modus-golden-'));
  const results = new Array(cases.length);
  let next = 0;
  const worker = async () => {
    for (let i = next++; i < cases.length; i = next++) results[i] = await record(cases[i], dir);
  };
  await Promise.all([worker(), worker()]);
  rmSync(dir, { recursive: true, force: true });
  return results;
}
