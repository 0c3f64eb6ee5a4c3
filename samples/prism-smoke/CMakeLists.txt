add_executable(prism-smoke main.cpp)
target_link_libraries(prism-smoke PRIVATE prism_internal)
prism_set_warnings(prism-smoke)
