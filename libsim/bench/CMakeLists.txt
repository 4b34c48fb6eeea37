# stormer_sim_bench: simulator throughput measurements (used by the benchmark app).
file(GLOB STORMER_SIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_sim_bench STATIC ${STORMER_SIM_BENCH_SOURCES})
target_include_directories(stormer_sim_bench PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_sim_bench PUBLIC stormer_sim stormer_report OpenMP::OpenMP_CXX)
