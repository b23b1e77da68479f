#!/usr/bin/env bash
# Builds the API reference of gafro and gafro_ros (Doxygen, docs/Doxyfile) into OUTPUT_DIR/html; the warnings go
# to OUTPUT_DIR/warnings.log. Installs nothing: without doxygen it says which Debian package to install.
# Usage: make_docs.sh [OUTPUT_DIR]   (default: build/docs under the repository, which git ignores)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

case "${1:-}" in
  -h | --help)
    sed -n '2,4s/^# \{0,1\}//p' "${BASH_SOURCE[0]}"
    exit 0
    ;;
esac
[ $# -le 1 ] || { echo "make_docs.sh: one OUTPUT_DIR at most (see --help)" >&2; exit 2; }

command -v doxygen >/dev/null || { echo "make_docs.sh: doxygen is missing (apt-get install doxygen)" >&2; exit 1; }

out="${1:-$REPO/build/docs}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "$out/html"
warnings="$out/warnings.log"
version="$(sed -n 's:.*<version>\(.*\)</version>.*:\1:p' "$REPO/gafro/package.xml" | head -n1)"

log "doxygen $(doxygen --version): docs/Doxyfile into $out"
cd "$REPO"
# The Doxyfile's settings, then the output place and the version (later settings win).
{
  cat docs/Doxyfile
  printf 'OUTPUT_DIRECTORY = "%s"\n' "$out"
  printf 'WARN_LOGFILE = "%s"\n' "$warnings"
  printf 'PROJECT_NUMBER = "%s"\n' "$version"
} | doxygen -

[ -f "$out/html/index.html" ] || { echo "make_docs.sh: doxygen wrote no $out/html/index.html" >&2; exit 1; }
# Doxygen repeats a warning for each place a comment is shown (a template's members, an overload set).
count="$(grep -c 'warning:' "$warnings" || true)"
distinct="$(grep 'warning:' "$warnings" | sort -u | wc -l)"
echo "index: $out/html/index.html"
echo "warnings: $count ($distinct distinct; in $warnings)"
