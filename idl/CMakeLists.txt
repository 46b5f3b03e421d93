# Ariadne's DDS contract: the IDL files here are compiled by fastddsgen at BUILD time into the
# build tree (never committed) and built into one library, ariadne_idl (alias ariadne::idl).
# Consumers include the generated headers as "idl/<File>.h", "idl/<File>PubSubTypes.h".
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

set(ARIADNE_IDL_FILES AriadneCommon AriadneScan AriadneMotion AriadneMap)
set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_dir ${gen_root}/idl)
file(MAKE_DIRECTORY ${gen_dir})

set(idl_paths "")
set(gen_sources "")
set(gen_outputs "")
foreach(name IN LISTS ARIADNE_IDL_FILES)
  list(APPEND idl_paths ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  foreach(suffix "" PubSubTypes TypeObject)
    list(APPEND gen_sources ${gen_dir}/${name}${suffix}.cxx)
    list(APPEND gen_outputs ${gen_dir}/${name}${suffix}.cxx ${gen_dir}/${name}${suffix}.h)
  endforeach()
endforeach()

# One fastddsgen run for all files (the JVM start costs about a second). -replace is essential:
# without it fastddsgen silently keeps stale files. Every .idl is a dependency of every output
# because the files include AriadneCommon.idl.
add_custom_command(
  OUTPUT ${gen_outputs}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -typeobject -d ${gen_dir} ${idl_paths}
  DEPENDS ${idl_paths}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "fastddsgen: generating the Ariadne DDS types"
  VERBATIM)

add_library(ariadne_idl STATIC ${gen_sources})
add_library(ariadne::idl ALIAS ariadne_idl)
# SYSTEM: warnings in generated headers are not ours to fix.
target_include_directories(ariadne_idl SYSTEM PUBLIC ${gen_root})
target_link_libraries(ariadne_idl PUBLIC fastcdr fastrtps)
target_compile_features(ariadne_idl PUBLIC cxx_std_20)
# Generated code: built without the project's warning flags (we do not edit it).
set_target_properties(ariadne_idl PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
