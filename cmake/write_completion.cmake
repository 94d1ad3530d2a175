# Writes the bash completion file from `formbench completion bash` (cmake/Completion.cmake runs it
# at build time); the file appears only whole.
# Usage: cmake -DFORMBENCH=BIN -DOUTPUT=FILE -P write_completion.cmake
foreach(var FORMBENCH OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "write_completion.cmake: -D${var}=... is required")
  endif()
endforeach()
get_filename_component(folder "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${folder}")
execute_process(COMMAND ${FORMBENCH} completion bash OUTPUT_FILE "${OUTPUT}.tmp" ERROR_VARIABLE err
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE "${OUTPUT}.tmp")
  message(FATAL_ERROR "formbench completion bash exited ${rc}: ${err}")
endif()
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
