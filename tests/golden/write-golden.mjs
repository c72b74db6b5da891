// Rewrites tests/golden/plans.json from the current build (build/native/modus). Only on
// purpose: the file is what proves a refactor changes no plan.
import { writeFileSync } from 'node:fs';
import { goldenFile, recordAll } from './golden-plans.mjs';

const plans = await recordAll();
writeFileSync(goldenFile, `${JSON.stringify(plans, null, 1)}\n`);
console.log(`wrote ${plans.length} plans to ${goldenFile}`);
