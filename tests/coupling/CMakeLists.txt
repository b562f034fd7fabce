# The coupling's tests, against floe_coupling, with MPI started (Trilinos).
floe_test_folder(coupling MPI_MAIN LIBS floe_coupling)
