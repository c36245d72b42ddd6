# Run at build time (cmake -P): writes OUT, a source file defining protean's commit, and
# rewrites it only when the commit changed (so an unchanged tree rebuilds nothing).
# -DSOURCE_DIR=... -DOUT=...
set(commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                  OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
  if(NOT failed AND described)
    set(commit "${described}")
  endif()
endif()
set(text "// Written by cmake/build_commit.cmake at build time.\n#include \"tools/protean/build_commit.hpp\"\n\nconst char* protean::tools::build_commit() { return \"${commit}\"; }\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
