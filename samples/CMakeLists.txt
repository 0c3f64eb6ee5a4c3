add_subdirectory(prism-smoke)
