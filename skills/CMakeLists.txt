# skills: one folder per move, each its own library target.
add_subdirectory(kick)
