# The layers' include roots (engine/CMakeLists.txt) let a layer see itself and the layers
# below it only. Each test builds probe.cpp against one layer: the header of a layer
# above must not be found; the layer's own header must compile (so a failure is the
# layering, not a broken probe).

# prism_layering_probe(<layer> <header> FOUND|HIDDEN)
function(prism_layering_probe layer header expectation)
  string(MAKE_C_IDENTIFIER "${layer}_${header}" id)
  add_library(prism_layering_${id} OBJECT EXCLUDE_FROM_ALL probe.cpp)
  target_compile_definitions(prism_layering_${id} PRIVATE PRISM_PROBE_HEADER="${header}")
  target_link_libraries(prism_layering_${id} PRIVATE prism_${layer})
  set(test "layering.${layer}.${expectation}.${header}")
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target prism_layering_${id})
  # One build of the tree at a time: these run ninja on the build folder.
  set_tests_properties(${test} PROPERTIES LABELS unit RESOURCE_LOCK prism_build_tree)
  if(expectation STREQUAL "HIDDEN")
    string(REPLACE "." "\\." pattern "${header}: No such file or directory")
    set_tests_properties(${test} PROPERTIES PASS_REGULAR_EXPRESSION "${pattern}")
  endif()
endfunction()

prism_layering_probe(core vk/commands.hpp FOUND)
prism_layering_probe(core graph/graph_state.hpp HIDDEN)
prism_layering_probe(core prism/graph/frame_graph.hpp HIDDEN)
prism_layering_probe(graph graph/graph_state.hpp FOUND)
prism_layering_probe(graph passes/forward.hpp HIDDEN)
prism_layering_probe(passes passes/forward.hpp FOUND)
prism_layering_probe(passes ibl/probe_passes.hpp FOUND)
prism_layering_probe(passes scene/gpu_scene.hpp HIDDEN)
prism_layering_probe(scene scene/gpu_scene.hpp FOUND)
prism_layering_probe(scene render/offline_frame.hpp HIDDEN)
prism_layering_probe(render render/offline_frame.hpp FOUND)
