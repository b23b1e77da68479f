#!/usr/bin/env bash
# Builds and runs the benchmarks; each row is printed beside its peer with the ratio.
export GAFRO_BUILD_BENCHMARKS=ON
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

"$REPO/scripts/install_dependencies.sh"
"$REPO/scripts/build.sh"
"$WORKSPACE/devel/lib/gafro/gafro_benchmark_algebra" "$@"
"$WORKSPACE/devel/lib/gafro/gafro_benchmark_robot" "$@"
"$WORKSPACE/devel/lib/gafro/gafro_benchmark_inverse_kinematics"
