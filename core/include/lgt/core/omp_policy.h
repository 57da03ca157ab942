// LGT_PASSIVE_OMP_WAIT_POLICY(): once in an executable (lgt, the benchmarks, every test).
//
// Debian's LibTorch runs on libgomp, whose idle threads spin; with another process busy on
// one of two cores, a spinning thread steals the core its partner needs (a 200-vehicle
// forecast tick measured 12x slower). libgomp reads OMP_WAIT_POLICY once, when it is
// loaded. A variable set inside the process does not reach it: at the .preinit_array
// environ is not yet the process's, and glibc (2.36) sets it to the kernel's block after,
// so a setenv there is gone by main() (2026-12-24: libgomp then ran with the unset
// policy's spin count, GOMP_SPINCOUNT '300000' in OMP_DISPLAY_ENV=verbose, and the
// 200-vehicle tick on 2 threads with one core busy took 30-32 ms per vehicle against
// 2.5-2.8 with the variable in the environment). So when the user chose no policy, the
// executable's .preinit_array (run after relocation, before every library initialiser)
// execs the same program again with OMP_WAIT_POLICY=PASSIVE added to the environment block
// it was given; the second image finds it there and goes on. It costs one more load of
// the image; if the exec fails the program runs on with libgomp's default. Executables
// only: a shared object's .preinit_array is rejected by the linker.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <cstring>

#define LGT_PASSIVE_OMP_WAIT_POLICY()                                                         \
  namespace {                                                                                 \
  void lgt_passive_omp_wait_policy(int, char** argv, char** envp) {                           \
    if (argv == nullptr || envp == nullptr) return;                                           \
    static const char kVar[] = "OMP_WAIT_POLICY=";                                            \
    std::size_t n = 0;                                                                        \
    for (; envp[n] != nullptr; ++n) {                                                         \
      if (std::strncmp(envp[n], kVar, sizeof(kVar) - 1) == 0) return; /* the user's */        \
    }                                                                                         \
    auto** env = static_cast<char**>(std::malloc((n + 2) * sizeof(char*)));                   \
    if (env == nullptr) return;                                                               \
    std::memcpy(static_cast<void*>(env), envp, n * sizeof(char*));                            \
    static char kPassive[] = "OMP_WAIT_POLICY=PASSIVE";                                       \
    env[n] = kPassive;                                                                        \
    env[n + 1] = nullptr;                                                                     \
    execve("/proc/self/exe", argv, env); /* returns only if it failed */                      \
    std::free(static_cast<void*>(env));                                                       \
  }                                                                                           \
  __attribute__((section(".preinit_array"),                                                   \
                 used)) void (*const lgt_preinit_omp)(int, char**,                            \
                                                      char**) = &lgt_passive_omp_wait_policy; \
  }
