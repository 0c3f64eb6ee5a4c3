add_executable(prism-info main.cpp)
