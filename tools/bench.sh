#!/usr/bin/env bash
# Prism's benchmarks, from an optimised build (the bench preset: -O3, warnings as errors).
#
#   tools/bench.sh            run every bench and rewrite its section of BENCHMARKS.md
#   tools/bench.sh forward    only the named sections (forward bake probes graph specular soak)
#   tools/bench.sh --short    CI's report: the forward and bake benches small, printed only
#
# Each section of BENCHMARKS.md sits between
#   <!-- bench:NAME commit=SHA paths=PATH,PATH -->  ...  <!-- /bench:NAME -->
# where SHA is the commit measured and PATHS what the figures depend on; the ctest
# `benchmarks.fresh` fails once a later commit changes one of those paths. So run this
# on a committed tree: it refuses a tree whose measured paths have uncommitted changes.
set -euo pipefail
cd "$(dirname "$0")/.."

short=0
sections=()
for argument in "$@"; do
  case "$argument" in
    --short) short=1 ;;
    forward | bake | probes | graph | specular | soak) sections+=("$argument") ;;
    *) echo "bench.sh: unknown argument '$argument' (sections: forward bake probes graph specular soak; --short)" >&2
       exit 2 ;;
  esac
done
((${#sections[@]})) || sections=(forward bake probes graph specular soak)

# What each section's figures depend on: a change to any of these makes it stale.
declare -A measures=(
  [forward]="shaders,engine/src/passes,engine/src/ibl,engine/src/graph,engine/src/render,tests/bench/forward_bench.cpp,tests/bench/one_fetch_reference.cpp"
  [bake]="shaders,engine/src/passes,engine/src/ibl,engine/src/graph,engine/src/render,engine/src/image,samples/prism-bake"
  [probes]="shaders,engine/src/passes,engine/src/ibl,engine/src/graph,tests/bench/probe_bench.cpp"
  [graph]="engine/src/graph,tests/bench/graph_compile_bench.cpp"
  [specular]="shaders,engine/src/passes,engine/src/ibl,tests/bench/specular_bench.cpp"
  [soak]="shaders,engine/src/passes,engine/src/graph,engine/src/render,tests/bench/soak_bench.cpp"
)

export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
export VK_ICD_FILENAMES="${VK_ICD_FILENAMES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}"
export LP_NATIVE_VECTOR_WIDTH="${LP_NATIVE_VECTOR_WIDTH:-256}" MESA_SHADER_CACHE_DISABLE=true

cmake --workflow --preset bench >/dev/null
bin=build/bench
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
photos=/usr/share/blender/datafiles/studiolights/world

now() { date +%s.%N; }
# The middle value (of an even count the upper middle one, as the benches' own medians).
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int(NR / 2) + 1] }'; }

# Wall seconds of one command, its output discarded.
wall() {
  local start end
  start=$(now)
  "$@" >/dev/null 2>&1 || { echo "bench.sh: failed: $*" >&2; return 1; }
  end=$(now)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}

forward() {  # $1 size, $2 runs
  echo "\`prism_forward_bench $1 $2\`"
  echo
  "$bin/tests/bench/prism_forward_bench" "$1" "$2"
}

# prism-bake --size 256 against Filament's cmgen on photographs, process start to exit,
# alternating in one session; $1 runs, then the photographs. prism-bake runs as a user's
# second bake does (Mesa's shader cache warm from an untimed first run), and cold (the
# cache off: every pipeline compiled in the process) beside it.
bake() {
  local runs=$1
  shift
  command -v cmgen >/dev/null || { echo "bench.sh: cmgen not found (libfilament-tools)"; return 1; }
  local warm=(env -u MESA_SHADER_CACHE_DISABLE "$bin/samples/prism-bake/prism-bake")
  local cold=(env MESA_SHADER_CACHE_DISABLE=true "$bin/samples/prism-bake/prism-bake")
  echo "Process start to exit, alternating, $runs runs each; cmgen reads a zip-compressed float copy"
  echo "(\`oiiotool in.exr -d float --compression zip\`). Warm: Mesa's shader cache filled by an untimed"
  echo "first bake (a user's second bake); cold: the cache off."
  echo
  echo "| photograph | run | prism-bake s | --samples 64 s | cold prism-bake s | cmgen s | bake / cmgen | --samples 64 / cmgen | cold / cmgen |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  local photo name run prism fast coldWall filament ratios fastRatios coldRatios
  for photo in "$@"; do
    name=$(basename "$photo" .exr)
    oiiotool "$photo" -d float --compression zip -o "$work/$name.exr"
    "${warm[@]}" --env "$photo" --size 256 --out "$work/warmup" >/dev/null 2>&1
    "${warm[@]}" --env "$photo" --size 256 --samples 64 --out "$work/warmup" >/dev/null 2>&1
    ratios=() fastRatios=() coldRatios=()
    for ((run = 1; run <= runs; ++run)); do
      rm -rf "$work/cmgen" && mkdir -p "$work/cmgen"
      prism=$(wall "${warm[@]}" --env "$photo" --size 256 --out "$work/prism")
      fast=$(wall "${warm[@]}" --env "$photo" --size 256 --samples 64 --out "$work/fast")
      coldWall=$(wall "${cold[@]}" --env "$photo" --size 256 --out "$work/cold")
      filament=$(wall cmgen --size=256 -f exr --ibl-ld="$work/cmgen" "$work/$name.exr")
      ratios+=("$(awk -v a="$prism" -v b="$filament" 'BEGIN { printf "%.2f", a / b }')")
      fastRatios+=("$(awk -v a="$fast" -v b="$filament" 'BEGIN { printf "%.2f", a / b }')")
      coldRatios+=("$(awk -v a="$coldWall" -v b="$filament" 'BEGIN { printf "%.2f", a / b }')")
      echo "| $name | $run | $prism | $fast | $coldWall | $filament | ${ratios[-1]} | ${fastRatios[-1]} | ${coldRatios[-1]} |"
    done
    echo "| $name | **median** | | | | | **$(printf '%s\n' "${ratios[@]}" | median)** | **$(printf '%s\n' "${fastRatios[@]}" | median)** | **$(printf '%s\n' "${coldRatios[@]}" | median)** |"
  done
}

probes() { "$bin/tests/bench/prism_probe_bench" 12; }
graph() { "$bin/tests/bench/prism_graph_bench" --benchmark_min_time=0.2 2>&1 | grep -v '^\*\*\*'; }
specular() { "$bin/tests/bench/prism_specular_bench" --photos 128; }
soak() { "$bin/tests/bench/prism_soak_bench" 1000; }

if ((short)); then
  echo "== forward (short: 640x360, 2 runs) =="
  forward 640x360 2 | grep -E '^summary:|^\| (run|[0-9]|\*\*median)'
  echo "== bake (short: courtyard, 1 run) =="
  bake 1 "$photos/courtyard.exr"
  exit 0
fi

head=$(git rev-parse HEAD)
for section in "${sections[@]}"; do
  IFS=, read -r -a paths <<<"${measures[$section]}"
  if [[ -n "$(git status --porcelain -- "${paths[@]}")" ]]; then
    echo "bench.sh: $section: uncommitted changes in ${measures[$section]}; commit them first" >&2
    exit 1
  fi
done

machine="$(nproc) cores, $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo), $(date -u +%F)"
for section in "${sections[@]}"; do
  echo "bench.sh: $section ..." >&2
  case "$section" in
    forward) body=$(forward 1280x720 3) ;;
    bake) body=$(bake 3 "$photos/city.exr" "$photos/courtyard.exr") ;;
    *) body=$("$section") ;;
  esac
  block="<!-- bench:$section commit=$head paths=${measures[$section]} -->
