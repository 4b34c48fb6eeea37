# rcss: the client of the real rcssserver 19 (player and trainer protocols over loopback UDP);
# libsim only. The server itself is never required: scripts/rcssserver.sh builds it.
file(GLOB STORMER_RCSS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_rcss STATIC ${STORMER_RCSS_SOURCES})
target_include_directories(stormer_rcss PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_rcss PUBLIC stormer_sim)
# FindServer looks for the binary scripts/rcssserver.sh builds (<source>/build/rcssserver/), for
# every build folder (the sanitizer build too).
target_compile_definitions(stormer_rcss PRIVATE STORMER_SOURCE_ROOT="${STORMER_ROOT}")
