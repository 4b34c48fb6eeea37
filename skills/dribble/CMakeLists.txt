# stormer_skill_dribble: the dribble move (METHODS.md §1.5) as an MDP over libsim, the
# kick-ahead-and-follow baseline and the learned skill.
file(GLOB STORMER_DRIBBLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_skill_dribble STATIC ${STORMER_DRIBBLE_SOURCES})
target_include_directories(stormer_skill_dribble PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_skill_dribble PUBLIC stormer_skill_common)
