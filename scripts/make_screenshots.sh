#!/usr/bin/env bash
# Renders the README's pictures headless (Xvfb, Mesa's software GL) into docs/images:
#   display_<kind>.png   each gafro rviz display on an example scene (gafro_rviz_plugins/scripts/showcase.py)
#   franka_<target>.png  the Panda at each solution of the ROS example visualizing_geometric_primitives
#   interactive_target.png  franka_inverse_kinematics.launch: the Panda following its marker onto a sphere target
# Builds the workspace first if needed; starts its own ROS master on a private port.
# Usage: make_screenshots.sh [displays|franka|interactive]   (default: all)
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
[ "$what" = all ] || [ "$what" = displays ] || [ "$what" = franka ] || [ "$what" = interactive ] ||
  { echo "usage: $0 [displays|franka|interactive]" >&2; exit 2; }

[ "$what" = all ] || [ "$what" = displays ] && for kind in $(python3 "$TOOLS/showcase.py" kinds); do
  python3 "$TOOLS/showcase.py" config "$kind" "$TMP/$kind.rviz"
  python3 "$TOOLS/showcase.py" publish "$kind" >"$TMP/publish_$kind.log" 2>&1 &
  publisher=$!
  shoot "$TMP/$kind.rviz" "$OUT/display_$kind.png"
  kill "$publisher"; wait "$publisher" 2>/dev/null || true
done

# The example's rviz config, without the Displays panel (the picture is the render area).
config="$(rospack find gafro_examples)/config/visualizing_geometric_primitives.rviz"
{ [ "$what" = all ] || [ "$what" = franka ]; } && for target in point line plane sphere circle point_pair; do
  roslaunch gafro_examples visualizing_geometric_primitives.launch target:="$target" rviz:=false >"$TMP/launch_$target.log" 2>&1 &
  launch=$!
  shoot "$config" "$OUT/franka_$target.png"
  kill -INT "$launch"; wait "$launch" 2>/dev/null || true
done

# The headline launch: the marker's menu set to "point onto sphere", the marker dragged beside the hand; the
# picture shows the marker, the sphere about it (the gafro display), the tool point on it and the arm there.
if [ "$what" = all ] || [ "$what" = interactive ]; then
  roslaunch gafro_ros franka_inverse_kinematics.launch rviz:=false >"$TMP/launch_interactive.log" 2>&1 &
  launch=$!
  for _ in $(seq 100); do rostopic list 2>/dev/null | grep -q target_marker/feedback && break; sleep 0.2; done
  sleep 1
  feedback="rostopic pub -1 /inverse_kinematics_node/target_marker/feedback visualization_msgs/InteractiveMarkerFeedback"
  entry=$(rostopic echo -n1 /inverse_kinematics_node/target_marker/update_full | grep -B2 'point onto sphere' | sed -n 's/.*id: \([0-9]*\).*/\1/p' | head -1)
  $feedback "{header: {frame_id: panda_link0}, client_id: screenshot, marker_name: target, event_type: 2, menu_entry_id: $entry}" >/dev/null
  $feedback "{header: {frame_id: panda_link0}, client_id: screenshot, marker_name: target, event_type: 1,
    pose: {position: {x: 0.5, y: 0.2, z: 0.3}, orientation: {x: 0.92388, y: 0.38268, z: 0, w: 0}}}" >/dev/null
  sed 's/Fixed Frame: base_link/Fixed Frame: panda_link0/' "$(rospack find gafro_ros)/config/inverse_kinematics.rviz" >"$TMP/interactive.rviz"
  shoot "$TMP/interactive.rviz" "$OUT/interactive_target.png"
  rostopic echo -n1 /inverse_kinematics_node/status
  kill -INT "$launch"; wait "$launch" 2>/dev/null || true
fi
