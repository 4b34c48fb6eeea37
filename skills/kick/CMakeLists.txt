# stormer_skill_kick: the kick move (METHODS.md §1.2) as an MDP over libsim, the learned skill,
# the hand-coded baseline, training and evaluation.
file(GLOB STORMER_KICK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_skill_kick STATIC ${STORMER_KICK_SOURCES})
target_include_directories(stormer_skill_kick PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_skill_kick PUBLIC stormer_skill_common)
