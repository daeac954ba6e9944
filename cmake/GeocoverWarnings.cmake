# geocover_set_warnings(target): the project's warning level, applied per target (no global flags).
function(geocover_set_warnings target)
    # -Wshadow=local is GCC's; clang (the asan preset) warns about it as unknown on every file.
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                                             $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                                             -Wnon-virtual-dtor -Woverloaded-virtual)
endfunction()
