# libreport: the result rows every benchmark reports (sim, soak, skill, train, decide, attack):
# one row type, one JSON writer (exact values), one table printer (the only rounding).
file(GLOB STORMER_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_report STATIC ${STORMER_REPORT_SOURCES})
target_include_directories(stormer_report PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_report PUBLIC nlohmann_json::nlohmann_json)
