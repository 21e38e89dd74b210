# Optional and heavy system libraries (libxml2, HDF5, MPI) are not linked but opened with dlopen
# when first used (include/uavdyn/core/shared_library.hpp; issue #22, start-up). dlopen takes the
# library's soname, the name of the runtime package's file.

# uavdyn_soname(<var> <library file>): the soname of the library (objdump -p), or its path when
# objdump cannot tell.
function(uavdyn_soname out library)
  set(soname "${library}")
  if(CMAKE_OBJDUMP)
    execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${library} OUTPUT_VARIABLE dynamic ERROR_QUIET RESULT_VARIABLE rc)
    if(rc EQUAL 0 AND dynamic MATCHES "SONAME +([^ \n]+)")
      set(soname "${CMAKE_MATCH_1}")
    endif()
  endif()
  set(${out} "${soname}" PARENT_SCOPE)
endfunction()

# uavdyn_soname_package(<var> <soname>): the Debian package that holds the soname (dpkg-query -S),
# or empty. dpkg-shlibdeps does not see a library opened with dlopen: the .deb names it this way.
function(uavdyn_soname_package out soname)
  set(package "")
  execute_process(COMMAND dpkg-query -S "*/${soname}" OUTPUT_VARIABLE owner ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0 AND owner MATCHES "^([^:, \n]+)")
    set(package "${CMAKE_MATCH_1}")
  endif()
  set(${out} "${package}" PARENT_SCOPE)
endfunction()
