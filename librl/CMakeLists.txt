# librl: soccer-agnostic reinforcement learning (MDP interface, feedforward nets on Eigen, Rprop /
# backprop / Adam, RTDP with one-step lookahead, model-based fitted value iteration, versioned net
# files and trainer checkpoints, evaluation statistics). See ../../shared/METHODS.md sections 2, 5, 7.
file(GLOB STORMER_RL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_rl STATIC ${STORMER_RL_SOURCES})
target_include_directories(stormer_rl PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_rl PUBLIC stormer_io Eigen3::Eigen OpenMP::OpenMP_CXX)
# Eigen must not start threads of its own: all parallelism is ours (OpenMP) and deterministic.
target_compile_definitions(stormer_rl PUBLIC EIGEN_DONT_PARALLELIZE)
