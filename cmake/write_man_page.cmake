# Writes the man page formbench.1.gz from the CLI's own help (cmake/ManPage.cmake runs it at build
# time): help2man makes the page from `formbench --help`, with apps/formbench/formbench.h2m's
# sections and a COMMANDS section holding every command's `--help` verbatim, found by walking the
# "Subcommands:" lists. Compressed with gzip -9n (no name, no time stamp), as Debian wants.
# Usage: cmake -DFORMBENCH=BIN -DHELP2MAN=BIN -DGZIP=BIN -DVERSION=X.Y.Z -DSUMMARY=TEXT
#              -DINCLUDE=formbench.h2m -DOUTPUT=formbench.1.gz -P write_man_page.cmake
foreach(var FORMBENCH HELP2MAN GZIP VERSION SUMMARY INCLUDE OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "write_man_page.cmake: -D${var}=... is required")
  endif()
endforeach()

function(formbench_help out)
  execute_process(COMMAND ${FORMBENCH} ${ARGN} --help OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " words "${ARGN}")
    message(FATAL_ERROR "formbench ${words} --help exited ${rc}: ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The names of a help page's "Subcommands:" section (whole-string regexes: help text holds ';').
function(formbench_subcommands text out)
  set(names)
  if(text MATCHES "\nSubcommands:\n(.*)$")
    string(REGEX MATCHALL "\n  [a-z][a-z0-9-]* " lines "\n${CMAKE_MATCH_1}")
    foreach(line IN LISTS lines)
      string(STRIP "${line}" name)
      list(APPEND names ${name})
    endforeach()
  endif()
  set(${out} ${names} PARENT_SCOPE)
endfunction()

# `text` as roff in no-fill mode: backslashes and hyphens escaped (a plain - may print as a
# typographic hyphen, which breaks copying an option), a leading . or ' neutralised.
function(formbench_roff_verbatim text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" text "\n${text}")
  string(REGEX REPLACE "^\n" "" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

set(commands)
formbench_help(top)
formbench_subcommands("${top}" first)
foreach(name IN LISTS first)
  list(APPEND commands "${name}")
  formbench_help(help ${name})
  formbench_subcommands("${help}" second)
  foreach(sub IN LISTS second)
    list(APPEND commands "${name} ${sub}")
  endforeach()
endforeach()
if(NOT commands)
  message(FATAL_ERROR "formbench --help lists no subcommands: the man page would have no COMMANDS")
endif()

file(READ "${INCLUDE}" sections)
set(section "[COMMANDS]\n.PP\nEach command's own help (\\fBformbench\\fR \\fICOMMAND\\fR \\fB\\-\\-help\\fR).\n")
foreach(command IN LISTS commands)
  string(REPLACE " " ";" words "${command}")
  formbench_help(help ${words})
  # The usage line names the binary by the path it was started from.
  string(REPLACE "${FORMBENCH}" "formbench" help "${help}")
  string(STRIP "${help}" help)
  formbench_roff_verbatim("${help}" help)
  string(APPEND section ".SS \"formbench ${command}\"\n.nf\n${help}\n.fi\n")
endforeach()
get_filename_component(work "${OUTPUT}" DIRECTORY)
file(WRITE "${work}/formbench.h2m" "${sections}\n${section}")

execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr "--version-string=${VERSION}"
                        "--name=${SUMMARY}" "--include=${work}/formbench.h2m" "--output=${work}/formbench.1"
                        ${FORMBENCH}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man exited ${rc}: ${err}")
endif()
execute_process(COMMAND ${GZIP} -9 -n -c "${work}/formbench.1" OUTPUT_FILE "${OUTPUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip exited ${rc}")
endif()
