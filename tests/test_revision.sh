#!/usr/bin/env bash
# The revision a build records (versions.json, the run identity, `bench --version`) is the source
# tree's at build time, not at configure time: cmake/git_revision.cmake runs at every build.
#   tests/test_revision.sh BENCH_EXE
# 1. The binary under test claims the revision `git describe` gives for its tree now (it is built
#    from it; a stale claim is what a configure-time revision gave after the next commit).
# 2. The script in a scratch repository: a commit, an edit ("-dirty") and the next commit each
#    rewrite the header with the new revision; a build with nothing changed leaves it untouched.
set -euo pipefail
bench=${1:?usage: $0 BENCH_EXE}
root=$(cd "$(dirname "$0")/.." && pwd)
script=$root/cmake/git_revision.cmake
fail() { echo "FAIL: $*"; exit 1; }

claimed=$("$bench" --version | sed -n 's/^bench [^ ]* (\(.*\))$/\1/p')
[ -n "$claimed" ] || fail "bench --version printed no revision: $("$bench" --version)"
if now=$(git -C "$root" describe --always --dirty --tags 2>/dev/null); then
  [ "$claimed" = "$now" ] || fail "the binary claims revision $claimed, its tree is at $now (rebuild, or the revision is stale)"
  echo "ok: bench --version claims $claimed, the tree's revision"
else
  [ "$claimed" = unknown ] || fail "not a git checkout, yet the binary claims $claimed"
  echo "ok: not a git checkout: revision 'unknown'"
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
repo=$tmp/repo out=$tmp/build_revision.h
g() { git -C "$repo" -c user.name=t -c user.email=t@t -c commit.gpgsign=false "$@"; }
gen() { cmake -DSOURCE_DIR="$repo" -DOUT="$out" -P "$script"; }
revision() { sed -n 's/^#define BENCH_GIT_REVISION "\(.*\)"$/\1/p' "$out"; }
mkdir -p "$repo"
gen
[ "$(revision)" = unknown ] || fail "outside a git checkout the revision is $(revision), not 'unknown'"
g init -q
echo a > "$repo/f"
g add f
g commit -qm one
gen
first=$(g rev-parse --short HEAD)
[ "$(revision)" = "$first" ] || fail "after the first commit: $(revision), expected $first"
touch -d 2000-01-01 "$out"
gen
[ "$(stat -c %Y "$out")" = "$(date -d 2000-01-01 +%s)" ] || fail "nothing changed, yet the header was rewritten (its includers would recompile)"
echo b > "$repo/f"
gen
[ "$(revision)" = "$first-dirty" ] || fail "after an edit: $(revision), expected $first-dirty"
g commit -qam two
gen
second=$(g rev-parse --short HEAD)
[ "$second" != "$first" ] && [ "$(revision)" = "$second" ] || fail "after the second commit: $(revision), expected $second"
echo "ok: the header follows commits and edits ($first, $first-dirty, $second) and is left alone when nothing changed"
