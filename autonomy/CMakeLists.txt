add_subdirectory(msgs)
