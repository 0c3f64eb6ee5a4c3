add_executable(prism-bake main.cpp bake_folder.cpp)
target_link_libraries(prism-bake PRIVATE Prism::prism prism_sample_common glm::glm)
prism_set_warnings(prism-bake)
