# The bash completion, generated at build time by the built CLI (`formbench completion bash`,
# apps/formbench/completion_script.hpp) from its own commands and registries, so the installed and
# packaged script cannot fall behind the binary. Installed as
# share/bash-completion/completions/formbench (cmake/Install.cmake) and so in the .deb.
set(FORMBENCH_COMPLETION_FILE ${PROJECT_BINARY_DIR}/completion/formbench)
add_custom_command(
  OUTPUT ${FORMBENCH_COMPLETION_FILE}
  COMMAND ${CMAKE_COMMAND} -DFORMBENCH=$<TARGET_FILE:formbench> -DOUTPUT=${FORMBENCH_COMPLETION_FILE}
          -P ${CMAKE_CURRENT_LIST_DIR}/write_completion.cmake
  DEPENDS formbench ${CMAKE_CURRENT_LIST_DIR}/write_completion.cmake
  COMMENT "Generating the bash completion (formbench completion bash)"
  VERBATIM)
add_custom_target(formbench_completion ALL DEPENDS ${FORMBENCH_COMPLETION_FILE})
