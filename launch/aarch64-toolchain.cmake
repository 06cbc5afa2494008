# Cross-compiles springbok for 64-bit ARM Linux on a Debian x86-64 machine:
# Debian's cross compiler (g++-aarch64-linux-gnu) plus the arm64 -dev packages
# installed beside the native ones (dpkg --add-architecture arm64). Used by
# launch/test_aarch64.sh:  cmake -DCMAKE_TOOLCHAIN_FILE=launch/aarch64-toolchain.cmake ...
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

# Highway's NEON target compiles its functions for ARMv8-A with the crypto
# extension (it uses AES instructions); GCC 12 compiles the implicit
# constructors of structs of vectors for the file's own flags, so those must
# name the same extension, or inlining the vector constructor fails. Every
# ARMv8 server core (Neoverse, Graviton, Ampere, A64FX) has it.
set(CMAKE_CXX_FLAGS_INIT "-march=armv8-a+crypto")

# The cross compiler's own C and C++ runtime lives in /usr/aarch64-linux-gnu;
# the arm64 packages (Highway, toml++, GoogleTest) keep their libraries and
# CMake config files in the multiarch dir /usr/lib/aarch64-linux-gnu, which
# CMake reaches from the "/" root as /usr/lib/<arch>. (Listing the multiarch
# dir itself as a root does not work: a root is prefixed to the search paths,
# giving /usr/lib/aarch64-linux-gnu/usr/lib/...) "/" also finds packages that
# are the same on every architecture, such as Eigen (/usr/share/eigen3).
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# Build tools (cmake, git, ...) are the host's; libraries, headers and packages
# must only come from the roots above, so that no x86-64 library slips in
# (under the "/" root CMake looks in lib/aarch64-linux-gnu, never lib/x86_64-linux-gnu).
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# ARM binaries run here through user-mode QEMU: ctest and gtest_discover_tests
# (which runs each test binary to list its cases) prefix their commands with
# this. QEMU starts them with the arm64 C library installed beside the native
# one (libc6:arm64, /lib/ld-linux-aarch64.so.1), the same one the arm64
# libraries were built against. (Pointing it at the cross toolchain's copy
# with -L /usr/aarch64-linux-gnu instead mixes two builds of glibc, and the
# first thread a program starts then never returns.)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)
