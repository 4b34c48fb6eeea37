# stormer_trace: rcssserver trace files (shared/traces format) and conformance checking.
file(GLOB STORMER_TRACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_trace STATIC ${STORMER_TRACE_SOURCES})
target_include_directories(stormer_trace PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_trace PUBLIC stormer_sim nlohmann_json::nlohmann_json)
