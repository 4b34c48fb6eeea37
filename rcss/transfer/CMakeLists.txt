# rcss/transfer: the moves and the attack played on the real rcssserver through the
# client (rcss/), with the same starts, policies and end rules as in libsim.
file(GLOB STORMER_TRANSFER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_transfer STATIC ${STORMER_TRANSFER_SOURCES})
target_include_directories(stormer_transfer PUBLIC ${STORMER_ROOT})
target_link_libraries(stormer_transfer PUBLIC stormer_rcss stormer_skills stormer_tactics)
