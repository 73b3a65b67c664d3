# Warning and sanitizer flags for project targets only (never for third-party code).
function(tensorloom_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(TENSORLOOM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(TENSORLOOM_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()
