#!/usr/bin/env bash
# Sets up a Debian 12 machine (needs root or sudo), builds Kinegraph (Release) and
# runs the main job on the recommended sword pipeline (three virtual trackers from CMU 02_07 in,
# the whole skeleton out):
#  - with a display ($DISPLAY or $WAYLAND_DISPLAY set): the editor, `kinegraph`,
#    opened on the graph and playing its take;
#  - without one (or with KINEGRAPH_HEADLESS=1): a headless run that prints a
#    summary, writes the reconstructed animation to build/example.bvh and the
#    predicted swivel of each limb and the two state machines' states to
#    build/example-probes.csv.
# Usage: tools/run-example.sh [GRAPH] [extra kinegraph / kinegraph-cli run options]
set -euo pipefail
cd "$(dirname "$0")/.."
graph="${1:-examples/graphs/sword.kgraph}"
shift || true

bash tools/setup-debian.sh
cmake --preset release >/dev/null
if [ -z "${KINEGRAPH_HEADLESS:-}" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  cmake --build --preset release -j "$(nproc)" --target kinegraph
  exec build/release/app/kinegraph "$graph" "$@"
fi
cmake --build --preset release -j "$(nproc)" --target kinegraph-cli
if [ "$graph" = examples/graphs/sword.kgraph ] && [ $# -eq 0 ]; then
  set -- --frames 1126 --bvh-out build/example.bvh \
    --probe swivel.left_arm --probe swivel.right_arm --probe swivel.left_leg --probe swivel.right_leg \
    --probe upper_state.state --probe lower_state.state --probe-out build/example-probes.csv
fi
exec build/release/app/kinegraph-cli run "$graph" --rate 60 "$@"
