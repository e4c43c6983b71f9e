# The README is a front page and the docs stand alone (issue 38):
#   - README.md is at most 12,000 characters;
#   - its C++ and Python examples are examples/hello.cpp and
#     examples/python/hello.py as they are (the tests build and run those);
#   - every relative link in README.md, CONTRIBUTING.md, CHANGELOG.md and
#     docs/*.md names a file or folder of the repository;
#   - no page points outside it (../shared, /work/);
#   - docs/README.md links every page of docs/, and the README links it;
#   - the README names the licence (MIT, linking LICENSE, which is MIT's
#     text), has a feature list of at least six points, gives the two
#     commands of tools/build.sh, and opens on its hero: an animated WebP
#     (RIFF/WEBP with an ANIM chunk) in the repository, under 2 MB.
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

# The licence, by name and file.
if(NOT readme MATCHES "\\*\\*Licence: MIT\\*\\* \\(\\[LICENSE\\]\\(LICENSE\\)\\)")
  string(APPEND errors "README.md has no licence line (**Licence: MIT** ([LICENSE](LICENSE)))\n")
endif()
file(STRINGS "${SOURCE_DIR}/LICENSE" licence LIMIT_COUNT 1)
if(NOT licence STREQUAL "MIT License")
  string(APPEND errors "LICENSE does not open with \"MIT License\": ${licence}\n")
endif()
# The feature list: the points of "## What it does", each "- **Headline.**".
string(REGEX MATCH "\n## What it does\n[^#]*" features "${readme}")
string(REGEX MATCHALL "\n- \\*\\*[^*]+\\*\\*" points "${features}")
list(LENGTH points npoints)
if(npoints LESS 6)
  string(APPEND errors "README.md's feature list (## What it does) has ${npoints} points, fewer than 6\n")
endif()
foreach(command "bash tools/build.sh main" "bash tools/build.sh test")
  string(FIND "${readme}" "${command}" at)
  if(at EQUAL -1)
    string(APPEND errors "README.md does not give the command ${command}\n")
  endif()
endforeach()
# The hero: the page's first picture, before the first section.
string(REGEX MATCH "!\\[[^]]*\\]\\(([^)]+)\\)" first_image "${readme}")
set(hero "${CMAKE_MATCH_1}")
string(FIND "${readme}" "${first_image}" hero_at)
string(FIND "${readme}" "\n## " section_at)
if(NOT hero STREQUAL "docs/images/hero.webp" OR hero_at GREATER section_at)
  string(APPEND errors "README.md does not open on its hero docs/images/hero.webp (first picture: ${hero})\n")
elseif(EXISTS "${SOURCE_DIR}/${hero}")
  file(SIZE "${SOURCE_DIR}/${hero}" hero_size)
  # RIFF, a size, WEBP, then VP8X (flags: bit 1 = animation) and an ANIM chunk.
  file(READ "${SOURCE_DIR}/${hero}" head LIMIT 64 HEX)
  string(SUBSTRING "${head}" 0 8 riff)
  string(SUBSTRING "${head}" 16 8 webp)
  string(SUBSTRING "${head}" 24 8 vp8x)
  if(NOT riff STREQUAL "52494646" OR NOT webp STREQUAL "57454250" OR NOT vp8x STREQUAL "56503858"
     OR NOT head MATCHES "414e494d")
    string(APPEND errors "${hero} is not an animated WebP (header ${head})\n")
  endif()
  if(hero_size GREATER 2000000)
    string(APPEND errors "${hero} is ${hero_size} bytes, more than 2 MB for the top of a page\n")
  endif()
endif()

if(errors)
  message(FATAL_ERROR "${errors}")
endif()
list(LENGTH pages np)
message("README.md: ${n} characters, ${npoints} features, hero ${hero} of ${hero_size} bytes; ${checked} links in ${np} pages, each to a file of the repository")
