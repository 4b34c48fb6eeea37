# libio: safe file access shared by libsim and librl (standard library and POSIX only): inputs
# read with a type check and a size cap, outputs written atomically (temporary file, fsync,
# rename) and claimed by a run with a lock, temporary and lock files removed at a fatal signal.
file(GLOB STORMER_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stormer_io STATIC ${STORMER_IO_SOURCES})
target_include_directories(stormer_io PUBLIC ${STORMER_ROOT})
