# stormer_skill_stop_ball: the stop-ball move (METHODS.md §1.6) as an MDP over libsim, the
# hand-coded one-kick-stop baseline and the learned skill. Reuses the kick's command grid.
file(GLOB STORMER_STOP_BALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_skill_stop_ball STATIC ${STORMER_STOP_BALL_SOURCES})
target_include_directories(stormer_skill_stop_ball PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_skill_stop_ball PUBLIC stormer_skill_common stormer_skill_kick)
