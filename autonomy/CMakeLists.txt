add_subdirectory(core)
add_subdirectory(msgs)
add_subdirectory(estimation)
add_subdirectory(mapping)
