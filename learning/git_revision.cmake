# Writes ${OUT}: the git revision of ${SRC} as SKILLSEQ_GIT_REVISION, or "unknown",
# and SKILLSEQ_GIT_DIRTY 1 if tracked files have uncommitted changes.
# Run at every build; the file is rewritten only when the revision changes.
set(rev "unknown")
set(dirty 0)
find_program(GIT git)
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SRC} rev-parse HEAD
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc EQUAL 0 AND out)
    set(rev "${out}")
    execute_process(COMMAND ${GIT} -C ${SRC} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE status RESULT_VARIABLE rc2 ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(rc2 EQUAL 0 AND status)
      set(dirty 1)
    endif()
  endif()
endif()
set(text "#define SKILLSEQ_GIT_REVISION \"${rev}\"\n#define SKILLSEQ_GIT_DIRTY ${dirty}\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