Measured at \`${head:0:7}\` on $machine.

$body
<!-- /bench:$section -->"
  BLOCK="$block" SECTION="$section" perl -0pi -e '
    my $b = $ENV{BLOCK}; my $s = quotemeta($ENV{SECTION});
    s/<!-- bench:$s .*?<!-- \/bench:$s -->/$b/s or die "BENCHMARKS.md has no bench:$ENV{SECTION} section\n";
  ' BENCHMARKS.md
done
# The targets table, from the forward and bake sections as they now stand in BENCHMARKS.md.
targets() {
  perl -0ne '
    my ($forward) = /<!-- bench:forward .*?^summary: (.*?)$/ms or die "no forward summary\n";
    my %f = map { split /=/ } split / /, $forward;
    my @bake = /^\| (\w+) \| \*\*median\*\* \| \| \| \| \| \*\*([0-9.]+)\*\* \| \*\*([0-9.]+)\*\* \| \*\*([0-9.]+)\*\* \|$/mg;
    print "| target | measured (median of 3 runs) | met |\n| --- | --- | --- |\n";
    my $row = sub { printf "| %s | %.2f%s | %s |\n", $_[0], $_[1], $_[3], $_[1] <= $_[2] ? "yes" : "no" };
    $row->("showcase forward <= 2.5x the one-fetch reference", $f{showcase}, 2.5, "x");
    $row->("bottom row opaque <= 2.0x the reference", $f{opaque}, 2.0, "x");
    $row->("glass <= 1.25x the opaque bottom row", $f{glass}, 1.25, "x");
    $row->("room, four local probes <= 1.3x the room without", $f{room_ratio}, 1.3, "x");
    $row->("room, four local probes <= 10x the reference", $f{room_local}, 10.0, "x");
    while (my ($photo, $bake, $fast, $cold) = splice @bake, 0, 4) {
      $row->("prism-bake --size 256 ($photo) <= 0.45x cmgen (cold: ${cold}x)", $bake, 0.45, "x");
      $row->("prism-bake --size 256 --samples 64 ($photo) <= 0.35x cmgen", $fast, 0.35, "x");
    }
  ' BENCHMARKS.md
}
if [[ " ${sections[*]} " == *" forward "* || " ${sections[*]} " == *" bake "* ]]; then
  body=$(targets)
  block="<!-- bench:targets commit=$head paths=${measures[forward]},${measures[bake]} -->
Measured at \`${head:0:7}\` on $machine. The whole showcase graph against 0b1d5a6's: see the bisection.

$body
<!-- /bench:targets -->"
  BLOCK="$block" perl -0pi -e 's/<!-- bench:targets .*?<!-- \/bench:targets -->/$ENV{BLOCK}/s or die "no bench:targets\n"' BENCHMARKS.md
fi
echo "bench.sh: BENCHMARKS.md updated (${sections[*]}) at ${head:0:7}" >&2
