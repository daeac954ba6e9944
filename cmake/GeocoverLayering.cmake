# The layering of the core libraries, checked at configure time (docs/design.md, "Layers").
#
# Every core library exports core/ as its include root (so "planning/coverage.h" reads the same
# everywhere), which alone would let any library include any other and leave the layering to the
# linker. This check makes it visible at once: a file under core/<lib>/ may include "<other>/..."
# of another core library only when geocover_<lib> links geocover_<other> (directly or through
# its dependencies), or when the library declares it uses <other>'s headers only (the target
# property GEOCOVER_HEADER_ONLY_USES: pluginapi speaks in core types without linking them).
#
# geocover_scan_includes(<dir> <self> <known> <allowed> <out>) is the scan itself; it also runs
# as a script (cmake -DDIR= -DSELF= -DKNOWN=a,b -DALLOWED=a -P GeocoverLayering.cmake), which
# the tests layering_* (tests/CMakeLists.txt) use to show it refuses a bad include.

if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
    cmake_minimum_required(VERSION 3.25) # the project's policies when run as a script
endif()

# Sets <out> to the "file: include" lines under <dir> that name a library in <known> (a list)
# that is neither <self> nor in <allowed>.
function(geocover_scan_includes dir self known allowed out)
    file(GLOB_RECURSE files "${dir}/*.h" "${dir}/*.cpp")
    set(bad)
    foreach(file IN LISTS files)
        file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"[a-z_]+/")
        foreach(line IN LISTS lines)
            string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([a-z_]+)/.*$" "\\1" lib "${line}")
            if(lib STREQUAL self OR NOT lib IN_LIST known OR lib IN_LIST allowed)
                continue()
            endif()
            file(RELATIVE_PATH shown "${dir}/.." "${file}")
            string(STRIP "${line}" line)
            list(APPEND bad "${shown}: ${line}")
        endforeach()
    endforeach()
    set(${out} "${bad}" PARENT_SCOPE)
endfunction()

# Fails the configure step naming every include that crosses the layering. Called once every
# target exists (the top-level CMakeLists.txt, at the end).
function(geocover_check_include_layering)
    file(GLOB entries LIST_DIRECTORIES true "${PROJECT_SOURCE_DIR}/core/*")
    set(libraries)
    foreach(entry IN LISTS entries)
        get_filename_component(name "${entry}" NAME)
        if(IS_DIRECTORY "${entry}" AND TARGET geocover_${name})
            list(APPEND libraries ${name})
        endif()
    endforeach()
    set(problems)
    foreach(lib IN LISTS libraries)
        _geocover_link_closure(geocover_${lib} closure)
        set(allowed)
        foreach(other IN LISTS libraries)
            if(geocover_${other} IN_LIST closure)
                list(APPEND allowed ${other})
            endif()
        endforeach()
        get_target_property(headerOnly geocover_${lib} GEOCOVER_HEADER_ONLY_USES)
        if(headerOnly)
            list(APPEND allowed ${headerOnly})
        endif()
        geocover_scan_includes("${PROJECT_SOURCE_DIR}/core/${lib}" ${lib} "${libraries}"
                               "${allowed}" bad)
        list(APPEND problems ${bad})
    endforeach()
    if(problems)
        list(JOIN problems "\n  " text)
        message(FATAL_ERROR "core libraries include headers of libraries they do not link "
                            "(docs/design.md, \"Layers\"):\n  ${text}")
    endif()
endfunction()

if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
    # Lists come comma-separated on the command line.
    string(REPLACE "," ";" known "${KNOWN}")
    string(REPLACE "," ";" allowed "${ALLOWED}")
    geocover_scan_includes("${DIR}" "${SELF}" "${known}" "${allowed}" bad)
    if(bad)
        list(JOIN bad "\n  " text)
        message(FATAL_ERROR "includes across the layering:\n  ${text}")
    endif()
endif()
