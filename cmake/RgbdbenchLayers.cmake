# The harness is a stack of layers, one folder and one static library each, and the build keeps
# them apart:
#
#   rgbdbench_layer(<name> [DIR <folder>] [TARGET <target>] [EXECUTABLE]
#                   [LAYERS <layer>...] [LINKS <item>...])
#
# builds every .cpp under <folder> (default harness/<name>, relative to RGBDBENCH_LAYER_ROOT)
# into the static library <target> (default rgbdbench_<name>; an executable with EXECUTABLE),
# linked PUBLIC to the libraries of the layers in LAYERS and to LINKS. A layer may name only
# layers declared before it, so the graph has no cycles. Before the library compiles, the build
# checks every source and header of the folder (cmake/CheckLayerIncludes.cmake): an include of
# a file under another layer's folder that is not in LAYERS, written rooted ("harness/report/
# Table.h") or relative ("../report/Table.h"), fails `cmake --build` with one line naming the
# file, the line and the layers it may include.
#
# A layer is its folder: a new file needs no CMake edit and cannot end up in another layer's
# library. Includes are rooted at RGBDBENCH_LAYER_ROOT (the repository: "harness/eval/...").

set(RGBDBENCH_LAYER_CHECK_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/CheckLayerIncludes.cmake)

function(rgbdbench_layer name)
  cmake_parse_arguments(ARG "EXECUTABLE" "DIR;TARGET" "LAYERS;LINKS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rgbdbench_layer(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT RGBDBENCH_LAYER_ROOT)
    set(RGBDBENCH_LAYER_ROOT ${PROJECT_SOURCE_DIR})
  endif()
  if(NOT ARG_DIR)
    set(ARG_DIR harness/${name})
  endif()
  if(NOT ARG_TARGET)
    set(ARG_TARGET rgbdbench_${name})
  endif()
  get_property(known GLOBAL PROPERTY RGBDBENCH_LAYERS)
  if(name IN_LIST known)
    message(FATAL_ERROR "rgbdbench_layer(${name}): declared twice")
  endif()

  # The folders this layer may include from: its own and those of the layers it names.
  set(allowed_dirs ${ARG_DIR})
  set(layer_targets)
  foreach(layer IN LISTS ARG_LAYERS)
    if(NOT layer IN_LIST known)
      message(FATAL_ERROR "rgbdbench_layer(${name}): LAYERS names '${layer}', which is not a "
                          "layer declared before it (declared: ${known})")
    endif()
    get_property(dir GLOBAL PROPERTY RGBDBENCH_LAYER_DIR_${layer})
    get_property(target GLOBAL PROPERTY RGBDBENCH_LAYER_TARGET_${layer})
    list(APPEND allowed_dirs ${dir})
    list(APPEND layer_targets ${target})
  endforeach()
  set(folder ${RGBDBENCH_LAYER_ROOT}/${ARG_DIR})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  file(GLOB_RECURSE checked CONFIGURE_DEPENDS ${folder}/*.cpp ${folder}/*.h ${folder}/*.hpp)
  if(NOT sources)
    message(FATAL_ERROR "rgbdbench_layer(${name}): no .cpp under ${folder}")
  endif()
  if(ARG_EXECUTABLE)
    add_executable(${ARG_TARGET} ${sources})
    target_link_libraries(${ARG_TARGET} PRIVATE ${layer_targets} ${ARG_LINKS})
  else()
    add_library(${ARG_TARGET} STATIC ${sources})
    target_include_directories(${ARG_TARGET} PUBLIC ${RGBDBENCH_LAYER_ROOT})
    target_link_libraries(${ARG_TARGET} PUBLIC ${layer_targets} ${ARG_LINKS})
  endif()

  # The include check: its inputs in a file (lists on a command line do not survive quoting),
  # written once every layer is declared (an include of a layer declared later must still be
  # told from a system header); its output a stamp the target waits for.
  set(inputs ${CMAKE_CURRENT_BINARY_DIR}/${name}.layer.cmake)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${name}.layer.stamp)
  file(RELATIVE_PATH declared_in ${RGBDBENCH_LAYER_ROOT} ${CMAKE_CURRENT_LIST_FILE})
  foreach(field inputs RGBDBENCH_LAYER_ROOT ARG_DIR ARG_LAYERS allowed_dirs checked declared_in)
    set_property(GLOBAL PROPERTY RGBDBENCH_LAYER_${field}_${name} "${${field}}")
  endforeach()
  get_property(scheduled GLOBAL PROPERTY RGBDBENCH_LAYER_INPUTS_SCHEDULED)
  if(NOT scheduled)
    cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL _rgbdbench_write_layer_inputs)
    set_property(GLOBAL PROPERTY RGBDBENCH_LAYER_INPUTS_SCHEDULED TRUE)
  endif()
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DINPUTS=${inputs} -DSTAMP=${stamp} -P ${RGBDBENCH_LAYER_CHECK_SCRIPT}
    DEPENDS ${checked} ${inputs} ${RGBDBENCH_LAYER_CHECK_SCRIPT}
    COMMENT "Checking the includes of layer ${name}"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_includes DEPENDS ${stamp})
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_includes)

  set_property(GLOBAL APPEND PROPERTY RGBDBENCH_LAYERS ${name})
  set_property(GLOBAL PROPERTY RGBDBENCH_LAYER_DIR_${name} ${ARG_DIR})
  set_property(GLOBAL PROPERTY RGBDBENCH_LAYER_TARGET_${name} ${ARG_TARGET})
endfunction()

# Runs at the end of the top-level CMakeLists.txt: writes every layer's check inputs.
function(_rgbdbench_write_layer_inputs)
  get_property(layers GLOBAL PROPERTY RGBDBENCH_LAYERS)
  set(all_dirs)
  foreach(layer IN LISTS layers)
    get_property(dir GLOBAL PROPERTY RGBDBENCH_LAYER_DIR_${layer})
    list(APPEND all_dirs ${dir})
  endforeach()
  foreach(layer IN LISTS layers)
    foreach(field inputs RGBDBENCH_LAYER_ROOT ARG_DIR ARG_LAYERS allowed_dirs checked declared_in)
      get_property(${field} GLOBAL PROPERTY RGBDBENCH_LAYER_${field}_${layer})
    endforeach()
    file(CONFIGURE OUTPUT ${inputs} CONTENT [=[
set(LAYER "@layer@")
set(ROOT "@RGBDBENCH_LAYER_ROOT@")
set(LAYER_DIR "@ARG_DIR@")
set(ALLOWED_LAYERS "@ARG_LAYERS@")
set(ALLOWED_DIRS "@allowed_dirs@")
set(ALL_DIRS "@all_dirs@")
set(FILES "@checked@")
set(DECLARED_IN "@declared_in@")
]=] @ONLY)
  endforeach()
endfunction()
