# Warning and sanitizer flags, carried by an INTERFACE target that our own targets link as
# $<BUILD_INTERFACE:...>: never exported, so consumers keep their own flags.
include_guard(GLOBAL)
add_library(wrench_balancing_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(wrench_balancing_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    $<$<BOOL:${WRENCH_BALANCING_WARNINGS_AS_ERRORS}>:-Werror>)
  if(WRENCH_BALANCING_SANITIZE)
    target_compile_options(wrench_balancing_warnings INTERFACE
      -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(wrench_balancing_warnings INTERFACE -fsanitize=address,undefined)
  endif()
endif()

# Adds the project's warnings (and sanitizers, when enabled) to one of our own targets.
function(wrench_balancing_use_warnings target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:wrench_balancing_warnings>)
endfunction()
