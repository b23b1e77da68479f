#!/usr/bin/env bash
# Builds the catkin workspace (Release) in $GAFRO_WORKSPACE (default: .ws in the repository): everything, or
# only the make targets given as arguments (and what they need).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mkdir -p "$WORKSPACE"
if [ ! -e "$WORKSPACE/src" ]; then
  ln -s "$REPO" "$WORKSPACE/src"
fi
cd "$WORKSPACE"
log "catkin_make in $WORKSPACE"
catkin_make -j"$JOBS" "${CATKIN_ARGS[@]}" "$@"
