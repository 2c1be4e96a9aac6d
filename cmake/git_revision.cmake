# The harness revision of the build, run at every build (not only at configure time: a revision
# read when CMake configured would be recorded by every later build, whatever its sources).
#   cmake -DSOURCE_DIR=<tree> -DOUT=<header> -P cmake/git_revision.cmake
# Writes OUT only when the revision changed, so that a build without a new commit or edit
# recompiles nothing.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE revision
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT revision)
  set(revision "unknown")  # not a git checkout (a source archive), or no git
endif()
set(text "#pragma once\n// Generated at every build by cmake/git_revision.cmake.\n#define BENCH_GIT_REVISION \"${revision}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} before)
endif()
if(NOT "${before}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
