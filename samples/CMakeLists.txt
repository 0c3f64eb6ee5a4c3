add_subdirectory(common)
add_subdirectory(prism-smoke)
add_subdirectory(prism-bake)
add_subdirectory(prism-render)
