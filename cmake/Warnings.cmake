# Project-wide warnings, treated as errors. Third-party headers come in through imported targets
# (-isystem), so they do not trigger these.
set(NEEDLESTEER_WARNINGS
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wconversion -Wdouble-promotion -Wformat=2
    -Wimplicit-fallthrough -Wzero-as-null-pointer-constant -Wredundant-decls -Werror)
# The last two stand for clang-tidy's modernize-use-nullptr and readability-redundant-declaration
# (off in .clang-tidy): the compiler sees the same, at no cost to the lint.
# -Wnull-dereference is left out: GCC 12 raises it inside inlined Eigen packet code (false alarms).
# GCC 12 reports false -Wrestrict errors inside libstdc++ for "literal" + std::string at -O2
# (GCC bug 105651, fixed in GCC 13).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND NEEDLESTEER_WARNINGS -Wno-restrict)
endif()
# clang's -Wconversion includes -Wsign-conversion, GCC's (for C++) does not: the set above means
# GCC's, which clang (the fuzz build, cmake/Fuzz.cmake) is held to as well.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  list(APPEND NEEDLESTEER_WARNINGS -Wno-sign-conversion)
endif()

# needlesteer_target_defaults(<target>): warnings for a target of this project.
function(needlesteer_target_defaults target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${NEEDLESTEER_WARNINGS}>)
endfunction()
