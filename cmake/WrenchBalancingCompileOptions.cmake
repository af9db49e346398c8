# Warning and sanitizer flags, carried by an INTERFACE target that our own targets link as
# $<BUILD_INTERFACE:...>: never exported, so consumers keep their own flags.
include_guard(GLOBAL)
include(GNUInstallDirs)

# ccache speeds up rebuilds when it is installed; it is never required.
option(WRENCH_BALANCING_USE_CCACHE "Compile through ccache when it is installed" ON)
if(WRENCH_BALANCING_USE_CCACHE AND PROJECT_IS_TOP_LEVEL AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(WRENCH_BALANCING_CCACHE ccache)
  if(WRENCH_BALANCING_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${WRENCH_BALANCING_CCACHE}")
    message(STATUS "wrench_balancing: compiling through ${WRENCH_BALANCING_CCACHE}")
  endif()
endif()

add_library(wrench_balancing_sanitizers INTERFACE)
add_library(wrench_balancing_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(wrench_balancing_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    $<$<BOOL:${WRENCH_BALANCING_WARNINGS_AS_ERRORS}>:-Werror>)
  # GCC 12 with -fsanitize=address reports -Wmaybe-uninitialized inside libstdc++ (<regex>'s
  # std::function copies) where nothing is uninitialized; the warning stays on, and an error,
  # in the unsanitized builds.
  if(WRENCH_BALANCING_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(wrench_balancing_warnings INTERFACE -Wno-error=maybe-uninitialized)
  endif()
  if(WRENCH_BALANCING_FUZZ)
    # libFuzzer's coverage instrumentation everywhere, its main only in the fuzz_* harnesses
    # (tests/fuzz/CMakeLists.txt links those with -fsanitize=fuzzer).
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "WRENCH_BALANCING_FUZZ needs clang (libFuzzer); this is "
                          "${CMAKE_CXX_COMPILER_ID}. Use the fuzz preset.")
    endif()
    target_compile_options(wrench_balancing_sanitizers INTERFACE
      -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
    target_link_options(wrench_balancing_sanitizers INTERFACE -fsanitize=address,undefined)
  elseif(WRENCH_BALANCING_SANITIZE)
    target_compile_options(wrench_balancing_sanitizers INTERFACE
      -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(wrench_balancing_sanitizers INTERFACE -fsanitize=address,undefined)
  endif()
endif()
target_link_libraries(wrench_balancing_warnings INTERFACE wrench_balancing_sanitizers)

# Adds the project's warnings (and sanitizers, when enabled) to one of our own targets.
function(wrench_balancing_use_warnings target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:wrench_balancing_warnings>)
endfunction()

# Sanitizers only, for generated code that does not pass our warnings.
function(wrench_balancing_use_sanitizers target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:wrench_balancing_sanitizers>)
endfunction()

# The properties every compiled library of the project shares.
function(wrench_balancing_library_properties target export_name)
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${export_name}
    POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_compile_features(${target} PUBLIC cxx_std_17)
  wrench_balancing_use_warnings(${target})
endfunction()
