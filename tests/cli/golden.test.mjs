// The golden plans (tests/golden/): every case planned again gives the recorded summary and
// the recorded frames, so that a change which should not change plans provably does not.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { cases, goldenFile, recordAll } from '../golden/golden-plans.mjs';

test('the golden plans are planned as recorded', async () => {
  const golden = JSON.parse(readFileSync(goldenFile, 'utf8'));
  assert.equal(golden.length, cases.length, 'tests/golden/plans.json does not hold the cases of golden-plans.mjs');
  assert.ok(golden.length >= 40);
  const now = await recordAll();
  for (let i = 0; i < golden.length; i++) {
    assert.equal(now[i].name, golden[i].name);
    assert.equal(now[i].code, golden[i].code, golden[i].name);
    assert.deepEqual(now[i].summary, golden[i].summary, golden[i].name);
    assert.equal(now[i].frames_sha256, golden[i].frames_sha256, `${golden[i].name}: the frames differ`);
  }
});
