# skills: one folder per move, each its own library target, on the shared skills/common layer;
# stormer_skills is the table of all of them that the apps dispatch on.
add_subdirectory(common)
add_subdirectory(kick)
add_subdirectory(intercept)
add_subdirectory(go_to_position)
add_subdirectory(stop_ball)
add_subdirectory(hold_ball)
add_subdirectory(dribble)
add_library(stormer_skills STATIC ${CMAKE_CURRENT_SOURCE_DIR}/skill_table.cc)
target_include_directories(stormer_skills PUBLIC ${STORMER_ROOT})
target_link_libraries(
  stormer_skills PUBLIC stormer_skill_kick stormer_skill_intercept stormer_skill_go_to_position
                        stormer_skill_stop_ball stormer_skill_hold_ball stormer_skill_dribble)
