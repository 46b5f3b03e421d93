# Build helpers shared by every target of Ariadne.

# Compiler standard and warnings for one target (KISS-ICP's CompilerOptions idea).
function(ariadne_set_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion)
  if(ARIADNE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# ariadne_add_library(<module> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# Declares the pure library of one module of common/: target ariadne_<module>, alias ariadne::<module>.
# Headers are included as "<module>/Header.hpp" (common/ is the include root).
set_property(GLOBAL PROPERTY ARIADNE_COMMON_TARGETS "")
function(ariadne_add_library module)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target ariadne_${module})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(ariadne::${module} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/common)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  ariadne_set_target_options(${target})
  set_property(GLOBAL APPEND PROPERTY ARIADNE_COMMON_TARGETS ${target})
endfunction()

# Adds every immediate subfolder of <dir> that has a CMakeLists.txt, in sorted order.
# Modules are self-describing: adding one means adding its folder, nothing else.
function(ariadne_add_subdirectories dir)
  file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${dir}
       ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${child}/CMakeLists.txt)
      add_subdirectory(${dir}/${child})
    endif()
  endforeach()
endfunction()

# The one dependency rule: no library of common/ may link Fast DDS, Fast CDR or the generated
# IDL types, directly or through another library. Checked at configure time over the link graph;
# tests/dependency_rule also greps the sources, so breaking the rule fails the build and a test.
function(_ariadne_collect_links target out_var)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo current)
    if(current IN_LIST seen OR NOT TARGET ${current})
      list(APPEND seen ${current})
      continue()
    endif()
    list(APPEND seen ${current})
    get_target_property(aliased ${current} ALIASED_TARGET)
    if(aliased)
      list(APPEND todo ${aliased})
    endif()
    get_target_property(links ${current} LINK_LIBRARIES)
    get_target_property(ilinks ${current} INTERFACE_LINK_LIBRARIES)
    foreach(l IN LISTS links ilinks)
      if(l AND NOT l MATCHES "NOTFOUND$")
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
        list(APPEND todo ${l})
      endif()
    endforeach()
  endwhile()
  set(${out_var} ${seen} PARENT_SCOPE)
endfunction()

function(ariadne_check_dependency_rule)
  get_property(common_targets GLOBAL PROPERTY ARIADNE_COMMON_TARGETS)
  foreach(t IN LISTS common_targets)
    _ariadne_collect_links(${t} all)
    foreach(l IN LISTS all)
      if(l MATCHES "(^|::|/)(lib)?(fastrtps|fastcdr|fastdds|ariadne_idl)([.:]|$)")
        message(FATAL_ERROR "Dependency rule broken: common target '${t}' links '${l}'. "
                            "common/ must never link Fast DDS or the generated IDL types.")
      endif()
    endforeach()
  endforeach()
endfunction()
