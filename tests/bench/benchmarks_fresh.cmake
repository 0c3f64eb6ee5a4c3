# ctest benchmarks.fresh: every section of BENCHMARKS.md that tools/bench.sh wrote names
# the commit it measured and the paths its figures depend on; the test fails when a later
# commit changed one of those paths (the figures no longer describe the code).
#   cmake -DSOURCE_DIR=<repo> [-DSELF_TEST=ON] -P benchmarks_fresh.cmake
# SELF_TEST: checks instead that a section measured at the repository's first commit, of
# paths changed since, is reported stale (the check can fail).
find_package(Git QUIET)
if(NOT GIT_FOUND OR NOT EXISTS "${SOURCE_DIR}/.git")
  message("benchmarks.fresh: skipped: not a git checkout")
  return()
endif()
execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --is-shallow-repository
                OUTPUT_VARIABLE shallow OUTPUT_STRIP_TRAILING_WHITESPACE)
if(shallow STREQUAL "true")
  message("benchmarks.fresh: skipped: a shallow clone lacks the history to compare with")
  return()
endif()

# The first commit in commit..HEAD that touched `paths`, or "" (result in `out`).
function(newer_change commit paths out)
  string(REPLACE "," ";" path_list "${paths}")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-list --reverse "${commit}..HEAD" -- ${path_list}
                  OUTPUT_VARIABLE changes ERROR_VARIABLE problem RESULT_VARIABLE failed
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(failed)
    message(FATAL_ERROR "benchmarks.fresh: commit ${commit} is not in this history: ${problem}")
  endif()
  string(REGEX MATCH "^[0-9a-f]+" first "${changes}")
  set(${out} "${first}" PARENT_SCOPE)
endfunction()

if(SELF_TEST)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-list --max-parents=0 HEAD
                  OUTPUT_VARIABLE root OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REGEX MATCH "^[0-9a-f]+" root "${root}")
  newer_change("${root}" "shaders,engine" change)
  if(change STREQUAL "")
    message(FATAL_ERROR "benchmarks.fresh self-test: a section measured at the first commit was not seen stale")
  endif()
  message("benchmarks.fresh self-test: a section measured at ${root} is stale (${change} changed it)")
  return()
endif()

file(READ "${SOURCE_DIR}/BENCHMARKS.md" text)
string(REGEX MATCHALL "<!-- bench:[a-z]+ commit=[0-9a-f]+ paths=[^ ]+ -->" markers "${text}")
list(LENGTH markers count)
if(count EQUAL 0)
  message(FATAL_ERROR "benchmarks.fresh: BENCHMARKS.md has no section written by tools/bench.sh")
endif()
set(stale "")
foreach(marker IN LISTS markers)
  string(REGEX MATCH "bench:([a-z]+) commit=([0-9a-f]+) paths=([^ ]+)" _ "${marker}")
  set(section "${CMAKE_MATCH_1}")
  set(commit "${CMAKE_MATCH_2}")
  set(paths "${CMAKE_MATCH_3}")
  newer_change("${commit}" "${paths}" change)
  if(NOT change STREQUAL "")
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" log -1 --format=%h\ %s "${change}"
                    OUTPUT_VARIABLE subject OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(APPEND stale "\n  ${section}: measured at ${commit}, but ${subject} changed what it measures "
                        "(${paths}): rerun tools/bench.sh ${section}")
  endif()
endforeach()
if(NOT stale STREQUAL "")
  message(FATAL_ERROR "benchmarks.fresh: stale BENCHMARKS.md sections:${stale}")
endif()
message("benchmarks.fresh: ${count} sections, each measured at or after the last change to what it measures")
