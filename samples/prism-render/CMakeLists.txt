add_executable(prism-render main.cpp)
target_link_libraries(prism-render PRIVATE Prism::prism prism_sample_common glm::glm)
prism_set_warnings(prism-render)
