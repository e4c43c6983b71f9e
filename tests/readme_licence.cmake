# The licence is named where a newcomer looks: LICENSE holds the MIT text and
# the README names it and links the file (issue 38).
file(READ "${SOURCE_DIR}/LICENSE" licence)
foreach(what "MIT License" "Permission is hereby granted, free of charge"
             "THE SOFTWARE IS PROVIDED \"AS IS\"")
  string(FIND "${licence}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "LICENSE lacks \"${what}\"")
  endif()
endforeach()
file(READ "${SOURCE_DIR}/README.md" readme)
foreach(what "**Licence: MIT** ([LICENSE](LICENSE))" "## Licence")
  string(FIND "${readme}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "README.md lacks \"${what}\"")
  endif()
endforeach()
message("LICENSE is MIT and README.md names it")
