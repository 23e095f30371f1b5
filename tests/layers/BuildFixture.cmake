# cmake -DFIXTURE=<dir> -DWORK=<dir> -DMODULE=<RgbdbenchLayers.cmake> -DGENERATOR=<g>
#       -DCXX=<compiler> -P BuildFixture.cmake
#
# Shows that `cmake --build` refuses an include across a layer boundary: builds the fixture
# project (two layers, `high` above `low`), then adds to `low` in turn a header that includes
# `high` (rooted), a source that includes it relative to its folder, and a source that includes
# a header belonging to no layer; each build must fail with the line naming the file, and the
# build after removing it must pass again.
cmake_minimum_required(VERSION 3.22)

set(src ${WORK}/src)
set(bin ${WORK}/build)
file(REMOVE_RECURSE ${WORK})
file(COPY ${FIXTURE}/ DESTINATION ${src})

execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${src} -B ${bin} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
          -DRGBDBENCH_LAYERS_MODULE=${MODULE}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the fixture failed:\n${out}")
endif()

function(build expect_success what)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${bin}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(expect_success AND NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: the build failed, expected it to pass:\n${out}")
  elseif(NOT expect_success AND rc EQUAL 0)
    message(FATAL_ERROR "${what}: the build passed, expected it to refuse:\n${out}")
  endif()
  set(build_output "${out}" PARENT_SCOPE)
endfunction()

function(expect_in_output text what)
  string(FIND "${build_output}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: the build output does not say\n  ${text}\nOutput:\n${build_output}")
  endif()
endfunction()

build(TRUE "the fixture as declared")

# A header nothing compiles still counts: the rule is about the folder, not one translation unit.
file(WRITE ${src}/low/Reaches.h "#pragma once\n\n#include \"high/High.h\"\n")
build(FALSE "low/Reaches.h includes high/High.h")
expect_in_output("low/Reaches.h:3: error: layer 'low' includes \"high/High.h\", which is in high/; low may include only its own headers" "rooted include")
file(REMOVE ${src}/low/Reaches.h)
build(TRUE "after removing low/Reaches.h")

file(WRITE ${src}/low/Relative.cpp "#include \"low/Low.h\"\n#include \"../high/High.h\"\n\nint Relative() { return High(); }\n")
build(FALSE "low/Relative.cpp includes ../high/High.h")
expect_in_output("low/Relative.cpp:2: error: layer 'low' includes \"../high/High.h\", which is in high/" "relative include")
file(REMOVE ${src}/low/Relative.cpp)

file(WRITE ${src}/high/Stray.cpp "#include \"stray/Stray.h\"\n\nint UsesStray() { return Stray(); }\n")
build(FALSE "high/Stray.cpp includes stray/Stray.h")
expect_in_output("high/Stray.cpp:1: error: layer 'high' includes \"stray/Stray.h\", which belongs to no layer; high may include its own headers and those of: low" "include of no layer")
file(REMOVE ${src}/high/Stray.cpp)
build(TRUE "after removing every offending file")
