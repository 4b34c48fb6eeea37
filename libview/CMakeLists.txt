# libview: the replay viewer's pages (replay.h): a parsed .rcg log as a self-contained HTML page,
# and a run's index page. The templates are checked-in files embedded at build time.
set(templates ${CMAKE_CURRENT_SOURCE_DIR}/replay_template.html
              ${CMAKE_CURRENT_SOURCE_DIR}/index_template.html)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/templates.cc)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} "-DIN=${templates}" "-DNAME=kReplayTemplate;kIndexTemplate"
          -DOUT=${generated} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${templates} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the replay page templates"
  VERBATIM)
file(GLOB STORMER_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_view STATIC ${STORMER_VIEW_SOURCES} ${generated})
target_include_directories(stormer_view PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_view PUBLIC stormer_sim stormer_io nlohmann_json::nlohmann_json)
