# libsim: the simulator. Standard library only (and libio for its files).
file(GLOB STORMER_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_sim STATIC ${STORMER_SIM_SOURCES})
target_include_directories(stormer_sim PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_sim PUBLIC stormer_io)
target_compile_definitions(stormer_sim PRIVATE STORMER_DEFAULT_DATA_DIR="${STORMER_ROOT}/data")

# libsim/trace: reading rcssserver trace files and checking the simulator against them.
add_subdirectory(trace)

# libsim/bench: throughput measurements for the benchmark app (OpenMP).
add_subdirectory(bench)
