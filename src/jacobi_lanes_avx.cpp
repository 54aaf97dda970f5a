// jacobi_lanes on four or eight lanes of AVX (CMake compiles this file alone with -mavx; callers
// check the CPU first). Only intrinsics and jacobi_lanes.hpp here: see that header for why.
#include "jacobi_lanes_packs.hpp"

#if defined(MORO_JACOBI_LANES_X86) && defined(__AVX__)
namespace moro::detail {

void jacobi_lanes_avx(int lanes, int D, double* w) {
  if (lanes == 8)
    jacobi_lanes<Avx2xPack>(D, w);
  else
    jacobi_lanes<AvxPack>(D, w);
}

}  // namespace moro::detail
#endif
