# cmake -DINPUTS=<layer.cmake> -DSTAMP=<file> -P CheckLayerIncludes.cmake
#
# The build step behind rgbdbench_layer() (cmake/RgbdbenchLayers.cmake): fails, listing every
# offending line, when a file of the layer includes a file of the repository that lies outside
# the layer's own folder and the folders of the layers it declares. Includes are resolved as the
# compiler does: a quoted include first against the including file's folder, then against the
# repository root; an include that resolves to no file of the repository (a system or package
# header) is not the layers' business. Writes STAMP when every include is allowed.
cmake_minimum_required(VERSION 3.22)

include(${INPUTS})  # LAYER ROOT LAYER_DIR ALLOWED_LAYERS ALLOWED_DIRS ALL_DIRS FILES DECLARED_IN

# The folder of ALL_DIRS that holds `path` (relative to ROOT), the longest match; "" for none.
function(owning_dir path out)
  set(best "")
  foreach(dir IN LISTS ALL_DIRS)
    string(LENGTH "${dir}" n)
    string(LENGTH "${best}" best_n)
    string(SUBSTRING "${path}/" 0 ${n} head)
    if(head STREQUAL dir AND n GREATER best_n)
      string(SUBSTRING "${path}/" ${n} 1 next)
      if(next STREQUAL "/")
        set(best "${dir}")
      endif()
    endif()
  endforeach()
  set(${out} "${best}" PARENT_SCOPE)
endfunction()

set(errors "")
foreach(file IN LISTS FILES)
  file(READ "${file}" content)
  # One list element per line: semicolons and brackets would split or glue elements.
  string(REPLACE ";" "," content "${content}")
  string(REPLACE "[" "(" content "${content}")
  string(REPLACE "]" ")" content "${content}")
  string(REPLACE "\n" ";" lines "${content}")
  file(RELATIVE_PATH file_rel "${ROOT}" "${file}")
  get_filename_component(file_dir "${file}" DIRECTORY)
  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([\"<])([^\">]+)[\">]")
      continue()
    endif()
    set(quote "${CMAKE_MATCH_1}")
    set(included "${CMAKE_MATCH_2}")
    set(resolved "")
    if(quote STREQUAL "\"" AND EXISTS "${file_dir}/${included}")
      get_filename_component(resolved "${file_dir}/${included}" ABSOLUTE)
    elseif(EXISTS "${ROOT}/${included}")
      get_filename_component(resolved "${ROOT}/${included}" ABSOLUTE)
    endif()
    if(resolved STREQUAL "" OR IS_DIRECTORY "${resolved}")
      continue()  # not a file of the repository
    endif()
    file(RELATIVE_PATH resolved_rel "${ROOT}" "${resolved}")
    if(resolved_rel MATCHES "^\\.\\./")
      continue()  # outside the repository
    endif()
    owning_dir("${resolved_rel}" owner)
    if(owner STREQUAL "")
      set(where "which belongs to no layer")
    elseif(owner IN_LIST ALLOWED_DIRS)
      continue()
    else()
      set(where "which is in ${owner}/")
    endif()
    if(ALLOWED_LAYERS)
      string(REPLACE ";" ", " may "${ALLOWED_LAYERS}")
      set(may "its own headers and those of: ${may}")
    else()
      set(may "only its own headers")
    endif()
    string(APPEND errors "${file_rel}:${line_number}: error: layer '${LAYER}' includes "
           "\"${included}\", ${where}; ${LAYER} may include ${may} (LAYERS in ${DECLARED_IN})\n")
  endforeach()
endforeach()

if(NOT errors STREQUAL "")
  message("${errors}")
  file(REMOVE "${STAMP}")
  message(FATAL_ERROR "layer '${LAYER}' includes across a layer boundary (see above)")
endif()
file(TOUCH "${STAMP}")
