# Version and git commit, compiled into shellfrag_core as version_info.cpp.
# The commit is read at build time (not only at configure time), so a rebuild after a new
# commit reports the new commit. The file is rewritten only when its content changes.
set(SHELLFRAG_VERSION_CPP "${CMAKE_BINARY_DIR}/generated/version_info.cpp")
add_custom_target(shellfrag_version_info
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${SHELLFRAG_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version_info.cmake
  BYPRODUCTS ${SHELLFRAG_VERSION_CPP}
  COMMENT "Reading the git commit"
  VERBATIM)
