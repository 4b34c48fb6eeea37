# stormer_tactics: the attack, N attackers against M defenders (METHODS.md §3-§7): the task table,
# its start sampler and defender policy, the environment, the move table run by the learned
# skills, observations and Q-net features, greedy, PPQ and learned policies, the learner table,
# paired evaluation, the trainers and the benchmark rows.
file(GLOB STORMER_TACTICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_tactics STATIC ${STORMER_TACTICS_SOURCES})
target_include_directories(stormer_tactics PUBLIC ${STORMER_ROOT})
target_link_libraries(
  stormer_tactics PUBLIC stormer_skill_kick stormer_skill_intercept stormer_skill_go_to_position
                         stormer_skill_dribble stormer_skill_hold_ball stormer_view)
