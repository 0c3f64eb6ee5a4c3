add_subdirectory(prism-info)
