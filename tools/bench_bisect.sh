#!/usr/bin/env bash
# Where the forward pass's time went: builds prism_forward_bench at each commit of the
# bisection (release, -O3, in a scratch worktree each) and runs them side by side with
# HEAD's in one session, writing BENCHMARKS.md's bench:bisect section.
#
#   tools/bench_bisect.sh [COMMIT ...]    default: the commits of issue 28's first look
#
# The commits' own benches are used (their reference was the skybox over an empty scene,
# which they print, so the skybox column is the same pass measured at each commit); HEAD's
# bench adds the fixed one-fetch reference (tools/bench.sh's forward section).
set -euo pipefail
cd "$(dirname "$0")/.."
commits=("$@")
((${#commits[@]})) || commits=(0b1d5a6 83a5019 5111225 2a54819 7f89727 992c4fd)

export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
export VK_ICD_FILENAMES="${VK_ICD_FILENAMES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}"
export LP_NATIVE_VECTOR_WIDTH="${LP_NATIVE_VECTOR_WIDTH:-256}"
work=${BISECT_WORK:-build/bisect}
mkdir -p "$work"

# Builds commit $1's forward bench; prints the binary's path.
build_bench() {
  local commit=$1 tree="$work/$1"
  if [[ ! -x "$tree/build/tests/bench/prism_forward_bench" ]]; then
    [[ -d "$tree" ]] || git worktree add --detach "$tree" "$commit" >/dev/null 2>&1
    cmake -S "$tree" -B "$tree/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPRISM_BUILD_SAMPLES=OFF >/dev/null
    cmake --build "$tree/build" --target prism_forward_bench >/dev/null
  fi
  echo "$tree/build/tests/bench/prism_forward_bench"
}

cmake --workflow --preset bench >/dev/null
declare -A binaries
for commit in "${commits[@]}"; do
  echo "bench_bisect.sh: building $commit ..." >&2
  binaries[$commit]=$(build_bench "$commit")
done
binaries[HEAD]=build/bench/tests/bench/prism_forward_bench

# One line of figures from a forward bench's output (both formats).
figures() {
  awk '
    /^\| forward \|/ { split($0, f, "|"); forward = f[3] + 0 }
    /^\| \*\*all [0-9]+ passes\*\*/ { split($0, f, "|"); gsub(/\*/, "", f[3]); graph = f[3] + 0 }
    /skybox, empty scene\)/ { match($0, /\) [0-9.]+ ms/); sky = substr($0, RSTART + 2, RLENGTH - 5) + 0 }
    /with the bottom row opaque: / { match($0, /opaque: [0-9.]+/); opaque = substr($0, RSTART + 8, RLENGTH - 8) + 0 }
    /^\| showcase, the bottom row opaque \|/ { split($0, f, "|"); opaque = f[3] + 0 }
    /^\| skybox over the empty scene \|/ { split($0, f, "|"); sky = f[3] + 0 }
    /^summary:/ { for (i = 2; i <= NF; ++i) { split($i, kv, "="); if (kv[1] == "reference_ms") ref = kv[2] } }
    END { printf "%.1f %.1f %.2f %.1f %s\n", forward, opaque, sky, graph, (ref == "" ? "-" : ref) }'
}

table() {
echo "| commit | Mesa shader cache | forward ms | bottom row opaque ms | skybox (empty scene) ms | forward / skybox | one-fetch reference ms | forward / reference | whole graph ms | whole graph / 0b1d5a6's |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
declare -A baseline_graph
for commit in "${commits[@]}" HEAD; do
  for cache in on off; do
    echo "bench_bisect.sh: running $commit, shader cache $cache ..." >&2
    if [[ $cache == on ]]; then
      read -r forward opaque sky graph ref < <(env -u MESA_SHADER_CACHE_DISABLE "${binaries[$commit]}" 1280x720 3 | figures)
    else
      read -r forward opaque sky graph ref < <(MESA_SHADER_CACHE_DISABLE=true "${binaries[$commit]}" 1280x720 3 | figures)
    fi
    [[ -n "${baseline_graph[$cache]:-}" ]] || baseline_graph[$cache]=$graph
    label=$([[ $commit == HEAD ]] && echo "$(git rev-parse --short HEAD) (HEAD)" || echo "$commit")
    awk -v c="$label" -v k="$cache" -v f="$forward" -v o="$opaque" -v s="$sky" -v g="$graph" -v r="$ref" \
        -v b="${baseline_graph[$cache]}" \
      'BEGIN { printf "| %s | %s | %.1f | %.1f | %.2f | %.2f | %s | %s | %.0f | %.2f |\n", c, k, f, o, s, f / s, r,
               (r == "-" ? "-" : sprintf("%.2f", f / r)), g, g / b }'
  done
done
}

head=$(git rev-parse HEAD)
[[ -z "$(git status --porcelain -- shaders engine tests/bench)" ]] || { echo "bench_bisect.sh: commit first" >&2; exit 1; }
body=$(table)
block="<!-- bench:bisect commit=$head paths=tools/bench_bisect.sh -->
Measured at \`${head:0:7}\` on $(nproc) cores, $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo), $(date -u +%F): \`prism_forward_bench 1280x720 3\` of each commit (its own bench: before HEAD they render every scenario within each run), one after another in one session, with Mesa's shader cache on (as earlier figures were taken) and off (no compiled code reloaded from disk). Medians of 3 runs each.

$body
<!-- /bench:bisect -->"
BLOCK="$block" perl -0pi -e 's/<!-- bench:bisect .*?<!-- \/bench:bisect -->/$ENV{BLOCK}/s or die "BENCHMARKS.md has no bench:bisect section\n"' BENCHMARKS.md
echo "bench_bisect.sh: BENCHMARKS.md's bisect section updated at ${head:0:7}" >&2
