# stormer_skill_intercept: the intercept-ball move (METHODS.md §1.3) as an MDP over libsim, the
# analytic baseline and the learned runtime skill.
file(GLOB STORMER_INTERCEPT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_skill_intercept STATIC ${STORMER_INTERCEPT_SOURCES})
target_include_directories(stormer_skill_intercept PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_skill_intercept PUBLIC stormer_skill_common)
