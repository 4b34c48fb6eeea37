# skills: one folder per move, each its own library target, on the shared skills/common layer.
add_subdirectory(common)
add_subdirectory(kick)
add_subdirectory(stop_ball)
add_subdirectory(hold_ball)
add_subdirectory(dribble)
