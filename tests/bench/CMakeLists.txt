# Benchmarks are programs, never timed tests: run them by hand (see BENCHMARKS.md).
add_executable(prism_graph_bench graph_compile_bench.cpp)
target_link_libraries(prism_graph_bench PRIVATE prism_test_support benchmark::benchmark)
prism_set_warnings(prism_graph_bench)

add_executable(prism_specular_bench specular_bench.cpp)
target_link_libraries(prism_specular_bench PRIVATE prism_test_support)
prism_set_warnings(prism_specular_bench)

add_executable(prism_forward_bench forward_bench.cpp one_fetch_reference.cpp)
target_link_libraries(prism_forward_bench PRIVATE prism_test_support)
prism_set_warnings(prism_forward_bench)

add_executable(prism_soak_bench soak_bench.cpp)
target_link_libraries(prism_soak_bench PRIVATE prism_test_support)
prism_set_warnings(prism_soak_bench)

add_executable(prism_probe_bench probe_bench.cpp)
target_link_libraries(prism_probe_bench PRIVATE prism_test_support)
prism_set_warnings(prism_probe_bench)
