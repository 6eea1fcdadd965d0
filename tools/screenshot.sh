#!/usr/bin/env bash
# Renders, under Xvfb (no display needed), the editor with the recommended sword example playing
# to docs/images/editor.png and the viewport's image of the sword take with its
# truth ghost (kinegraph-cli render, frame 620) to docs/images/viewport.png and the
# Scopes dock with the swivel node's four UA traces and the two yaw state machines'
# timelines after 12 s of the take to docs/images/scopes.png, and the editor with the
# live viewport turned to Top (--viewport-camera top) to docs/images/editor-viewport-top.png, and
# the canvas inside the sword example's "Truth ghost" subnetwork (--enter) to
# docs/images/editor-subnetwork.png, and the example plugins (examples/plugins, built
# against the SDK installed to a temporary prefix) in the palette to
# docs/images/editor-plugins.png. Sets up
# Debian packages and builds kinegraph and kinegraph-cli (release).
# Usage: tools/screenshot.sh [OUT.png] [GRAPH]   (KINEGRAPH_PRESET=ci reuses the CI build)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/images/editor.png}"
graph="${2:-examples/graphs/sword.kgraph}"

bash tools/setup-debian.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/runtime-$(id -u)}"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 0700 "$XDG_RUNTIME_DIR"
preset="${KINEGRAPH_PRESET:-release}"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)" --target kinegraph kinegraph-cli
mkdir -p "$(dirname "$out")"
# xcb under Xvfb: the same platform and fonts a desktop user gets.
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1680x1050x24" \
  "build/$preset/app/kinegraph" "$graph" --rate 120 --select swivel --screenshot "$out" --after-ms 4000

# The live viewport from the top (Top in its toolbar), the editor around it.
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1680x1050x24" \
  "build/$preset/app/kinegraph" "$graph" --rate 120 --viewport-camera top --screenshot docs/images/editor-viewport-top.png --after-ms 4000

# Inside a subnetwork: the breadcrumb, the members, the crossing wires as labelled stubs.
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1680x1050x24" \
  "build/$preset/app/kinegraph" "$graph" --rate 120 --enter "Truth ghost" --screenshot docs/images/editor-subnetwork.png --after-ms 4000

frames="$(mktemp -d)"
xvfb-run -a "build/$preset/app/kinegraph-cli" render examples/graphs/sword.kgraph \
  --frames 620:620 --size 1100x760 --out "$frames"
mv "$frames/frame_000620.png" docs/images/viewport.png
rmdir "$frames"

QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1680x1050x24" \
  "build/$preset/app/kinegraph" examples/graphs/sword.kgraph --rate 120 \
  --probe swivel.left_arm --probe swivel.right_arm --probe swivel.left_leg --probe swivel.right_leg \
  --probe upper_state.state --probe lower_state.state \
  --screenshot docs/images/scopes.png --screenshot-dock scopeDock --after-ms 12000

# The example plugins against the installed SDK, in the palette (docs/plugins.md).
sdk="$(mktemp -d)"
cmake --install "build/$preset" --component sdk --prefix "$sdk/prefix" >/dev/null
cmake -S examples/plugins -B "$sdk/build" -G Ninja -DCMAKE_PREFIX_PATH="$sdk/prefix" >/dev/null
cmake --build "$sdk/build" >/dev/null
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1680x1050x24" \
  "build/$preset/app/kinegraph" examples/graphs/sword.kgraph --no-play \
  --plugins "$sdk/build/one_euro" --plugins "$sdk/build/latency" \
  --screenshot docs/images/editor-plugins.png --after-ms 2500
rm -rf "$sdk"
