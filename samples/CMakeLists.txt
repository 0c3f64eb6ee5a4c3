add_subdirectory(prism-smoke)
add_subdirectory(prism-bake)
