# stormer_tactics: the 2v1 / 2v2 attack (METHODS.md §3-§7): the task and its defender policy,
# the moves executed by the learned skills, observations and Q-net features, greedy, PPQ and
# learned policies, paired evaluation and the trainers.
file(GLOB STORMER_TACTICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_tactics STATIC ${STORMER_TACTICS_SOURCES})
target_include_directories(stormer_tactics PUBLIC ${STORMER_ROOT})
target_link_libraries(
  stormer_tactics PUBLIC stormer_skill_kick stormer_skill_intercept stormer_skill_go_to_position
                         stormer_skill_dribble stormer_skill_hold_ball)
