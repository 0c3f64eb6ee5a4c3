# What the sample tools share: command-line parsing, signals turned into errors, scenes by name.
add_library(prism_sample_common STATIC cli_args.cpp guarded_main.cpp interrupts.cpp scene_choice.cpp)
target_include_directories(prism_sample_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prism_sample_common PUBLIC Prism::prism glm::glm)
prism_set_warnings(prism_sample_common)
