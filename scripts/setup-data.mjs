// Puts the default motion database into data/ (git-ignored): copied from ../shared when it
// is there, otherwise downloaded from its public source; every file's sha256 is checked.
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const manifestPath = process.argv[2] ?? path.join(root, 'assets/mocap/cmu69.json');
const manifest = JSON.parse(readFileSync(manifestPath, 'utf8'));
const dataDir = path.join(root, manifest.data_dir);
const sharedDir = path.join(root, manifest.shared_dir);
mkdirSync(dataDir, { recursive: true });

const sha256 = (bytes) => createHash('sha256').update(bytes).digest('hex');

// The public copy of a trimmed clip holds more frames: keep the header and the first N
// motion lines, set "Frames: N", and normalise line endings (as the shared copy was made).
function trim(text, frames) {
  const lines = text.replace(/\r\n?/g, '\n').split('\n');
  const motion = lines.findIndex((l) => l.trim() === 'MOTION');
  const header = lines.slice(0, motion + 3).map((l) => (l.startsWith('Frames:') ? `Frames: ${frames}` : l));
  return [...header, ...lines.slice(motion + 3, motion + 3 + frames)].join('\n') + '\n';
}

let failed = false;
for (const clip of manifest.clips) {
  const target = path.join(dataDir, clip.file);
  if (existsSync(target) && sha256(readFileSync(target)) === clip.sha256) continue;
  let bytes;
  const shared = path.join(sharedDir, clip.file);
  if (existsSync(shared)) {
    bytes = readFileSync(shared);
  } else {
    process.stdout.write(`modus: downloading ${clip.file} from ${clip.source_url}\n`);
    try {
      const response = await fetch(clip.source_url);
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      let text = await response.text();
      text = clip.source_trim_frames ? trim(text, clip.source_trim_frames) : text.replace(/\r\n?/g, '\n');
      bytes = Buffer.from(text);
    } catch (error) {
      console.error(`modus: cannot download ${clip.file}: ${error.message}`);
      failed = true;
      continue;
    }
  }
  const digest = sha256(bytes);
  if (digest !== clip.sha256) {
    console.error(`modus: ${clip.file}: sha256 ${digest} does not match the manifest's ${clip.sha256}`);
    failed = true;
    continue;
  }
  writeFileSync(target, bytes);
}
if (failed) process.exit(1);
console.log(`modus: ${manifest.clips.length} clips of ${manifest.database} ready in ${path.relative(root, dataDir)}/`);
