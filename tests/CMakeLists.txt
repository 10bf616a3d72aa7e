# One subfolder per code folder (core is header-only and tested through the others).
foreach(dir numerics models hardware_models controller scenario checks traces worlds scheduler report
            simulation sweep apps python)
  add_subdirectory(${dir})
endforeach()
