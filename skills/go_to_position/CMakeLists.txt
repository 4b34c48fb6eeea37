# stormer_skill_go_to_position: the go-to-position move (METHODS.md §1.4) as an MDP over libsim,
# the hand-coded baseline and the learned runtime skill.
file(GLOB STORMER_GO_TO_POSITION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_skill_go_to_position STATIC ${STORMER_GO_TO_POSITION_SOURCES})
target_include_directories(stormer_skill_go_to_position PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_skill_go_to_position PUBLIC stormer_skill_common)
