# Project-wide warnings, treated as errors. Third-party headers come in through imported targets
# (-isystem), so they do not trigger these.
set(NEEDLESTEER_WARNINGS
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wconversion -Wnull-dereference -Wdouble-promotion -Wformat=2
    -Wimplicit-fallthrough -Werror)

# needlesteer_target_defaults(<target>): warnings for a target of this project.
function(needlesteer_target_defaults target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${NEEDLESTEER_WARNINGS}>)
endfunction()
