add_executable(prism-bake main.cpp bake.cpp)
target_link_libraries(prism-bake PRIVATE prism_internal prism_sample_common glm::glm)
prism_set_warnings(prism-bake)
