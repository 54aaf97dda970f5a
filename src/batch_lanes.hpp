// How many matrices SingularValueSolver::compute_batch diagonalises side by side (internal to the
// library; tests set every width).
#pragma once

namespace moro::detail {

// The most lanes put together: 8 (two AVX registers) where the CPU has AVX, else 2 (SSE2); 1
// where there are no lanes (not x86-64: one matrix after the other).
int batch_lanes();
// Tests run each width: 2, 4 or 8 (capped at what the CPU has); 0 restores the default.
void set_batch_lanes_for_testing(int lanes);

}  // namespace moro::detail
