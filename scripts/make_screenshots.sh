#!/usr/bin/env bash
# Renders the README's pictures headless (Xvfb, Mesa's software GL) into docs/images:
#   display_<kind>.png   each gafro rviz display on an example scene (gafro_rviz_plugins/scripts/showcase.py)
#   franka_<target>.png  the Panda at each solution of the ROS example visualizing_geometric_primitives
#   interactive_target.png  franka_inverse_kinematics.launch: the Panda following its marker onto a sphere target
#   optimal_control_plan.png  franka_optimal_control.launch: a planned reaching motion as robot poses (checked after)
# Builds the workspace first if needed; starts its own ROS master on a private port.
# Usage: make_screenshots.sh [displays|franka|interactive|optimal_control]   (default: all)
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
[ "$what" = all ] || [ "$what" = displays ] || [ "$what" = franka ] || [ "$what" = interactive ] || [ "$what" = optimal_control ] ||
  { echo "usage: $0 [displays|franka|interactive|optimal_control]" >&2; exit 2; }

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

# The plan's picture shows its robot poses: the start's grey-blue and the end's orange (gafro_ros::ghostColour), each
# lit and blended with the background, in enough pixels and apart. Fails otherwise.
check_plan_picture() {  # picture
  python3 - "$TOOLS" "$1" <<'EOF'
import subprocess
import sys

import numpy

tools, picture = sys.argv[1], sys.argv[2]
sys.path.insert(0, tools)
from headless_rviz import read_ppm

width, height, data = read_ppm(subprocess.run(["convert", picture, "ppm:-"], check=True, stdout=subprocess.PIPE).stdout)
rgb = numpy.frombuffer(data, dtype=numpy.uint8).reshape(height, width, 3).astype(int)
r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
# Orange (1, 0.5, 0.05) at alpha 0.6; grey-blue (0.55, 0.68, 0.92) at alpha 0.4, not the saturated blue of the tool path.
masks = {
    "the end pose's orange": (r >= 90) & (r - g >= 25) & (g - b >= 15),
    "the start pose's grey-blue": (b >= 60) & (b - r >= 8) & (b - r <= 70) & (b >= g) & (g >= r),
}
centres = []
for name, mask in masks.items():
    count = int(mask.sum())
    print("%s: %d pixels" % (name, count))
    if count < 300:
        sys.exit("%s: %s in %d pixels, expected at least 300: the plan's poses are not drawn" % (picture, name, count))
    rows, columns = numpy.nonzero(mask)
    centres.append(numpy.array([columns.mean(), rows.mean()]))
distance = float(numpy.linalg.norm(centres[0] - centres[1]))
print("their centres %.0f pixels apart" % distance)
if distance < 0.03 * width:
    sys.exit("%s: the start and end poses are drawn in one place (%.0f pixels apart): the plan does not move" % (picture, distance))
EOF
}

# The optimal-control launch with the robot at rest in ready (mpc:=false): a plan to a point beside and below the hand,
# the tool the TCP's origin, drawn as robot poses on ~plan_poses with its tool path. The robot model is hidden: it
# stands where the first pose is.
if [ "$what" = all ] || [ "$what" = optimal_control ]; then
  roslaunch gafro_ros franka_optimal_control.launch rviz:=false mpc:=false >"$TMP/launch_optimal_control.log" 2>&1 &
  launch=$!
  pids+=("$launch")
  service=/optimal_control_node/plan_reaching_motion
  # grep without -q reads the whole list: rosservice does not stop on a closed pipe (pipefail).
  for _ in $(seq 150); do rosservice list 2>/dev/null | grep -x "$service" >/dev/null && break; sleep 0.2; done
  rosservice list 2>/dev/null | grep -x "$service" >/dev/null ||
    { cat "$TMP/launch_optimal_control.log" >&2; echo "no $service" >&2; exit 1; }
  rosservice call "$service" "{target: {header: {frame_id: panda_link0}, primitives: {points: [{position: {x: 0.45, y: 0.25, z: 0.3}}]}},
    tool: {points: [{position: {x: 0, y: 0, z: 0}}]}}" >"$TMP/plan.yaml"
  grep -E '^(success|status|residual):' "$TMP/plan.yaml" || true
  sed -e 's/Fixed Frame: base_link/Fixed Frame: panda_link0/' \
      -e '/Class: rviz\/RobotModel/,/^      Value:/{s/Enabled: true/Enabled: false/;s/Value: true/Value: false/}' \
      "$(rospack find gafro_ros)/config/optimal_control.rviz" >"$TMP/optimal_control.rviz"
  shoot "$TMP/optimal_control.rviz" "$OUT/optimal_control_plan.png"
  check_plan_picture "$OUT/optimal_control_plan.png"
  kill -INT "$launch"; wait "$launch" 2>/dev/null || true
fi
