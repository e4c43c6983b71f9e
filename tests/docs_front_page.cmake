# The README is a front page and the docs stand alone (issue 38):
#   - README.md is at most 12,000 characters;
#   - its C++ and Python examples are examples/hello.cpp and
#     examples/python/hello.py as they are (the tests build and run those);
#   - every relative link in README.md, CONTRIBUTING.md, CHANGELOG.md and
#     docs/*.md names a file or folder of the repository;
#   - no page points outside it (../shared, /work/);
#   - docs/README.md links every page of docs/, and the README links it.
#   cmake -DSOURCE_DIR=... -P docs_front_page.cmake
set(errors "")
file(READ "${SOURCE_DIR}/README.md" readme)
string(LENGTH "${readme}" n)
if(n GREATER 12000)
  string(APPEND errors "README.md is ${n} characters, more than 12,000\n")
endif()

# An example file's text after its leading comment (// lines, or a docstring line).
function(example_body path out)
  file(STRINGS "${path}" lines)
  file(READ "${path}" text)
  string(REGEX REPLACE "^(//[^\n]*\n)+" "" text "${text}")
  string(REGEX REPLACE "^\"\"\"[^\n]*\"\"\"\n" "" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
foreach(example examples/hello.cpp examples/python/hello.py)
  example_body("${SOURCE_DIR}/${example}" body)
  string(FIND "${readme}" "${body}" at)
  if(at EQUAL -1)
    string(APPEND errors "README.md does not hold ${example} as it is (after its first comment)\n")
  endif()
endforeach()

file(GLOB docs RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/docs/*.md")
set(pages README.md CONTRIBUTING.md CHANGELOG.md ${docs})
set(checked 0)
foreach(page ${pages})
  file(READ "${SOURCE_DIR}/${page}" text)
  get_filename_component(dir "${SOURCE_DIR}/${page}" DIRECTORY)
  if(text MATCHES "\\.\\./shared|/work/")
    string(APPEND errors "${page} points outside the repository (../shared or /work/)\n")
  endif()
  # [text](target) links. CMake lists break on unbalanced brackets: the
  # "](" is marked, the brackets dropped, before the list is made.
  # Code is not prose: fenced blocks and code spans out first (a lambda's "[](").
  string(REGEX REPLACE "```[^`]*```" "" marked "${text}")
  string(REGEX REPLACE "`[^`\n]*`" "" marked "${marked}")
  string(REPLACE "](" "@LINK@" marked "${marked}")
  string(REPLACE "[" "" marked "${marked}")
  string(REPLACE "]" "" marked "${marked}")
  string(REGEX MATCHALL "@LINK@[^)]+\\)" links "${marked}")
  foreach(link ${links})
    string(REGEX REPLACE "^@LINK@([^) ]+).*\\)$" "\\1" target "${link}")
    if(target MATCHES "^(https?:|mailto:|#)")
      continue()
    endif()
    string(REGEX REPLACE "#.*$" "" target "${target}")
    math(EXPR checked "${checked} + 1")
    if(NOT EXISTS "${dir}/${target}")
      string(APPEND errors "${page}: the link ${target} names nothing in the repository\n")
    endif()
  endforeach()
endforeach()

file(READ "${SOURCE_DIR}/docs/README.md" index)
foreach(page ${docs})
  get_filename_component(name "${page}" NAME)
  if(NOT name STREQUAL "README.md")
    string(FIND "${index}" "](${name})" at)
    if(at EQUAL -1)
      string(APPEND errors "docs/README.md does not link ${name}\n")
    endif()
  endif()
endforeach()
string(FIND "${readme}" "](docs/README.md)" at)
if(at EQUAL -1)
  string(APPEND errors "README.md does not link docs/README.md\n")
endif()

if(errors)
  message(FATAL_ERROR "${errors}")
endif()
list(LENGTH pages np)
message("README.md: ${n} characters; ${checked} links in ${np} pages, each to a file of the repository")
