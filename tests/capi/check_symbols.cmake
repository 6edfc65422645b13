# ctest "capi_symbols": the shared C library exports exactly the functions declared in
# gt/material.h (GT_API ... gt_name(...)) and nothing else of its own: the C++ core inside it is
# hidden, and so are libstdc++'s GNU unique symbols (nm type u; runtime/capi/gtshearband.map).
# Not ours: sanitizer bookkeeping (__asan..., under the asan preset).
# cmake -DNM=<nm> -DLIB=<libgtshearband.so> -DHEADER=<gt/material.h> -P check_symbols.cmake
file(READ "${HEADER}" header)
string(REGEX MATCHALL "GT_API [^;(]*[ *](gt_[a-z_]+)\\(" decls "${header}")
set(declared "")
foreach(d IN LISTS decls)
  string(REGEX REPLACE ".*[ *](gt_[a-z_]+)\\($" "\\1" name "${d}")
  list(APPEND declared ${name})
endforeach()
list(SORT declared)

execute_process(COMMAND "${NM}" -D --defined-only "${LIB}" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} -D --defined-only ${LIB} failed")
endif()
string(REGEX MATCHALL "[^\n]+" lines "${out}")
set(exported "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^[0-9a-f]* *[A-Za-z] " "" sym "${line}")
  if(NOT sym MATCHES "^__(asan|odr_asan|ubsan|sanitizer)")
    list(APPEND exported ${sym})
  endif()
endforeach()
list(SORT exported)
list(LENGTH declared n)
if(n EQUAL 0 OR NOT exported STREQUAL declared)
  message(FATAL_ERROR "exported: ${exported}\ndeclared in gt/material.h: ${declared}")
endif()
message(STATUS "${n} exported functions, exactly those of gt/material.h: ${exported}")
