# dense_lu_test compares numerics' zero-skipping dense LU with SUNDIALS' SUNLinSol_Dense.
skinsim_test_folder(LIBS skinsim::numerics ${SKINSIM_SUNDIALS_LIBS})
