#!/usr/bin/env bash
# Renders the README's pictures headless (Xvfb, Mesa's software GL) into docs/images:
#   display_<kind>.png   each gafro rviz display on an example scene (gafro_rviz_plugins/scripts/showcase.py)
#   franka_<target>.png  the Panda at each solution of the ROS example visualizing_geometric_primitives
# Builds the workspace first if needed; starts its own ROS master on a private port.
# Usage: make_screenshots.sh [displays|franka]   (default: both)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

"$REPO/scripts/build.sh" >/dev/null
set +u
source "$WORKSPACE/devel/setup.bash"
set -u
export ROS_MASTER_URI="http://localhost:${GAFRO_SCREENSHOT_PORT:-11397}"
OUT="$REPO/docs/images"
TOOLS="$REPO/gafro_rviz_plugins/scripts"
TMP="$(mktemp -d)"
mkdir -p "$OUT"

pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$TMP"
}
trap cleanup EXIT

roscore -p "${ROS_MASTER_URI##*:}" >"$TMP/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do rostopic list >/dev/null 2>&1 && break; sleep 0.2; done

shoot() {  # config output
  python3 "$TOOLS/headless_rviz.py" "$1" "$2" --wait "${GAFRO_SCREENSHOT_WAIT:-8}" --render-area --width 720
  log "wrote ${2#"$REPO"/}"
}

what="${1:-all}"
[ "$what" = all ] || [ "$what" = displays ] || [ "$what" = franka ] || { echo "usage: $0 [displays|franka]" >&2; exit 2; }

[ "$what" = franka ] || for kind in $(python3 "$TOOLS/showcase.py" kinds); do
  python3 "$TOOLS/showcase.py" config "$kind" "$TMP/$kind.rviz"
  python3 "$TOOLS/showcase.py" publish "$kind" >"$TMP/publish_$kind.log" 2>&1 &
  publisher=$!
  shoot "$TMP/$kind.rviz" "$OUT/display_$kind.png"
  kill "$publisher"; wait "$publisher" 2>/dev/null || true
done

# The example's rviz config, without the Displays panel (the picture is the render area).
config="$(rospack find gafro_examples)/config/visualizing_geometric_primitives.rviz"
[ "$what" = displays ] || for target in point line plane sphere circle point_pair; do
  roslaunch gafro_examples visualizing_geometric_primitives.launch target:="$target" rviz:=false >"$TMP/launch_$target.log" 2>&1 &
  launch=$!
  shoot "$config" "$OUT/franka_$target.png"
  kill -INT "$launch"; wait "$launch" 2>/dev/null || true
done
