# The consumer test (ctest: consumer.host_embed): install Prism, build samples/host-embed
# as a separate project against the installed package (find_package(Prism CONFIG)), run it
# for 100 frames with 3 in flight, and compare its last frame with prism-render's image
# of the same glTF and camera outside the host's HUD square.
#
#   cmake -DPRISM_BUILD_DIR=... -DHOST_EMBED_SOURCE=... -DWORK_DIR=... -DSCENE=...
#         -DPRISM_RENDER=... -P host_embed.cmake
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "failed (${code}): ${command}\n${out}\n${err}")
  endif()
  message("${err}")
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} --install "${PRISM_BUILD_DIR}" --prefix "${prefix}")
# Nothing of Prism's build or source tree is visible to the consumer: only the prefix.
run(${CMAKE_COMMAND} -S "${HOST_EMBED_SOURCE}" -B "${WORK_DIR}/build" -G Ninja
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")

# Same scene, camera, probe, cube and size for both; exit 0 means 0 validation messages and
# nothing created by Prism after the third frame.
set(size 320x180)
set(probe 0,0.5,0)
set(cube 32)
run("${WORK_DIR}/build/host-embed" "${SCENE}" --out "${WORK_DIR}/host.png" --frames 100 --size ${size}
    --probe ${probe} --cube-size ${cube})
run("${PRISM_RENDER}" --scene "${SCENE}" --probe-from-scene ${probe} --cube-size ${cube} --size ${size}
    --out "${WORK_DIR}/render.png")

# The HUD square (host-embed's kHudOffset, kHudSize) painted out of both, then the
# golden-test thresholds (OpenImageIO's testsuite: fail 0.004 on at most 0.02%, hardfail 0.012).
find_program(OIIOTOOL oiiotool REQUIRED)
find_program(IDIFF idiff REQUIRED)
foreach(image host render)
  run(${OIIOTOOL} "${WORK_DIR}/${image}.png" --fill:color=0,0,0,1 24x24+4+4 -o "${WORK_DIR}/${image}_masked.png")
endforeach()
execute_process(COMMAND ${IDIFF} -fail 0.004 -failpercent 0.02 -hardfail 0.012 "${WORK_DIR}/host_masked.png"
                        "${WORK_DIR}/render_masked.png" RESULT_VARIABLE code OUTPUT_VARIABLE out)
message("${out}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "host-embed's frame differs from prism-render's outside the HUD: ${WORK_DIR}/host.png vs "
                      "${WORK_DIR}/render.png")
endif()
