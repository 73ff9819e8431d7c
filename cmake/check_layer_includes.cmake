# Checks that the code of every layer includes only what its library links (docs/architecture.md
# section 2). Run as a script:
#
#   cmake -DSOURCE_DIR=<repo> -DTABLE=<build>/layer_table.cmake -P cmake/check_layer_includes.cmake
#
# TABLE is written at configure time by ballcloth_write_layer_table() (BallclothTargets.cmake):
# LAYERS, and per layer LAYER_<target>_FOLDERS, _PUBLIC and _PRIVATE (the targets it links).
#
# A file belongs to the layer with the longest folder that holds it. It may include
#  - a project header ("dir/file.h" from the source root) of its own layer, of a layer it links, or
#    of a layer that one of those links publicly, and so on down (what linking it brings along);
#    a header of the source tree outside every layer (tests/...) never;
#  - a third-party header (<Eigen/...>, <QWidget>, <vtk...>, ...; the table below) when its layer
#    links, in the same way, a target that provides it; other <...> headers (the C++ and POSIX
#    libraries) freely.
# Includes that are not in the source tree (generated headers: ballcloth_version.h, moc files) are
# not checked. The layers must not link each other in a cycle. Every violation is listed with its
# file and line; the script fails when there is one.

cmake_minimum_required(VERSION 3.25)

if(NOT SOURCE_DIR OR NOT TABLE)
  message(FATAL_ERROR "check_layer_includes: pass -DSOURCE_DIR=<repo> -DTABLE=<layer table>")
endif()
include(${TABLE})

# Third-party headers and the targets that provide them: "header regex|target regex".
set(third_party
  "^Eigen/|^Eigen3::"
  "^ceres/|^Ceres::"
  "^nlohmann/|^nlohmann_json::"
  "^CLI/|^CLI11::"
  "^libserialport\\.h$|^PkgConfig::LIBSERIALPORT$"
  "^plplot|^PkgConfig::PLPLOT$"
  "^mujoco/|^mujoco::"
  "^Q[A-Za-z]*$|^Qt6::"
  "^Qt[A-Za-z]*/|^Qt6::"
  "^vtk|^VTK::"
  "^gtest/|^GTest::"
  "^gmock/|^GTest::"
  "^benchmark/|^benchmark::")

# Gathers what a list of links brings: every layer linked, with what it brings in turn
# (public_closure), and every third-party target; first heads the list of layers.
function(gather_links first deps stack out_layers out_targets)
  set(layers ${first})
  set(targets "")
  foreach(dep IN LISTS deps)
    if(dep IN_LIST LAYERS)
      public_closure(${dep} "${stack}" dep_layers dep_targets)
      list(APPEND layers ${dep_layers})
      list(APPEND targets ${dep_targets})
    else()
      list(APPEND targets ${dep})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES layers)
  list(REMOVE_DUPLICATES targets)
  set(${out_layers} ${layers} PARENT_SCOPE)
  set(${out_targets} ${targets} PARENT_SCOPE)
endfunction()

# What a layer brings to those that link it: itself and, down its public links, every layer and
# third-party target. Fails on a cycle (stack: the layers whose links led here).
function(public_closure layer stack out_layers out_targets)
  list(APPEND stack ${layer})
  list(FIND stack ${layer} first_seen)
  list(LENGTH stack depth)
  math(EXPR last "${depth} - 1")
  if(NOT first_seen EQUAL last)
    list(JOIN stack " -> " path)
    message(FATAL_ERROR "check_layer_includes: the layers link each other in a cycle: ${path}")
  endif()
  gather_links(${layer} "${LAYER_${layer}_PUBLIC}" "${stack}" layers targets)
  set(${out_layers} ${layers} PARENT_SCOPE)
  set(${out_targets} ${targets} PARENT_SCOPE)
endfunction()

# What a layer's own code may use: itself, and what each of its links (public or private) brings.
foreach(layer IN LISTS LAYERS)
  gather_links(${layer} "${LAYER_${layer}_PUBLIC};${LAYER_${layer}_PRIVATE}" "${layer}"
    ALLOWED_LAYERS_${layer} ALLOWED_TARGETS_${layer})
