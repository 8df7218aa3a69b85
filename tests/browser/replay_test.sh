#!/usr/bin/env bash
# The replay pages in a real browser: `mot run --html` on the squat (251 frames) and on the two rocks (one
# frame, with the rocks and the contact forces), each checked by viewer/test/replay_test.mjs in headless
# chromium: no console error, a canvas that is not blank, the knee's pixels change from t = 0 to the end,
# the plots' time cursor follows, a screenshot is written.  Usage: replay_test.sh MOT_BINARY OUT_DIR
set -euo pipefail
mot=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
for tool in node /usr/bin/chromium; do
  command -v "$tool" >/dev/null || { echo "browser test: $tool not found: run scripts/deps.sh"; exit 1; }
done
[[ -d viewer/node_modules/puppeteer-core ]] || { echo "browser test: viewer/node_modules missing: run scripts/deps.sh"; exit 1; }
"$mot" run examples/squat.yaml --out "$out" --html --no-plot >/dev/null
"$mot" run examples/two_rocks.yaml --out "$out" --html >/dev/null
ls -l "$out"/*.html
node viewer/test/replay_test.mjs "$out/squat.html" "$out/squat_replay.png" LLowLeg   # the knee: LKneeSag's child
node viewer/test/replay_test.mjs "$out/two_rocks.html" "$out/two_rocks_replay.png" LLowLeg
