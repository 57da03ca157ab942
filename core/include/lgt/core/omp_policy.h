// LGT_PASSIVE_OMP_WAIT_POLICY(): once in an executable (lgt, the benchmarks, every test).
//
// Debian's LibTorch runs on libgomp, whose idle threads spin; with another process busy on
// one of two cores, a spinning thread steals the core its partner needs (a 200-vehicle
// forecast tick measured 12x slower). libgomp reads OMP_WAIT_POLICY once, in its own
// constructor, and it is loaded at start-up (libsumo's and OSMesa's dependencies pull it
// in), before main() and before any constructor of ours. An executable's .preinit_array
// runs earlier still (after relocation, before every library initialiser), so the program
// gets passive waiting unless the user chose a policy. Executables only: a shared object's
// .preinit_array is rejected by the linker.
#pragma once

#include <cstdlib>

#define LGT_PASSIVE_OMP_WAIT_POLICY()                                                         \
  namespace {                                                                                 \
  void lgt_passive_omp_wait_policy(int, char**, char**) {                                     \
    setenv("OMP_WAIT_POLICY", "PASSIVE", /*overwrite=*/0);                                    \
  }                                                                                           \
  __attribute__((section(".preinit_array"),                                                   \
                 used)) void (*const lgt_preinit_omp)(int, char**,                            \
                                                      char**) = &lgt_passive_omp_wait_policy; \
  }
