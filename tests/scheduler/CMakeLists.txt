# One test folder per scheduler library.
add_subdirectory(kernel)
add_subdirectory(cosim)
add_subdirectory(timing)
