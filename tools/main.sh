#!/usr/bin/env bash
# The main job: set up, build, run the paper's walking scenario (heeltoe walk, default scenarios/maeba_walk.scn) and
# the feedback scenario with its icy stretch (scenarios/maeba_walk_feedback.scn), plot both beside the paper's
# figures, and write the replay of each (heeltoe view) beside its CSV files; then a 3-D run (a tilted box dropped on
# the ground, scenarios/box_tumble.scn) and its replay. Writes into ./out: maeba_walk_*.csv, maeba_walk.html,
# maeba_walk_feedback_*.csv, maeba_walk_feedback.html, box_tumble_*.csv, box_tumble.html, img/*.png.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HEELTOE_WITH_PYTHON=1 bash "$here/tools/setup.sh" "$here/build"
mkdir -p "$here/out"
cd "$here/out"
"$here/build/apps/heeltoe" walk
"$here/build/apps/heeltoe" view maeba_walk_state.csv --scenario "$here/scenarios/maeba_walk.scn"
"$here/build/venv/bin/python" "$here/tools/plot_maeba.py" --state maeba_walk_state.csv --events maeba_walk_events.csv \
  --out "$here/out/img"
"$here/build/apps/heeltoe" walk --scenario "$here/scenarios/maeba_walk_feedback.scn"
"$here/build/apps/heeltoe" view maeba_walk_feedback_state.csv --scenario "$here/scenarios/maeba_walk_feedback.scn"
"$here/build/venv/bin/python" "$here/tools/plot_maeba.py" --state maeba_walk_feedback_state.csv \
  --events maeba_walk_feedback_events.csv --prefix maeba_walk_feedback --out "$here/out/img"
"$here/build/apps/heeltoe" walk --scenario "$here/scenarios/box_tumble.scn"
"$here/build/apps/heeltoe" view box_tumble_state.csv --scenario "$here/scenarios/box_tumble.scn"
