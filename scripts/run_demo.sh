#!/usr/bin/env bash
# Installs what is missing, builds, and runs the demo (headless: it prints to the terminal).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

"$REPO/scripts/install_dependencies.sh"
"$REPO/scripts/build.sh"
log "demo"
"$WORKSPACE/devel/lib/gafro_examples/demo"
