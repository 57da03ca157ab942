// Every test program waits passively in OpenMP, as lgt does (core/omp_policy.h): with
// libgomp's default spinning, two LibTorch tests run side by side by ctest -j 2 starve each
// other (a training test measured over 900 s instead of a few minutes).
#include "lgt/core/omp_policy.h"

LGT_PASSIVE_OMP_WAIT_POLICY()
