# mvdc_set_warnings(target): the project's warning set, clean on g++ 12 and clang 14.
function(mvdc_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
  if(MVDC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
