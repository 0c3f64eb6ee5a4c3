# The layers' include roots (engine/CMakeLists.txt) let a layer see itself and the layers
# below it only, and Prism::prism the public headers only. Each test builds probe.cpp against one layer: the header of a layer
# above must not be found; the layer's own header must compile (so a failure is the
# layering, not a broken probe).

# prism_layering_probe(<target> <header> FOUND|HIDDEN): a layer, or Prism::prism (what
# hosts and the samples link: public headers only).
function(prism_layering_probe target header expectation)
  string(MAKE_C_IDENTIFIER "${target}_${header}" id)
  add_library(prism_layering_${id} OBJECT EXCLUDE_FROM_ALL probe.cpp)
  target_compile_definitions(prism_layering_${id} PRIVATE PRISM_PROBE_HEADER="${header}")
  target_link_libraries(prism_layering_${id} PRIVATE ${target})
  set(test "layering.${target}.${expectation}.${header}")
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target prism_layering_${id})
  # One build of the tree at a time: these run ninja on the build folder.
  set_tests_properties(${test} PROPERTIES LABELS unit RESOURCE_LOCK prism_build_tree)
  if(expectation STREQUAL "HIDDEN")
    string(REPLACE "." "\\." pattern "${header}: No such file or directory")
    set_tests_properties(${test} PROPERTIES PASS_REGULAR_EXPRESSION "${pattern}")
  endif()
endfunction()

prism_layering_probe(prism_core vk/commands.hpp FOUND)
prism_layering_probe(prism_core graph/graph_state.hpp HIDDEN)
prism_layering_probe(prism_core prism/graph/frame_graph.hpp HIDDEN)
prism_layering_probe(prism_graph graph/graph_state.hpp FOUND)
prism_layering_probe(prism_graph prism/passes/forward.hpp HIDDEN)
prism_layering_probe(prism_passes prism/passes/forward.hpp FOUND)
prism_layering_probe(prism_passes passes/specular_prefilter.hpp FOUND)
prism_layering_probe(prism_passes prism/ibl/probe_passes.hpp FOUND)
prism_layering_probe(prism_passes prism/scene/gpu_scene.hpp HIDDEN)
prism_layering_probe(prism_scene prism/scene/gpu_scene.hpp FOUND)
prism_layering_probe(prism_scene prism/render/offline_frame.hpp HIDDEN)
prism_layering_probe(prism_render prism/render/offline_frame.hpp FOUND)
prism_layering_probe(Prism::prism prism/render/offline_frame.hpp FOUND)
prism_layering_probe(Prism::prism vk/context_state.hpp HIDDEN)
prism_layering_probe(Prism::prism scene/tangents.hpp HIDDEN)
