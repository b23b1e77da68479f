#!/usr/bin/env bash
# Formats, or checks, the C++ lines a change touches (.clang-format at the repository root; clang-format 14).
# Legacy lines the change does not touch are left as they are: the tree is not reformatted wholesale.
# Usage: format.sh [--check] [--base REV]   (format.sh --help says more)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

EXTENSIONS="hpp,hxx,cpp,h"
PATTERNS=('*.hpp' '*.hxx' '*.cpp' '*.h')

usage() {
  cat <<'EOF'
Usage: scripts/format.sh [--check] [--base REV]

Formats in place, with clang-format and the repository's .clang-format, the lines of C++ files (.hpp, .hxx,
.cpp, .h) that differ between the working tree and REV, and new files not yet added to git as a whole.
Lines the change does not touch are left as they are.

  --check     format nothing: print the diff that formatting would make to the changed lines, and exit 1
              when there is one (0 when the changed lines are formatted)
  --base REV  the revision to compare with. Default: HEAD when the tree has changes (tracked files, or new
              C++ files); for a clean tree (a fresh clone, as in CI) HEAD~1, so that the last commit's changes
              are checked; without HEAD~1 (one commit, a shallow clone) there is nothing to check
  -h, --help  this text

Needs clang-format and git-clang-format, both from the Debian package clang-format (apt-get install
clang-format); clang-format 14 (Debian 12's) is the version the configuration is written for. CLANG_FORMAT
names another clang-format binary.
EOF
}

die() {
  echo "format.sh: $*" >&2
  exit 2
}

check=false
base=""
while [ $# -gt 0 ]; do
  case "$1" in
    --check) check=true ;;
    --base)
      [ $# -ge 2 ] || die "--base needs a revision (see --help)"
      base="$2"
      shift
      ;;
    --base=*) base="${1#--base=}" ;;
    -h | --help)
      usage
      exit 0
      ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
  shift
done

# The tools: clang-format 14 first, then whatever clang-format is on PATH; git-clang-format beside it.
clang_format="${CLANG_FORMAT:-}"
if [ -z "$clang_format" ]; then
  for candidate in clang-format-14 clang-format; do
    if command -v "$candidate" >/dev/null; then
      clang_format="$(command -v "$candidate")"
      break
    fi
  done
fi
[ -n "$clang_format" ] || die "clang-format is missing: install the Debian package clang-format (apt-get install clang-format)"
[ -x "$clang_format" ] || clang_format="$(command -v "$clang_format" || true)"
[ -n "$clang_format" ] || die "CLANG_FORMAT='${CLANG_FORMAT:-}' is not a program"
git_clang_format=""
for candidate in git-clang-format-14 git-clang-format /usr/lib/llvm-14/bin/git-clang-format; do
  if command -v "$candidate" >/dev/null; then
    git_clang_format="$(command -v "$candidate")"
    break
  fi
done
[ -n "$git_clang_format" ] || die "git-clang-format is missing: install the Debian package clang-format (apt-get install clang-format)"
version="$("$clang_format" --version | sed -n 's/.*clang-format version \([0-9]*\).*/\1/p')"
if [ "$version" != "14" ]; then
  echo "format.sh: note: $clang_format is version ${version:-unknown}; .clang-format is written for clang-format 14, whose layout may differ" >&2
fi

cd "$REPO"
git rev-parse --is-inside-work-tree >/dev/null 2>&1 || die "$REPO is not a git working tree"

# New C++ files git does not know yet: a change touches every line of them.
new_files=()
while IFS= read -r -d '' file; do
  [ -L "$file" ] || new_files+=("$file")
done < <(git ls-files --others --exclude-standard -z -- "${PATTERNS[@]}")

if [ -n "$base" ]; then
  git rev-parse --verify --quiet "$base^{commit}" >/dev/null || die "--base '$base' is not a commit"
  what="the changes since $base"
elif ! git rev-parse --verify --quiet HEAD >/dev/null; then
  echo "format.sh: no commit yet: nothing to compare with, nothing to check"
  exit 0
elif [ -n "$(git status --porcelain --untracked-files=no)" ] || [ ${#new_files[@]} -gt 0 ]; then
  base=HEAD
  what="the uncommitted changes (against HEAD)"
elif git rev-parse --verify --quiet 'HEAD~1^{commit}' >/dev/null; then
  base=HEAD~1
  what="the last commit's changes (the tree is clean; against HEAD~1)"
else
  echo "format.sh: the tree is clean and HEAD has no parent (one commit, or a shallow clone): nothing to check"
  exit 0
fi

# git-clang-format exits 0 when nothing needs formatting, 1 when it formatted or would format, more on errors.
run_git_clang_format() {
  local status=0
  "$git_clang_format" --binary "$clang_format" --extensions "$EXTENSIONS" "$@" "$base" -- || status=$?
  [ "$status" -le 1 ] || die "git-clang-format failed (exit status $status)"
}

if $check; then
  echo "format.sh: checking the C++ lines of $what"
  report="$(mktemp)"
  trap 'rm -f "$report"' EXIT
  run_git_clang_format --diff >"$report"
  failed=false
  if grep -q '^diff --git' "$report"; then
    cat "$report"
    failed=true
  fi
  for file in "${new_files[@]}"; do
    if ! "$clang_format" --style=file "$file" | diff -u --label "a/$file" --label "b/$file" "$file" -; then
      failed=true
    fi
  done
  if $failed; then
    hint="scripts/format.sh"
    [ "$base" = HEAD ] || hint="scripts/format.sh --base $base"
    echo "format.sh: the changed lines above are not formatted as .clang-format says; '$hint' formats them" >&2
    exit 1
  fi
  echo "format.sh: the changed lines are formatted"
else
  echo "format.sh: formatting the C++ lines of $what"
  # --force: the files to format are those with changes, which git-clang-format would otherwise refuse to touch.
  run_git_clang_format --force
  for file in "${new_files[@]}"; do
    "$clang_format" --style=file -i "$file"
    echo "    $file (new file, formatted as a whole)"
  done
fi
