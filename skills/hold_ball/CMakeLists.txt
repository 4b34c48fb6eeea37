# stormer_skill_hold_ball: the hold-ball move (METHODS.md §1.7) against the fixed chasing
# opponent, the two-step analytic baseline and the learned skill. Reuses the kick's command grid.
file(GLOB STORMER_HOLD_BALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_skill_hold_ball STATIC ${STORMER_HOLD_BALL_SOURCES})
target_include_directories(stormer_skill_hold_ball PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_skill_hold_ball PUBLIC stormer_skill_common stormer_skill_kick)
