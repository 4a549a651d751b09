# Strict warnings for the project's own targets only (dependencies come in as SYSTEM includes).
function(suspopt_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()
