# cdecom_warnings(target): strict warnings for the project's own code only; third-party
# headers come in through imported targets and are therefore SYSTEM includes.
function(cdecom_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CDECOM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
