// The batched IK kernel for AVX-512 (eight poses per register). This unit alone is compiled
// with AVX-512 enabled (core/CMakeLists.txt); ik_batch.cpp calls it only after checking at run
// time that the CPU and the OS support it.

#include "kinematics/ik_kernel.h"

namespace hexamill {

void ikBatchAvx512(const IkLegConstants &g, const IkBatchView &v, std::size_t n)
{
    ikKernel(g, v, n);
}

} // namespace hexamill
