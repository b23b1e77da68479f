#!/usr/bin/env bash
# Installs what is missing, builds the demo (only what it needs: the rest of the workspace builds with
# build.sh or run_tests.sh), and runs it (headless: it prints to the terminal).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

"$REPO/scripts/install_dependencies.sh"
"$REPO/scripts/build.sh" demo
log "demo"
"$WORKSPACE/devel/lib/gafro_examples/demo"