endforeach()

# The line of file (relative to the source root) that reads text, for the report.
function(line_of file text out)
  file(READ ${SOURCE_DIR}/${file} content)
  string(FIND "${content}" "${text}" position)
  string(SUBSTRING "${content}" 0 ${position} head)
  string(REGEX MATCHALL "\n" newlines "${head}")
  list(LENGTH newlines count)
  math(EXPR line "${count} + 1")
  set(${out} ${line} PARENT_SCOPE)
endfunction()

# The layer whose folder holds a path (relative to the source root), empty when none does.
function(owner_of path out)
  set(best "")
  set(best_length 0)
  foreach(layer IN LISTS LAYERS)
    foreach(folder IN LISTS LAYER_${layer}_FOLDERS)
      string(LENGTH "${folder}/" length)
      string(SUBSTRING "${path}" 0 ${length} head)
      if(head STREQUAL "${folder}/" AND length GREATER best_length)
        set(best ${layer})
        set(best_length ${length})
      endif()
    endforeach()
  endforeach()
  set(${out} "${best}" PARENT_SCOPE)
endfunction()

set(violations "")
set(files_checked 0)
set(includes_checked 0)
foreach(layer IN LISTS LAYERS)
  foreach(folder IN LISTS LAYER_${layer}_FOLDERS)
    file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR}
      ${SOURCE_DIR}/${folder}/*.h ${SOURCE_DIR}/${folder}/*.cpp)
    foreach(file IN LISTS files)
      owner_of(${file} file_layer)
      if(NOT file_layer STREQUAL layer)
        continue()  # a file of a layer in a subfolder: checked as that layer's
      endif()
      math(EXPR files_checked "${files_checked} + 1")
      file(STRINGS ${SOURCE_DIR}/${file} lines REGEX "^[ \t]*#[ \t]*include")
      foreach(line IN LISTS lines)
        if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([\"<])([^\">]+)[\">]")
          continue()
        endif()
        set(kind "${CMAKE_MATCH_1}")
        set(header "${CMAKE_MATCH_2}")
        math(EXPR includes_checked "${includes_checked} + 1")
        if(kind STREQUAL "\"")
          get_filename_component(file_dir ${file} DIRECTORY)
          if(EXISTS ${SOURCE_DIR}/${header} AND NOT IS_DIRECTORY ${SOURCE_DIR}/${header})
            set(target_path ${header})
          elseif(EXISTS ${SOURCE_DIR}/${file_dir}/${header})
            set(target_path ${file_dir}/${header})
          else()
            continue()  # generated, not in the source tree
          endif()
          owner_of(${target_path} header_layer)
          if(NOT header_layer)
            line_of(${file} "${line}" line_number)
            list(APPEND violations
              "${file}:${line_number}: includes \"${header}\", which is in no library")
          elseif(NOT header_layer IN_LIST ALLOWED_LAYERS_${layer})
            line_of(${file} "${line}" line_number)
            list(APPEND violations
              "${file}:${line_number}: includes \"${header}\" of ${header_layer}, which ${layer} does not link")
          endif()
        else()
          foreach(entry IN LISTS third_party)
            string(REPLACE "|" ";" pair "${entry}")
            list(GET pair 0 header_regex)
            list(GET pair 1 target_regex)
            if(NOT header MATCHES "${header_regex}")
              continue()
            endif()
            set(provided FALSE)
            foreach(target IN LISTS ALLOWED_TARGETS_${layer})
              if(target MATCHES "${target_regex}")
                set(provided TRUE)
              endif()
            endforeach()
            if(NOT provided)
              line_of(${file} "${line}" line_number)
              list(APPEND violations
                "${file}:${line_number}: includes <${header}>, but ${layer} links nothing that provides it")
            endif()
          endforeach()
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()

list(LENGTH LAYERS layer_count)
list(LENGTH violations violation_count)
if(violation_count GREATER 0)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "check_layer_includes: ${violation_count} include(s) outside their layer:\n  ${text}")
endif()
message(STATUS "check_layer_includes: ${files_checked} files of ${layer_count} layers, "
  "${includes_checked} includes, all within their layers")
