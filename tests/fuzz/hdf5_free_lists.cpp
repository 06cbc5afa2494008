// The HDF5 targets' start-up: HDF5 keeps each file's 512 KB metadata-cache
// block on its own free list instead of returning it. Its default limit per
// list (64 KB) frees that block at every close, and under AddressSanitizer
// every new one is a fresh mapping to fault in and zero: most of an input's
// time went to the kernel. Only reuse changes; what HDF5 reads does not.
#include <hdf5.h>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  constexpr int kListLimit = 64 << 20;   // bytes a free list may keep
  constexpr int kGlobalLimit = 256 << 20;
  H5set_free_list_limits(kGlobalLimit, kListLimit, kGlobalLimit, kListLimit, kGlobalLimit, kListLimit);
  return 0;
}
