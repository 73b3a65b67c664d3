# Warning and sanitizer flags for project targets only (never for third-party code).
function(tensorloom_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(TENSORLOOM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(TENSORLOOM_SANITIZE)
    # GCC's -Wmaybe-uninitialized gives false positives inside CGAL and the standard library
    # once the sanitizers change inlining; it stays on in the normal build.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    # -fno-sanitize=vptr: CGAL's arrangement iterators downcast DCEL records through a base pointer,
    # which the vptr check reports although the object is of the derived type.
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined -fno-sanitize=vptr)
  endif()
endfunction()
