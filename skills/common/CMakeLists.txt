# stormer_skill_common: what every move shares (soccer-generic): the move-MDP contract, the
# lookahead policy, evaluation on held-out starts, frames, noise quadrature.
file(GLOB STORMER_SKILL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_skill_common STATIC ${STORMER_SKILL_COMMON_SOURCES})
target_include_directories(stormer_skill_common PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_skill_common PUBLIC stormer_sim stormer_rl stormer_report)
# The version recorded in trained nets' metadata (skill_train.h, instantiated in every move).
target_compile_definitions(stormer_skill_common PUBLIC STORMER_VERSION="${PROJECT_VERSION}")
