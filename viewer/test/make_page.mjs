// Builds a replay page the way `mot ... --html` does: viewer/template.html with its two placeholders
// replaced by the bundle (dist/viewer.js) and the replay JSON (with "</" escaped as "<\/").
//   usage: node viewer/test/make_page.mjs SAMPLE.json OUT.html      (run `npm run build` first)
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '..');
const [jsonPath, outPath] = process.argv.slice(2);
if (!jsonPath || !outPath) {
  console.error('usage: node make_page.mjs SAMPLE.json OUT.html');
  process.exit(2);
}
const JS = '/*MOT_VIEWER_JS*/';
const DATA = '/*MOT_REPLAY_DATA*/';
const bundlePath = path.join(root, 'dist', 'viewer.js');
if (!fs.existsSync(bundlePath)) {
  console.error(`make_page: ${bundlePath} is missing: run "npm run build" in ${root}`);
  process.exit(1);
}
const template = fs.readFileSync(path.join(root, 'template.html'), 'utf8');
for (const p of [JS, DATA]) {
  const n = template.split(p).length - 1;
  if (n !== 1) {
    console.error(`make_page: template.html holds ${p} ${n} times (expected once)`);
    process.exit(1);
  }
}
const bundle = fs.readFileSync(bundlePath, 'utf8');
let json = fs.readFileSync(jsonPath, 'utf8').trim();
JSON.parse(json); // fail early on invalid JSON
json = json.split('</').join('<\\/');
// The bundle first, then the data (the data tag precedes the script tag, so each first occurrence is the
// template's own, whatever the data hold); functions as replacements, so no "$&" pattern gets interpreted.
const page = template.replace(JS, () => bundle).replace(DATA, () => json);
fs.mkdirSync(path.dirname(path.resolve(outPath)), { recursive: true });
fs.writeFileSync(outPath, page);
console.log(`make_page: wrote ${outPath} (${(page.length / 1024).toFixed(1)} KiB)`);
