/* Preloaded by launch/test_sanitizers.sh: dlclose() leaves the library
 * loaded. Open MPI unloads its components (mca_*.so) in MPI_Finalize; what
 * they allocated and kept to the end then has no module for LeakSanitizer to
 * name at exit, so tests/sanitizers/lsan.supp could not tell Open MPI's
 * leaks from springbok's. Kept loaded, each leak names the library it came
 * from. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
