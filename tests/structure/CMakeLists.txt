# The structure's tests, against floe_structure, with MPI started (Trilinos).
floe_test_folder(structure MPI_MAIN LIBS floe_structure)
