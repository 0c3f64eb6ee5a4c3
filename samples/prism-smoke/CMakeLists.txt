add_executable(prism-smoke main.cpp)
target_link_libraries(prism-smoke PRIVATE Prism::prism)
prism_set_warnings(prism-smoke)
